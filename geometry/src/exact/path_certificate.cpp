// The whole-path certificate: regions, legs and handover points of one association sequence,
// with runs of merged handover points (zero-length legs) certified together.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cellfly/geometry/certificates.hpp"
#include "exact_kernel.hpp"
#include "handover_group.hpp"

namespace cellfly::geometry {
namespace {

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

void validate(const Vec2& start, const Vec2& goal, const std::vector<Disk>& disks, const std::vector<Vec2>& points,
              const CertificateTolerance& tol) {
  if (disks.empty()) throw std::invalid_argument("certify_path: the sequence has no disk");
  if (points.size() != disks.size() + 1) {
    throw std::invalid_argument("certify_path: expected " + std::to_string(disks.size() + 1) + " points for " +
                                std::to_string(disks.size()) + " disks, got " + std::to_string(points.size()));
  }
  if (!finite(start) || !finite(goal)) throw std::invalid_argument("certify_path: non-finite start or goal");
  for (std::size_t n = 0; n < points.size(); ++n) {
    if (!finite(points[n])) throw std::invalid_argument("certify_path: non-finite point u_" + std::to_string(n));
  }
  for (std::size_t n = 0; n < disks.size(); ++n) {
    if (!finite(disks[n].center) || !std::isfinite(disks[n].radius) || !(disks[n].radius > 0.0)) {
      throw std::invalid_argument("certify_path: disk " + std::to_string(n) + " needs a finite centre and radius > 0");
    }
  }
  const bool tol_ok = std::isfinite(tol.relative) && tol.relative >= 0.0 && std::isfinite(tol.absolute) &&
                      tol.absolute >= 0.0 && std::isfinite(tol.direction) && tol.direction >= 0.0;
  if (!tol_ok) throw std::invalid_argument("certify_path: tolerances must be finite and >= 0");
}

void record(CategoryVerdict& v, bool pass, int index) {
  if (pass) return;
  if (v.pass) v.first_failure = index;
  v.pass = false;
  ++v.failures;
}

}  // namespace

PathCertificate certify_path(const Vec2& start, const Vec2& goal, const std::vector<Disk>& disks,
                             const std::vector<Vec2>& points, const CertificateTolerance& tol) {
  validate(start, goal, disks, points, tol);
  const int n_disks = static_cast<int>(disks.size());
  const int last = n_disks;  // u_N
  PathCertificate out;
  out.endpoints = points.front() == start && points.back() == goal;

  out.regions.reserve(n_disks - 1);
  for (int n = 1; n < n_disks; ++n) {
    out.regions.push_back(certify_handover_region(disks[n - 1], disks[n], tol));
    record(out.handover_regions, out.regions.back().pass, n);
  }

  // Legs, and which legs are zero-length (their end points are merged).
  out.legs.reserve(n_disks);
  std::vector<char> merged_leg(n_disks + 1, 0);  // merged_leg[n]: leg u_{n-1} -> u_n
  for (int n = 1; n <= n_disks; ++n) {
    out.legs.push_back(certify_segment_in_disk(points[n - 1], points[n], disks[n - 1], tol));
    merged_leg[n] = exact::zero_leg(points[n - 1], points[n], tol.position(disks[n - 1].radius)) ? 1 : 0;
  }

  std::vector<detail::GroupMember> members;
  members.reserve(n_disks);
  out.points.resize(n_disks - 1);
  for (int n = 1; n < n_disks; ++n) {
    HandoverPointCertificate& c = out.points[n - 1];
    c.index = n;
    members.push_back(detail::make_member(points[n], disks[n - 1], disks[n], tol, &c.inside));
  }
  for (int n = 1; n <= n_disks; ++n) {
    // Legs and handover points share the index n; the category reports the smallest failing one.
    if (n < n_disks) record(out.inside, out.points[n - 1].inside.pass, n);
    record(out.inside, out.legs[n - 1].pass, n);
  }

  // Runs of merged points: u_i..u_j with every leg between them zero-length.
  int i = 0;
  while (i <= last) {
    int j = i;
    while (j < last && merged_leg[j + 1] != 0) ++j;
    const int first = std::max(i, 1);
    const int final = std::min(j, last - 1);
    if (first <= final) {
      Proposition1Check prop;
      KktCheck kkt;
      const std::vector<detail::GroupMember> run(members.begin() + (first - 1), members.begin() + final);
      double t = detail::lens_tolerance(disks[first - 1], disks[first], tol);
      for (int k = first; k <= final; ++k) t = std::min(t, detail::lens_tolerance(disks[k - 1], disks[k], tol));
      if (i == 0 || j == last) {
        // Pinned at the start or the goal: nothing to optimise.
        prop.pass = true;
        prop.pinned = true;
        prop.kind = HandoverPointKind::NonTurning;
        prop.tolerance = t;
        const exact::Corner c = exact::nearest_corner(points[first], disks[first - 1], disks[first], t);
        prop.has_corner = c.exists;
        prop.corner = c.point;
        prop.corner_distance = c.distance.value;
        kkt.tolerance = tol.direction;
        kkt.feasible = std::all_of(run.begin(), run.end(), [](const detail::GroupMember& m) { return m.feasible; });
        kkt.vacuous = true;
        kkt.pass = kkt.feasible;
      } else {
        const std::vector<Disk> run_disks(disks.begin() + (i - 1), disks.begin() + (j + 1));
        prop = detail::group_proposition1(points[i - 1], points[j + 1], run, run_disks, t);
        kkt = detail::group_kkt(points[i - 1], points[j + 1], run, tol.direction);
        if (final > first) {
          // Point by point, as the paper states it: every member has a coincident neighbour in
          // the run, so it lies on the segment joining its neighbours (non-turning). The joint
          // test above only says whether the proposition also locates the run's bend.
          prop.coincident = true;
          prop.locates_bend = prop.pass;
          if (!prop.pass) prop.kind = HandoverPointKind::NonTurning;
          prop.pass = true;
        }
      }
      for (int k = first; k <= final; ++k) {
        HandoverPointCertificate& c = out.points[k - 1];
        c.group_first = i;
        c.group_last = j;
        c.proposition1 = prop;
        c.kkt = kkt;
      }
    }
    i = j + 1;
  }
  for (const HandoverPointCertificate& c : out.points) {
    record(out.proposition1, c.proposition1.pass, c.index);
    record(out.proposition1_bend, c.proposition1.locates_bend, c.index);
    record(out.kkt, c.kkt.pass, c.index);
  }
  return out;
}

std::string describe_failures(const PathCertificate& c) {
  std::ostringstream s;
  s.precision(6);
  if (!c.endpoints) s << "path: first/last point differ from start/goal\n";
  for (std::size_t k = 0; k < c.regions.size(); ++k) {
    const RegionCheck& r = c.regions[k];
    if (!r.pass) s << "lens " << k + 1 << ": disks apart by " << r.gap << " m (tolerance " << r.tolerance << ")\n";
  }
  for (std::size_t k = 0; k < c.legs.size(); ++k) {
    const SegmentCheck& l = c.legs[k];
    if (!l.pass) s << "leg " << k + 1 << ": leaves its disk by " << l.distance << " m\n";
  }
  for (const HandoverPointCertificate& p : c.points) {
    if (!p.inside.pass) {
      s << "u_" << p.index << ": outside its handover region by " << p.inside.distance << " m (tolerance "
        << p.inside.tolerance << ")\n";
    }
    const Proposition1Check& q = p.proposition1;
    if (!q.pass) {
      s << "u_" << p.index << ": neither turning nor non-turning: " << q.segment_distance
        << " m from the neighbours' segment, " << q.corner_distance << " m from the nearest corner (tolerance "
        << q.tolerance << ")";
      if (p.group_first != p.group_last) s << ", merged with u_" << p.group_first << "..u_" << p.group_last;
      s << "\n";
    }
    const KktCheck& k = p.kkt;
    if (!k.pass) {
      s << "u_" << p.index << ": KKT fails: ";
      if (!k.feasible) {
        s << "infeasible point";
      } else {
        s << "e_prev + e_next (norm " << k.bend << ") is " << k.cone_distance << " from the normal cone of "
          << k.active_normals << " active normal(s) (tolerance " << k.tolerance << ")";
      }
      s << "\n";
    }
  }
  return s.str();
}

}  // namespace cellfly::geometry
