#include "cellfly/core/outage/outage_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cellfly/core/outage/outage_bound.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"

namespace cellfly::core::outage {

namespace {

using Mat2 = Eigen::Matrix2d;
constexpr double kInf = std::numeric_limits<double>::infinity();

double gap(const Disk& a, const Disk& b) { return std::max(0.0, (a.center - b.center).norm() - a.radius - b.radius); }

// r^2 - |x - c|^2 as (r - rho)(r + rho), accurate near the circle.
double disk_slack(const Disk& d, const Vec2& x) {
  const double rho = (x - d.center).norm();
  return (d.radius - rho) * (d.radius + rho);
}

class OutageBarrier {
 public:
  OutageBarrier(const OutageSequenceProblem& p, const OutageSolveOptions& o)
      : p_(p), o_(o), n_(p.disks.size()), m_(2 * n_ - 1), free_(m_ - 1), vars_(2 * free_ + (n_ - 1)) {
    x_.assign(m_ + 1, p.start);
    x_[m_] = p.goal;
    tau_.assign(n_ - 1, 0.0);
    start_strictly_inside();
  }

  OutageOptimum run() {
    OutageOptimum out;
    const double nu = static_cast<double>(2 * free_ + 2 * (n_ - 1) + 2);
    const double scale = length() + p_.disks.front().radius;
    mu_ = 0.1 * scale / nu;
    const double floor_mu = 1e-18 * scale;
    out.points = x_;
    out.length = length();
    out.lower_bound = -kInf;
    for (int stage = 1; stage <= o_.max_stages; ++stage) {
      out.newton_steps += centre();
      const double len = length();
      if (len < out.length) {
        out.points = x_;
        out.length = len;
      }
      for (int variant = 0; variant < 3; ++variant) {
        std::vector<Vec2> y = dual_estimate(variant != 1, variant == 2);
        const double bound = outage_lower_bound(p_, y);
        if (bound > out.lower_bound) {
          out.lower_bound = bound;
          dual_ = std::move(y);
        }
      }
      if (out.length - out.lower_bound <= 1e-2 * o_.gap_tolerance * out.length || mu_ < floor_mu) break;
      mu_ *= 0.1;
    }
    return out;
  }

  /// The y of the best bound found (empty when none was finite).
  [[nodiscard]] const std::vector<Vec2>& dual() const { return dual_; }

 private:
  [[nodiscard]] const Disk& disk_of(std::size_t i) const { return p_.disks[i / 2]; }
  [[nodiscard]] double length() const {
    double s = 0.0;
    for (std::size_t j = 1; j <= m_; ++j) s += (x_[j] - x_[j - 1]).norm();
    return s;
  }
  [[nodiscard]] double total_slack(const std::vector<double>& tau) const {
    double s = p_.limits.total;
    for (double t : tau) s -= t;
    return s;
  }

  // A strictly feasible point: each outage leg on its disks' centre line, either one point of
  // the lens interior or the two near points pulled a little inside, with tau_k a little longer.
  void start_strictly_inside() {
    double gaps = 0.0;
    for (std::size_t k = 1; k < n_; ++k) gaps += gap(p_.disks[k - 1], p_.disks[k]);
    const double spare_total =
        std::isfinite(p_.limits.total) ? (p_.limits.total - gaps) / static_cast<double>(n_ - 1) : kInf;
    for (std::size_t k = 1; k < n_; ++k) {
      const Disk& a = p_.disks[k - 1];
      const Disk& b = p_.disks[k];
      Vec2 e = b.center - a.center;
      const double dist = e.norm();
      e = dist > 0.0 ? Vec2(e / dist) : Vec2(1.0, 0.0);
      const double g = gap(a, b);
      const double spare = std::min(p_.limits.max_piece - g, spare_total);
      const double pull = 0.25 * std::min({spare, a.radius, b.radius});
      if (dist < a.radius + b.radius - 2.0 * pull) {
        // Overlapping: the middle of the centre line's stretch in both disks.
        const double lo = std::max(-a.radius, dist - b.radius);
        const double hi = std::min(a.radius, dist + b.radius);
        x_[2 * k - 1] = x_[2 * k] = a.center + 0.5 * (lo + hi) * e;
        tau_[k - 1] = 2.0 * pull;
      } else {
        x_[2 * k - 1] = a.center + (a.radius - pull) * e;
        x_[2 * k] = b.center - (b.radius - pull) * e;
        tau_[k - 1] = (x_[2 * k] - x_[2 * k - 1]).norm() + pull;
      }
    }
  }

