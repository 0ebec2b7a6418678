#pragma once

// Proposition 1 and KKT for a run of merged handover points between two fixed neighbours
// (a single point is a run of one). Shared by the single-point and the whole-path certificates.

#include <vector>

#include "cellfly/geometry/certificates.hpp"

namespace cellfly::geometry::detail {

struct GroupMember {
  Vec2 point;
  Disk a;  ///< the lens of this handover point is a ∩ b
  Disk b;
  bool feasible;   ///< within tolerance of its handover region
  bool one_point;  ///< its region is a single point (tangent or near-tangent disks)
  bool active_a;   ///< circle a passes within a's tolerance of the point
  bool active_b;
};

/// The member record of handover point p in lens a ∩ b, and its lens check when `check` is set.
GroupMember make_member(const Vec2& p, const Disk& a, const Disk& b, const CertificateTolerance& tol, LensCheck* check);

/// Proposition 1 for the run: every member collinear with prev and next, or every member at
/// an exact circle-circle intersection point of two of `disks` (the run's D_i..D_{j+1}).
Proposition1Check group_proposition1(const Vec2& prev, const Vec2& next, const std::vector<GroupMember>& members,
                                     const std::vector<Disk>& disks, double tolerance);

/// KKT for the run: e_prev + e_next in the cone of the active outward normals.
KktCheck group_kkt(const Vec2& prev, const Vec2& next, const std::vector<GroupMember>& members, double direction_tol);

/// The smaller radius's position tolerance, used for a lens and everything measured in it.
double lens_tolerance(const Disk& a, const Disk& b, const CertificateTolerance& tol);

}  // namespace cellfly::geometry::detail
