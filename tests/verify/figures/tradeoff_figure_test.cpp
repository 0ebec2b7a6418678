#include <gtest/gtest.h>

#include "cellfly/verify/figures/tradeoff_figure.hpp"
#include "support/xml_check.hpp"

namespace cellfly::verify {
namespace {

TEST(TradeoffFigure, BoundaryDominatedBranchAndThreeMarks) {
  const core::EnergyParams p;
  const core::TimeEnergyTradeoff t = core::time_energy_tradeoff(p, 3000.0, 70.0);
  const std::string svg = tradeoff_svg(p, t, "test & check");
  const auto xml = cellfly::testing::check_xml(svg);
  EXPECT_EQ(xml.problem, "");
  EXPECT_EQ(xml.count.at("polyline"), 2);
  EXPECT_EQ(xml.count.at("circle"), 3);  // (Tmin, E_Tmin), (T_Emin, Emin), V_mp
  EXPECT_NE(svg.find("(Tmin, E_Tmin): Vmax = 70.0 m/s"), std::string::npos);
  EXPECT_NE(svg.find("V_mr = 18.3 m/s"), std::string::npos);
  EXPECT_NE(svg.find("test &amp; check"), std::string::npos);
}

// With Vmax below V_mp the model has no dominated branch containing V_mp: two marks only.
TEST(TradeoffFigure, SlowUavHasNoMinimumPowerMark) {
  const core::EnergyParams p;
  const core::TimeEnergyTradeoff t = core::time_energy_tradeoff(p, 3000.0, 8.0);
  const auto xml = cellfly::testing::check_xml(tradeoff_svg(p, t));
  EXPECT_EQ(xml.problem, "");
  EXPECT_EQ(xml.count.at("circle"), 2);
}

}  // namespace
}  // namespace cellfly::verify
