// Certificates for single items (a pair of disks, a point, a leg, a handover point), built on
// the exact predicates of exact_kernel.hpp. No CGAL here.

#include "cellfly/geometry/certificates.hpp"

#include <algorithm>
#include <limits>

#include "exact_kernel.hpp"
#include "handover_group.hpp"

namespace cellfly::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

exact::RegionShape shape_of(const exact::Relation& r, const Disk& a, const Disk& b) {
  switch (r.relation) {
    case CircleRelation::Crossing: return exact::RegionShape::Lens;
    case CircleRelation::ExternalTangent: return exact::RegionShape::Point;
    case CircleRelation::Separate: return r.gap_within ? exact::RegionShape::Point : exact::RegionShape::Empty;
    case CircleRelation::InternalTangent:
    case CircleRelation::Nested:
    case CircleRelation::Coincident: break;
  }
  return a.radius <= b.radius ? exact::RegionShape::DiskA : exact::RegionShape::DiskB;
}

}  // namespace

const char* to_string(CircleRelation relation) {
  switch (relation) {
    case CircleRelation::Separate: return "separate";
    case CircleRelation::ExternalTangent: return "external-tangent";
    case CircleRelation::Crossing: return "crossing";
    case CircleRelation::InternalTangent: return "internal-tangent";
    case CircleRelation::Nested: return "nested";
    case CircleRelation::Coincident: break;
  }
  return "coincident";
}

const char* to_string(HandoverPointKind kind) {
  switch (kind) {
    case HandoverPointKind::NonTurning: return "non-turning";
    case HandoverPointKind::Turning: return "turning";
    case HandoverPointKind::Neither: break;
  }
  return "neither";
}

namespace detail {

double lens_tolerance(const Disk& a, const Disk& b, const CertificateTolerance& tol) {
  return tol.position(std::min(a.radius, b.radius));
}

Proposition1Check group_proposition1(const Vec2& prev, const Vec2& next, const std::vector<GroupMember>& members,
                                     const std::vector<Disk>& disks, double tolerance) {
  Proposition1Check out;
  out.tolerance = tolerance;
  bool collinear = true;
  bool at_corner = true;
  out.corner_distance = 0.0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const Vec2& u = members[k].point;
    const exact::Measure seg = exact::segment_distance(u, prev, next, tolerance);
    collinear = collinear && seg.within;
    out.segment_distance = std::max(out.segment_distance, seg.value);

    exact::Corner best;
    best.distance.value = kInf;
    bool member_at_corner = false;
    for (std::size_t p = 0; p < disks.size(); ++p) {
      for (std::size_t q = p + 1; q < disks.size(); ++q) {
        const exact::Corner c = exact::nearest_corner(u, disks[p], disks[q], tolerance);
        if (!c.exists) continue;
        member_at_corner = member_at_corner || c.distance.within;
        if (c.distance.value < best.distance.value) best = c;
      }
    }
    at_corner = at_corner && member_at_corner;
    out.has_corner = out.has_corner || best.exists;
    out.corner_distance = std::max(out.corner_distance, best.distance.value);
    if (k == 0) out.corner = best.point;
  }
  if (collinear) {
    out.kind = HandoverPointKind::NonTurning;
  } else if (at_corner && out.has_corner) {
    out.kind = HandoverPointKind::Turning;
  } else {
    out.kind = HandoverPointKind::Neither;
  }
  out.pass = out.kind != HandoverPointKind::Neither;
  return out;
}

KktCheck group_kkt(const Vec2& prev, const Vec2& next, const std::vector<GroupMember>& members, double direction_tol) {
  KktCheck out;
  out.tolerance = direction_tol;
  out.feasible = std::all_of(members.begin(), members.end(), [](const GroupMember& m) { return m.feasible; });
  std::vector<exact::NormalSource> normals;
  const auto add = [&](const Vec2& point, const Vec2& centre) {
    if (point == centre) return;
    const bool seen = std::any_of(normals.begin(), normals.end(),
                                  [&](const exact::NormalSource& n) { return n.point == point && n.centre == centre; });
    if (!seen) normals.push_back({point, centre});
  };
  for (const GroupMember& m : members) {
    if (m.active_a) add(m.point, m.a.center);
    if (m.active_b) add(m.point, m.b.center);
  }
  out.active_normals = static_cast<int>(normals.size());
  const exact::ConeMeasure cone =
      exact::cone_distance(members.front().point, prev, members.back().point, next, normals, direction_tol);
  out.bend = cone.bend;
  out.cone_distance = cone.distance.value;
  // The normal cone of a one-point region is the whole plane.
  out.vacuous = std::any_of(members.begin(), members.end(), [](const GroupMember& m) { return m.one_point; });
  out.pass = out.feasible && (out.vacuous || cone.distance.within);
  if (out.vacuous) out.cone_distance = 0.0;
  return out;
}

}  // namespace detail