  // y_j for every leg at the current point. Long legs: d / tau (in-disk) or 2 mu d / q (outage).
  // With `fill`, legs short against the path take y from stationarity at their points,
  // y_{i+1} = y_i + (disk barrier gradient at x_i), carried from the nearest long leg.
  // With `directions`, long legs take their unit direction instead, scaled on outage legs by
  // 1 + the barrier's multiplier estimates of the limits (tight once the points sit at the
  // optimum, without the cancellation in tau - |d| of the quotients).
  [[nodiscard]] std::vector<Vec2> dual_estimate(bool fill, bool directions = false) const {
    std::vector<Vec2> y(m_);
    std::vector<char> accurate(m_, 1);
    const double scale = length() + p_.disks.front().radius;
    const double total_multiplier = std::isfinite(p_.limits.total) && n_ > 1 ? mu_ / total_slack(tau_) : 0.0;
    for (std::size_t j = 1; j <= m_; ++j) {
      const Vec2 d = x_[j] - x_[j - 1];
      if (directions && d.norm() > 0.0) {
        double weight = 1.0;
        if (j % 2 == 0) {
          weight += total_multiplier;
          if (std::isfinite(p_.limits.max_piece)) weight += mu_ / (p_.limits.max_piece - tau_[j / 2 - 1]);
        }
        y[j - 1] = weight * d / d.norm();
      } else if (j % 2 == 1) {
        y[j - 1] = d / (mu_ + std::sqrt(mu_ * mu_ + d.squaredNorm()));
      } else {
        const double t = tau_[j / 2 - 1];
        y[j - 1] = 2.0 * mu_ * d / ((t - d.norm()) * (t + d.norm()));
      }
      accurate[j - 1] = d.norm() > 1e-7 * scale ? 1 : 0;
    }
    if (!fill) return y;
    auto push = [&](std::size_t i) {
      const Disk& d = disk_of(i);
      return Vec2(mu_ * 2.0 * (x_[i] - d.center) / disk_slack(d, x_[i]));
    };
    for (std::size_t a = 0; a < m_;) {
      if (accurate[a]) {
        ++a;
        continue;
      }
      std::size_t b = a;
      while (b < m_ && !accurate[b]) ++b;
      if (a > 0) {
        for (std::size_t j = a; j < b; ++j) y[j] = y[j - 1] + push(j);  // point j joins legs j-1 and j (0-based)
      } else if (b < m_) {
        for (std::size_t j = b; j-- > a;) y[j] = y[j + 1] - push(j + 1);
      }
      a = b;
    }
    return y;
  }

  // The barrier function at (x, tau), +inf outside its domain.
  [[nodiscard]] double value(const std::vector<Vec2>& x, const std::vector<double>& tau) const {
    double f = 0.0;
    for (std::size_t j = 1; j <= m_; j += 2) {
      const Vec2 d = x[j] - x[j - 1];
      const double t = mu_ + std::sqrt(mu_ * mu_ + d.squaredNorm());
      f += t - mu_ * std::log(2.0 * mu_ * t);
    }
    for (std::size_t k = 1; k < n_; ++k) {
      const double dn = (x[2 * k] - x[2 * k - 1]).norm();
      const double t = tau[k - 1];
      const double q = (t - dn) * (t + dn);
      if (!(t > dn) || !(q > 0.0)) return kInf;
      f += t - mu_ * std::log(q);
      if (std::isfinite(p_.limits.max_piece)) {
        if (!(t < p_.limits.max_piece)) return kInf;
        f -= mu_ * std::log(p_.limits.max_piece - t);
      }
    }
    if (std::isfinite(p_.limits.total) && n_ > 1) {
      const double s = total_slack(tau);
      if (!(s > 0.0)) return kInf;
      f -= mu_ * std::log(s);
    }
    for (std::size_t i = 1; i < m_; ++i) {
      const double s = disk_slack(disk_of(i), x[i]);
      if (!(s > 0.0)) return kInf;
      f -= mu_ * std::log(s);
    }
    return f;
  }

  [[nodiscard]] std::size_t xi(std::size_t point) const { return 2 * (point - 1); }  // point 1..m-1
  [[nodiscard]] std::size_t ti(std::size_t k) const { return 2 * free_ + (k - 1); }  // k = 1..n-1

