// verify::check_to_json: the `cellfly check` document of a check worked out by hand.

#include <gtest/gtest.h>

#include "cellfly/core/scenario.hpp"
#include "cellfly/verify/check_json.hpp"

namespace cellfly::verify {
namespace {

// Stations of radius 500 at (0, 0) and (800, 0): the straight path (0, 0) -> (800, 0) is
// covered, 800 m long, handed over at the radical axis x = 400 from g0 to g1, and is the optimum.
TEST(CheckJson, FieldsOfACoveredStraightPath) {
  const core::Scenario sc = core::make_scenario({{0, 0}, {800, 0}}, 500.0, {0, 0}, {800, 0});
  const TrajectoryCheck c = check_trajectory(sc, {{{0, 0}, {800, 0}}, {}, {}});
  const nlohmann::json doc = check_to_json(c, sc, "path.json");
  EXPECT_EQ(doc["trajectory"], "path.json");
  EXPECT_EQ(doc["feasible"], true);
  EXPECT_DOUBLE_EQ(doc["length"].get<double>(), 800.0);
  EXPECT_TRUE(doc["first_uncovered"].is_null());
  EXPECT_TRUE(doc["uncovered"].empty());
  ASSERT_EQ(doc["legs"].size(), 2u);
  EXPECT_EQ(doc["legs"][0]["station"], "g0");
  EXPECT_EQ(doc["legs"][1]["station"], "g1");
  EXPECT_NEAR(doc["legs"][0]["length"].get<double>(), 400.0, 1e-9);
  ASSERT_EQ(doc["handovers"].size(), 1u);
  EXPECT_EQ(doc["handovers"][0]["from"], "g0");
  EXPECT_EQ(doc["handovers"][0]["to"], "g1");
  EXPECT_NEAR(doc["handovers"][0]["point"][0].get<double>(), 400.0, 1e-9);
  EXPECT_EQ(doc["optimum"]["method"], "global");
  EXPECT_NEAR(doc["optimum"]["length"].get<double>(), 800.0, 1e-9);
  EXPECT_EQ(doc["optimum"]["sequence"], nlohmann::json::array({"g0", "g1"}));
  EXPECT_NEAR(doc["gap"].get<double>(), 0.0, 1e-12);
  EXPECT_TRUE(doc["sequence_optimum"].is_null());
  EXPECT_TRUE(doc["duration_s"].is_null());
}

}  // namespace
}  // namespace cellfly::verify
