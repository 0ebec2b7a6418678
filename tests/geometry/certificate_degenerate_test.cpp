#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "cellfly/geometry/certificates.hpp"

namespace cellfly::geometry {
namespace {

namespace fs = std::filesystem;

// 20 disks of radius 500 m, centres 1000 m apart on a line at 30 degrees (tangent up to the
// rounding of the direction), the path through the touching points.
struct TangentChain {
  std::vector<Disk> disks;
  std::vector<Vec2> points;
};

TangentChain tangent_chain() {
  const Vec2 dir(0.5 * 1.7320508075688772, 0.5);
  TangentChain c;
  for (int k = 0; k < 20; ++k) c.disks.push_back({1000.0 * k * dir, 500.0});
  c.points.push_back(c.disks.front().center - 250.0 * dir);
  for (int k = 0; k < 19; ++k) c.points.push_back(Vec2((1000.0 * k + 500.0) * dir));
  c.points.push_back(c.disks.back().center + 250.0 * dir);
  return c;
}

TEST(DegenerateCertificates, NearlyTangentChainPasses) {
  const TangentChain c = tangent_chain();
  const PathCertificate cert = certify_path(c.points.front(), c.points.back(), c.disks, c.points);
  EXPECT_TRUE(cert.pass()) << describe_failures(cert);
  for (const RegionCheck& r : cert.regions) EXPECT_LT(std::abs(r.gap), 1e-9);
}

// CORE's filter writes warnings to ./Core_Diagnostics (and exits on errors); the exact
// fallback must never trigger it, even on the ill-conditioned corners of near-tangent disks.
TEST(DegenerateCertificates, ExactFallbackWritesNoDiagnosticsFile) {
  const fs::path previous = fs::current_path();
  const fs::path scratch = fs::temp_directory_path() / "cellfly_core_diagnostics_test";
  fs::create_directories(scratch);
  fs::remove(scratch / "Core_Diagnostics");
  fs::current_path(scratch);
  const TangentChain c = tangent_chain();
  (void)certify_path(c.points.front(), c.points.back(), c.disks, c.points);
  const Disk a{{0.0, 0.0}, 1.0};
  for (const double gap : {-1e-12, -1e-15, 0.0, 1e-15, 1e-12}) {
    const Disk b{{2.0 + gap, 1e-300}, 1.0};
    (void)certify_in_lens({1.0, 1e-9}, a, b);
    (void)certify_proposition1({-1.0, 1.0}, {1.0, 0.0}, {3.0, 1.0}, a, b);
    (void)certify_kkt({-1.0, 1.0}, {1.0, 0.0}, {3.0, 1.0}, a, b);
  }
  const bool written = fs::exists(scratch / "Core_Diagnostics");
  fs::current_path(previous);
  fs::remove_all(scratch);
  EXPECT_FALSE(written);
}

}  // namespace
}  // namespace cellfly::geometry