  int centre() {
    Eigen::VectorXd g(vars_);
    Eigen::MatrixXd h(vars_, vars_);
    std::vector<Vec2> trial_x(m_ + 1);
    std::vector<double> trial_tau(n_ - 1);
    int steps = 0;
    auto is_free = [&](std::size_t i) { return i >= 1 && i < m_; };
    for (; steps < o_.max_newton_steps; ++steps) {
      g.setZero();
      h.setZero();
      // Adds the gradient and Hessian of a function of d = x_b - x_a to the points' entries.
      auto add_leg = [&](std::size_t a, std::size_t b, const Vec2& gd, const Mat2& hd) {
        if (is_free(b)) {
          g.segment<2>(xi(b)) += gd;
          h.block<2, 2>(xi(b), xi(b)) += hd;
        }
        if (is_free(a)) {
          g.segment<2>(xi(a)) -= gd;
          h.block<2, 2>(xi(a), xi(a)) += hd;
        }
        if (is_free(a) && is_free(b)) {
          h.block<2, 2>(xi(a), xi(b)) -= hd;
          h.block<2, 2>(xi(b), xi(a)) -= hd;
        }
      };
      for (std::size_t j = 1; j <= m_; j += 2) {
        const Vec2 d = x_[j] - x_[j - 1];
        const double t = mu_ + std::sqrt(mu_ * mu_ + d.squaredNorm());
        const Mat2 hd = Mat2::Identity() / t - d * d.transpose() / ((t - mu_) * t * t);
        add_leg(j - 1, j, d / t, hd);
      }
      for (std::size_t k = 1; k < n_; ++k) {
        const std::size_t a = 2 * k - 1;
        const std::size_t b = 2 * k;
        const Vec2 d = x_[b] - x_[a];
        const double t = tau_[k - 1];
        const double q = (t - d.norm()) * (t + d.norm());
        add_leg(a, b, 2.0 * mu_ * d / q, mu_ * (2.0 * Mat2::Identity() / q + 4.0 * d * d.transpose() / (q * q)));
        const std::size_t it = ti(k);
        g(it) += 1.0 - 2.0 * mu_ * t / q;
        h(it, it) += -2.0 * mu_ / q + 4.0 * mu_ * t * t / (q * q);
        const Vec2 cross = -4.0 * mu_ * t * d / (q * q);  // d/dtau of the gradient in d
        // d = x_b - x_a: +cross for x_b, -cross for x_a (both points are free: 1 <= a < b <= m-1).
        h.block<2, 1>(xi(b), it) += cross;
        h.block<1, 2>(it, xi(b)) += cross.transpose();
        h.block<2, 1>(xi(a), it) -= cross;
        h.block<1, 2>(it, xi(a)) -= cross.transpose();
        if (std::isfinite(p_.limits.max_piece)) {
          const double s = p_.limits.max_piece - t;
          g(it) += mu_ / s;
          h(it, it) += mu_ / (s * s);
        }
      }
      if (std::isfinite(p_.limits.total) && n_ > 1) {
        const double s = total_slack(tau_);
        for (std::size_t k = 1; k < n_; ++k) {
          g(ti(k)) += mu_ / s;
          for (std::size_t l = 1; l < n_; ++l) h(ti(k), ti(l)) += mu_ / (s * s);
        }
      }
      for (std::size_t i = 1; i < m_; ++i) {
        const Disk& d = disk_of(i);
        const Vec2 e = x_[i] - d.center;
        const double s = disk_slack(d, x_[i]);
        g.segment<2>(xi(i)) += mu_ * 2.0 * e / s;
        h.block<2, 2>(xi(i), xi(i)) += mu_ * (2.0 * Mat2::Identity() / s + 4.0 * e * e.transpose() / (s * s));
      }
      const Eigen::VectorXd step = h.ldlt().solve(-g);
      const double decrement = -g.dot(step);
      if (!std::isfinite(decrement) || !(decrement > 1e-10 * mu_)) break;
      const double f0 = value(x_, tau_);
      double alpha = 1.0;
      bool moved = false;
      for (int back = 0; back < 60; ++back, alpha *= 0.5) {
        for (std::size_t i = 1; i < m_; ++i) trial_x[i] = x_[i] + alpha * step.segment<2>(xi(i));
        trial_x[0] = x_[0];
        trial_x[m_] = x_[m_];
        for (std::size_t k = 1; k < n_; ++k) trial_tau[k - 1] = tau_[k - 1] + alpha * step(ti(k));
        const double f1 = value(trial_x, trial_tau);
        if (!std::isfinite(f1)) continue;
        // Near the centre (Newton decrement below 0.1 for the self-concordant F / mu) the full
        // step is safe and the change in F is below what double arithmetic resolves.
        if ((alpha == 1.0 && decrement < 0.1 * mu_) || f1 - f0 <= -0.25 * alpha * decrement) {
          moved = true;
          break;
        }
      }
      if (!moved) break;
      x_.swap(trial_x);
      tau_.swap(trial_tau);
    }
    return steps;
  }

