#include "cellfly/core/sequence_exact/barrier_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cellfly/core/sequence_exact/dual_bound.hpp"
#include "cellfly/geometry/lens.hpp"

namespace cellfly::core::sequence_exact {

namespace {

using Mat2 = Eigen::Matrix2d;

// R^2 - |u - g|^2 written as (R - rho)(R + rho), accurate near the circle.
double disk_slack(const Disk& d, const Vec2& u) {
  const double rho = (u - d.center).norm();
  return (d.radius - rho) * (d.radius + rho);
}

class Barrier {
 public:
  Barrier(const SequenceProblem& p, const BarrierOptions& o) : p_(p), o_(o), n_(p.disks.size()) {
    u_.assign(n_ + 1, p.start);
    u_[n_] = p.goal;
    fixed_.assign(n_ + 1, 1);
    for (std::size_t k = 1; k < n_; ++k) {
      const geometry::Lens lens{p.disks[k - 1], p.disks[k]};
      const auto ends = lens.centre_line_ends(p.goal - p.start);
      u_[k] = 0.5 * (ends.on_a + ends.on_b);
      const double width = (ends.on_a - ends.on_b).norm();
      // A lens without interior (tangent disks) is its single point.
      fixed_[k] = width <= 1e-9 * (p.disks[k - 1].radius + p.disks[k].radius) ? 1 : 0;
    }
  }

  BarrierResult run() {
    BarrierResult out;
    const double nu = 4.0 * static_cast<double>(n_);
    const double scale = polyline_length(u_) + p_.disks.front().radius;
    mu_ = 0.1 * scale / nu;
    const double floor_mu = 1e-18 * scale;
    out.points = u_;
    out.length = polyline_length(u_);
    out.lower_bound = -std::numeric_limits<double>::infinity();
    for (out.stages = 1; out.stages <= o_.max_stages; ++out.stages) {
      out.newton_steps += centre();
      const double length = polyline_length(u_);
      if (length < out.length) {
        out.points = u_;
        out.length = length;
      }
      // Two valid bounds: the barrier's dual estimate, and the directions of the current
      // path's legs (tight once the points sit at the optimum's corners).
      for (std::vector<Vec2> y : {dual_estimate(), leg_directions(p_, u_)}) {
        const double bound = dual_lower_bound(p_, y);
        if (bound > out.lower_bound) {
          out.lower_bound = bound;
          out.dual = std::move(y);
        }
      }
      if (out.length - out.lower_bound <= o_.gap_tolerance * out.length || mu_ < floor_mu) break;
      mu_ *= 0.1;
    }
    return out;
  }

 private:
  // The dual estimate y_n = d_n / t_n of each leg. A leg much shorter than the path (a handover
  // point shared by several lenses) has a difference d_n lost in rounding; there y comes instead
  // from stationarity at the points, y_{k+1} = y_k + mu grad(disk barriers at u_k), carried
  // from the nearest long leg. Any |y| <= 1 gives a valid bound, so norms are clipped at 1.
  [[nodiscard]] std::vector<Vec2> dual_estimate() const {
    std::vector<Vec2> y(n_);
    std::vector<char> accurate(n_);
    const double scale = polyline_length(u_) + p_.disks.front().radius;
    for (std::size_t k = 1; k <= n_; ++k) {
      const Vec2 d = u_[k] - u_[k - 1];
      y[k - 1] = d / (mu_ + std::sqrt(mu_ * mu_ + d.squaredNorm()));
      accurate[k - 1] = d.norm() > 1e-7 * scale ? 1 : 0;
    }
    // Barrier gradient at point k (1..N-1), or nothing at a fixed point.
    auto push = [&](std::size_t k, Vec2& out) {
      if (fixed_[k]) return false;
      Vec2 g(0.0, 0.0);
      for (const Disk* d : {&p_.disks[k - 1], &p_.disks[k]})
        g += mu_ * 2.0 * (u_[k] - d->center) / disk_slack(*d, u_[k]);
      out = g;
      return true;
    };
    for (std::size_t a = 0; a < n_;) {
      if (accurate[a]) {
        ++a;
        continue;
      }
      std::size_t b = a;
      while (b < n_ && !accurate[b]) ++b;
      Vec2 g;
      if (a > 0) {
        for (std::size_t j = a; j < b && push(j, g); ++j) y[j] = y[j - 1] + g;  // point j joins legs j-1, j
      } else if (b < n_) {
        for (std::size_t j = b; j-- > a && push(j + 1, g);) y[j] = y[j + 1] - g;
      }
      a = b;
    }
    for (Vec2& v : y) {
      const double len = v.norm();
      if (len > 1.0) v /= len;
    }
    return y;
  }

