#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "support/run_command.hpp"

namespace {

using cellfly::testing::quoted;
using cellfly::testing::run_command;

// The number printed after `label` on its line of the program's report.
double reported(const std::string& output, const std::string& label) {
  const std::size_t at = output.find(label);
  if (at == std::string::npos) return -1.0;
  return std::strtod(output.c_str() + at + label.size(), nullptr);
}

// certify_plan on the ring around a hole: the straight line (2000 m) is uncovered, so the
// path is longer; the paper planner's length must be the proved optimum of its sequence and
// equal the optimum over all paths, with every certificate passing.
TEST(ExamplePrograms, CertifyPlanAroundAHole) {
  const std::string exe = std::string(CELLFLY_BINARY_DIR) + "/examples/certify_plan";
  const auto r =
      run_command(quoted(exe) + " " + quoted(std::string(CELLFLY_SOURCE_DIR) + "/examples/scenarios/hole.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double planner = reported(r.output, "planner length");
  const double bound = reported(r.output, "proved lower bound");
  const double optimum = reported(r.output, "optimum over all paths");
  EXPECT_GT(planner, 2000.0 * (1 + 1e-3));
  EXPECT_LE(bound, planner);
  EXPECT_NEAR(planner, optimum, 1e-9 * optimum);
  EXPECT_NE(r.output.find("certificates (optimum) pass"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("verdict                optimal-for-sequence"), std::string::npos) << r.output;
}

// check_path on the ring: its path runs start, ring4 ... ring0 (centres on the circle of radius
// 1000 at 45 degree steps), goal, so it is four chords of 2000 sin(22.5 deg) = 765.367 m, each
// inside two overlapping disks (765 < 2 R): feasible, 3061.467 m, longer than the optimum.
TEST(ExamplePrograms, CheckPathOnTheRing) {
  const std::string exe = std::string(CELLFLY_BINARY_DIR) + "/examples/check_path";
  const auto r = run_command(quoted(exe));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("feasible (exact): yes"), std::string::npos) << r.output;
  const double length = reported(r.output, "length:");
  EXPECT_NEAR(length, 4.0 * 2000.0 * std::sin(M_PI / 8.0), 1e-3);
  EXPECT_GT(reported(r.output, "gap"), 0.0);
}

TEST(ExamplePrograms, CertifyPlanRejectsAMissingFile) {
  const std::string exe = std::string(CELLFLY_BINARY_DIR) + "/examples/certify_plan";
  const auto r = run_command(quoted(exe) + " /nonexistent/scenario.json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