RegionCheck certify_handover_region(const Disk& a, const Disk& b, const CertificateTolerance& tol) {
  RegionCheck out;
  out.tolerance = detail::lens_tolerance(a, b, tol);
  const exact::Relation r = exact::circle_relation(a, b, out.tolerance);
  out.relation = r.relation;
  out.centre_distance = r.centre_distance;
  out.gap = r.gap;
  out.tangent = r.relation == CircleRelation::ExternalTangent || r.relation == CircleRelation::InternalTangent;
  out.near_tangent = r.relation == CircleRelation::Separate && r.gap_within;
  out.pass = r.gap_within;
  return out;
}

DiskCheck certify_in_disk(const Vec2& p, const Disk& d, const CertificateTolerance& tol) {
  DiskCheck out;
  out.tolerance = tol.position(d.radius);
  const exact::Excess e = exact::disk_excess(p, d, out.tolerance);
  out.pass = e.within;
  out.exactly_inside = e.inside;
  out.excess = e.value;
  return out;
}

SegmentCheck certify_segment_in_disk(const Vec2& p, const Vec2& q, const Disk& d, const CertificateTolerance& tol) {
  SegmentCheck out;
  out.from = certify_in_disk(p, d, tol);
  out.to = certify_in_disk(q, d, tol);
  out.pass = out.from.pass && out.to.pass;
  out.distance = std::max({0.0, out.from.excess, out.to.excess});
  return out;
}

namespace {

// The lens check and what the group certificates need to know about the point.
struct LensFacts {
  LensCheck check;
  bool one_point = false;
  bool active_a = false;
  bool active_b = false;
};

LensFacts lens_facts(const Vec2& p, const Disk& a, const Disk& b, const CertificateTolerance& tol) {
  LensFacts f;
  LensCheck& out = f.check;
  out.tolerance = detail::lens_tolerance(a, b, tol);
  // Each disk with its own tolerance; a circle within it of the point is active for KKT.
  const auto in_disk = [&](const Disk& d, DiskCheck& check, bool& active) {
    check.tolerance = tol.position(d.radius);
    const exact::Excess e = exact::disk_excess(p, d, check.tolerance);
    check.pass = e.within;
    check.exactly_inside = e.inside;
    check.excess = e.value;
    active = e.near_boundary;
  };
  in_disk(a, out.a, f.active_a);
  in_disk(b, out.b, f.active_b);
  const exact::RegionShape shape = shape_of(exact::circle_relation(a, b, out.tolerance), a, b);
  f.one_point = shape == exact::RegionShape::Point;
  if (out.a.exactly_inside && out.b.exactly_inside && shape != exact::RegionShape::Point) {
    out.distance = 0.0;  // in both closed disks: in their intersection
    out.pass = true;
  } else {
    const exact::Measure m = exact::region_distance(p, a, b, shape, out.tolerance);
    out.distance = m.value;
    out.pass = m.within;
  }
  return f;
}

}  // namespace

LensCheck certify_in_lens(const Vec2& p, const Disk& a, const Disk& b, const CertificateTolerance& tol) {
  return lens_facts(p, a, b, tol).check;
}

namespace detail {

GroupMember make_member(const Vec2& p, const Disk& a, const Disk& b, const CertificateTolerance& tol,
                        LensCheck* check) {
  const LensFacts f = lens_facts(p, a, b, tol);
  if (check != nullptr) *check = f.check;
  return {p, a, b, f.check.pass, f.one_point, f.active_a, f.active_b};
}

}  // namespace detail

Proposition1Check certify_proposition1(const Vec2& prev, const Vec2& u, const Vec2& next, const Disk& a, const Disk& b,
                                       const CertificateTolerance& tol) {
  const double t = detail::lens_tolerance(a, b, tol);
  const std::vector<detail::GroupMember> members{detail::make_member(u, a, b, tol, nullptr)};
  Proposition1Check out = detail::group_proposition1(prev, next, members, {a, b}, t);
  if (exact::zero_leg(u, prev, t) || exact::zero_leg(u, next, t)) {
    out.pinned = true;
    out.kind = HandoverPointKind::NonTurning;
    out.pass = true;
  }
  return out;
}

KktCheck certify_kkt(const Vec2& prev, const Vec2& u, const Vec2& next, const Disk& a, const Disk& b,
                     const CertificateTolerance& tol) {
  const double t = detail::lens_tolerance(a, b, tol);
  const detail::GroupMember member = detail::make_member(u, a, b, tol, nullptr);
  if (exact::zero_leg(u, prev, t) || exact::zero_leg(u, next, t)) {
    KktCheck out;
    out.tolerance = tol.direction;
    out.feasible = member.feasible;
    out.vacuous = true;
    out.pass = out.feasible;
    return out;
  }
  return detail::group_kkt(prev, next, {member}, tol.direction);
}

}  // namespace cellfly::geometry