  const OutageSequenceProblem& p_;
  const OutageSolveOptions& o_;
  std::size_t n_;
  std::size_t m_;     // legs; points x_0..x_m
  std::size_t free_;  // x_1..x_{m-1}
  std::size_t vars_;
  std::vector<Vec2> x_;
  std::vector<double> tau_;
  std::vector<Vec2> dual_;
  double mu_ = 1.0;
};

OutageOptimum solve_with_zero_tolerance(const OutageSequenceProblem& p, const OutageSolveOptions& o) {
  SequenceProblem q;
  q.start = p.start;
  q.goal = p.goal;
  q.disks = p.disks;
  const sequence_exact::SequenceOptimum s = sequence_exact::solve_sequence_exactly(q, {o.gap_tolerance});
  OutageOptimum out;
  out.points.push_back(s.points.front());
  for (std::size_t k = 1; k + 1 < s.points.size(); ++k) {
    out.points.push_back(s.points[k]);
    out.points.push_back(s.points[k]);
  }
  out.points.push_back(s.points.back());
  out.length = s.length;
  out.lower_bound = s.lower_bound;
  out.certified = s.certified;
  out.newton_steps = s.newton_steps;
  return out;
}

}  // namespace

bool outage_sequence_feasible(const OutageSequenceProblem& p, bool goal_anywhere) {
  if (p.disks.empty() || !p.disks.front().contains(p.start)) return false;
  if (!goal_anywhere && !p.disks.back().contains(p.goal)) return false;
  double gaps = 0.0;
  for (std::size_t k = 1; k < p.disks.size(); ++k) {
    if (geometry::disks_overlap(p.disks[k - 1], p.disks[k])) continue;
    const double g = gap(p.disks[k - 1], p.disks[k]);
    if (g > p.limits.max_piece) return false;
    gaps += g;
  }
  return gaps <= p.limits.total;
}

OutageOptimum solve_outage_sequence(const OutageSequenceProblem& p, const OutageSolveOptions& options) {
  if (p.disks.empty()) throw std::invalid_argument("solve_outage_sequence: empty sequence");
  if (!p.disks.front().contains(p.start))
    throw std::invalid_argument("solve_outage_sequence: the start is outside the first disk");
  if (p.limits.zero()) return solve_with_zero_tolerance(p, options);
  double gaps = 0.0;
  for (std::size_t k = 1; k < p.disks.size(); ++k) {
    const double g = gap(p.disks[k - 1], p.disks[k]);
    if (!(g < p.limits.max_piece))
      throw std::invalid_argument("solve_outage_sequence: a gap is not below the outage limit");
    gaps += g;
  }
  if (p.disks.size() > 1 && !(gaps < p.limits.total)) {
    throw std::invalid_argument("solve_outage_sequence: the gaps are not below the total outage limit");
  }
  if (p.disks.size() == 1) {
    OutageOptimum out;
    out.points = {p.start, p.goal};
    out.length = (p.goal - p.start).norm();
    const Vec2 d = p.goal - p.start;
    out.lower_bound = std::min(out.length, outage_lower_bound(p, {out.length > 0.0 ? Vec2(d / out.length) : d}));
    out.certified = out.length - out.lower_bound <= options.gap_tolerance * out.length;
    return out;
  }
  // Centred on the start, so that the bound's terms carry no large coordinates; the bound is
  // evaluated again on the problem as given.
  OutageSequenceProblem c = p;
  c.start = Vec2(0.0, 0.0);
  c.goal = p.goal - p.start;
  for (Disk& d : c.disks) d.center -= p.start;
  OutageBarrier barrier(c, options);
  OutageOptimum out = barrier.run();
  for (Vec2& x : out.points) x += p.start;
  out.points.front() = p.start;
  out.points.back() = p.goal;
  out.length = 0.0;
  for (std::size_t j = 1; j < out.points.size(); ++j) out.length += (out.points[j] - out.points[j - 1]).norm();
  const double proved =
      barrier.dual().empty() ? -std::numeric_limits<double>::infinity() : outage_lower_bound(p, barrier.dual());
  out.lower_bound = std::min(proved, out.length);
  out.certified = out.length - out.lower_bound <= options.gap_tolerance * out.length;
  return out;
}

}  // namespace cellfly::core::outage