  // f(v) - f(u_) for the barrier function f, term by term so that the tiny changes near
  // the optimum are not lost to cancellation; +inf when v leaves the domain.
  [[nodiscard]] double change(const std::vector<Vec2>& v) const {
    double df = 0.0;
    for (std::size_t k = 1; k <= n_; ++k) {
      const Vec2 d0 = u_[k] - u_[k - 1];
      const Vec2 d1 = v[k] - v[k - 1];
      const double q0 = std::sqrt(mu_ * mu_ + d0.squaredNorm());
      const double q1 = std::sqrt(mu_ * mu_ + d1.squaredNorm());
      const double dt = (d1 - d0).dot(d1 + d0) / (q0 + q1);  // t1 - t0
      df += dt - mu_ * std::log1p(dt / (mu_ + q0));          // t - mu log(2 mu t)
    }
    for (std::size_t k = 1; k < n_; ++k) {
      if (fixed_[k]) continue;
      for (const Disk* d : {&p_.disks[k - 1], &p_.disks[k]}) {
        const double s1 = disk_slack(*d, v[k]);
        if (!(s1 > 0.0)) return std::numeric_limits<double>::infinity();
        const Vec2 e0 = u_[k] - d->center;
        const Vec2 e1 = v[k] - d->center;
        const double ds = (e0 - e1).dot(e0 + e1);  // s1 - s0
        df -= mu_ * std::log1p(ds / disk_slack(*d, u_[k]));
      }
    }
    return df;
  }

  // Newton's method on the barrier function at the current mu; returns the steps taken.
  int centre() {
    const std::size_t m = n_ + 1;
    std::vector<Vec2> g(m);
    std::vector<Mat2> diag(m);
    std::vector<Mat2> off(m);  // off[k] couples u_k and u_{k-1}
    std::vector<Vec2> step(m);
    std::vector<Vec2> trial(m);
    int steps = 0;
    for (; steps < o_.max_newton_steps; ++steps) {
      for (std::size_t k = 0; k < m; ++k) {
        g[k].setZero();
        diag[k].setZero();
        off[k].setZero();
      }
      for (std::size_t k = 1; k <= n_; ++k) {
        const Vec2 d = u_[k] - u_[k - 1];
        const double t = mu_ + std::sqrt(mu_ * mu_ + d.squaredNorm());
        const Vec2 grad = d / t;
        const Mat2 h = Mat2::Identity() / t - d * d.transpose() / ((t - mu_) * t * t);
        g[k] += grad;
        g[k - 1] -= grad;
        diag[k] += h;
        diag[k - 1] += h;
        off[k] -= h;
      }
      for (std::size_t k = 1; k < n_; ++k) {
        if (fixed_[k]) continue;
        for (const Disk* disk : {&p_.disks[k - 1], &p_.disks[k]}) {
          const Vec2 e = u_[k] - disk->center;
          const double s = disk_slack(*disk, u_[k]);
          g[k] += mu_ * 2.0 * e / s;
          diag[k] += mu_ * (2.0 * Mat2::Identity() / s + 4.0 * e * e.transpose() / (s * s));
        }
      }
      // Fixed points (start, goal, single-point lenses) do not move.
      for (std::size_t k = 0; k < m; ++k) {
        if (!fixed_[k]) continue;
        g[k].setZero();
        diag[k] = Mat2::Identity();
        off[k].setZero();
        if (k + 1 < m) off[k + 1].setZero();
      }
      // Block tridiagonal solve H step = -g (block Cholesky-free Thomas elimination).
      std::vector<Mat2> dp(m);
      std::vector<Vec2> rp(m);
      dp[0] = diag[0];
      rp[0] = -g[0];
      for (std::size_t k = 1; k < m; ++k) {
        const Mat2 factor = off[k] * dp[k - 1].inverse();
        dp[k] = diag[k] - factor * off[k].transpose();
        rp[k] = -g[k] - factor * rp[k - 1];
      }
      step[m - 1] = dp[m - 1].inverse() * rp[m - 1];
      for (std::size_t k = m - 1; k-- > 0;) step[k] = dp[k].inverse() * (rp[k] - off[k + 1].transpose() * step[k + 1]);
      double decrement = 0.0;
      for (std::size_t k = 0; k < m; ++k) decrement -= g[k].dot(step[k]);
      if (!(decrement > 2e-9 * mu_)) break;  // Newton decrement^2 / (2 mu) below 1e-9
      double alpha = 1.0;
      bool moved = false;
      for (int back = 0; back < 60; ++back, alpha *= 0.5) {
        for (std::size_t k = 0; k < m; ++k) trial[k] = u_[k] + alpha * step[k];
        if (change(trial) <= -0.25 * alpha * decrement) {
          moved = true;
          break;
        }
      }
      if (!moved) break;
      u_.swap(trial);
    }
    return steps;
  }

  const SequenceProblem& p_;
  const BarrierOptions& o_;
  std::size_t n_;
  std::vector<Vec2> u_;
  std::vector<char> fixed_;
  double mu_ = 1.0;
};

}  // namespace

BarrierResult solve_by_barrier(const SequenceProblem& problem, const BarrierOptions& options) {
  if (problem.disks.empty()) return {};
  return Barrier(problem, options).run();
}

}  // namespace cellfly::core::sequence_exact
