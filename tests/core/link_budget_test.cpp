// The link budgets of docs/math.md sections 1 and 1b against values computed by hand from the
// formulas (TR 36.777 Tables B-1 and B-2 for the 3GPP models; the arithmetic is in the comments).

#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/core/aerial_channel.hpp"
#include "cellfly/core/link_budget.hpp"
#include "cellfly/core/scenario_links.hpp"
#include "cellfly/core/scenario_json.hpp"

namespace cellfly::core {
namespace {

TEST(FreeSpaceBudget, ThePapersSettingGivesAbout500m) {
  // sqrt(10^((80 - 25.9) / 10) - (90 - 12.5)^2) = sqrt(257039.58 - 6006.25) = 501.0323 m.
  EXPECT_NEAR(LinkBudget{}.coverage_radius().value(), 501.0323, 1e-4);
  // A 3 dB margin: sqrt(10^5.11 - 6006.25) = sqrt(128824.96 - 6006.25) = 350.4550 m.
  LinkBudget margin;
  margin.margin_db = 3.0;
  EXPECT_NEAR(margin.coverage_radius().value(), 350.4550, 1e-4);
  // At the radius the SNR is the threshold: 80 - 10 log10(501.0323^2 + 77.5^2) = 25.9 dB.
  EXPECT_NEAR(LinkBudget{}.snr_db(501.0323), 25.9, 1e-6);
  EXPECT_EQ(LinkBudget{}.coverage_probability_at(500.0), 1.0);
  EXPECT_EQ(LinkBudget{}.coverage_probability_at(502.0), 0.0);
}

TEST(FreeSpaceBudget, TransmitPowerGivesGamma0) {
  // N = -174 + 10 log10(10e6) + 9 = -95 dBm; PL_fs(1 m, 2 GHz) = 20 log10(40 pi 2 / 3) = 38.46237 dB;
  // gamma0 = 46 + 0 + 95 - 38.46237 = 102.53763 dB.
  const TransmitPower p;
  EXPECT_NEAR(p.noise_dbm(), -95.0, 1e-12);
  EXPECT_NEAR(free_space_path_loss_db(1.0, 2.0), 38.46237, 1e-5);
  EXPECT_NEAR(p.snr_ref_db(2.0), 102.53763, 1e-5);
}

TEST(AerialChannel, UmaAvAt50mAnd500m) {
  // h = 50 m, hBS = 25 m, d2D = 500 m, fc = 2 GHz: d3D = sqrt(500^2 + 25^2) = 500.62461 m.
  // d1 = max(460 log10 50 - 700, 18) = 81.52620; p1 = 4300 log10 50 - 3800 = 3505.57102;
  // P_LOS = 81.5262/500 + exp(-500/3505.571) (1 - 81.5262/500) = 0.163052 + 0.867076 * 0.836948 = 0.888749.
  EXPECT_NEAR(los_probability(Channel::UmaAv, 500.0, 50.0), 0.888749, 1e-6);
  // PL_LOS = 28 + 22 log10 500.62461 + 20 log10 2 = 28 + 59.38927 + 6.02060 = 93.40987 dB.
  EXPECT_NEAR(los_path_loss_db(Channel::UmaAv, 500.62461, 50.0, 2.0), 93.40987, 1e-5);
  // PL_NLOS = -17.5 + (46 - 7 log10 50) log10 500.62461 + 20 log10(40 pi 2 / 3)
  //         = -17.5 + 34.10721 * 2.69951 + 38.46237 = 113.03520 dB.
  EXPECT_NEAR(nlos_path_loss_db(Channel::UmaAv, 500.62461, 50.0, 2.0), 113.03520, 1e-5);
  // sigma_LOS = 4.64 exp(-0.0066 * 50) = 3.33581 dB; sigma_NLOS = 6 dB.
  EXPECT_NEAR(los_shadow_sigma_db(Channel::UmaAv, 50.0), 3.33581, 1e-5);
  EXPECT_EQ(nlos_shadow_sigma_db(Channel::UmaAv, 50.0), 6.0);
  EXPECT_EQ(los_probability(Channel::UmaAv, 500.0, 120.0), 1.0);  // above 100 m: always LoS
  EXPECT_EQ(los_probability(Channel::UmaAv, 80.0, 50.0), 1.0);    // d2D <= d1
}

TEST(AerialChannel, RmaAvAt30mAnd1km) {
  // h = 30 m, hBS = 35 m, d2D = 1000 m: d3D = sqrt(1000^2 + 5^2) = 1000.01250 m.
  // d1 = max(1350.8 log10 30 - 1602, 18) = 393.29539; p1 = max(15021 log10 30 - 16053, 1000) = 6134.83837;
  // P_LOS = 0.393295 + exp(-0.163003) (1 - 0.393295) = 0.908744.
  EXPECT_NEAR(los_probability(Channel::RmaAv, 1000.0, 30.0), 0.908744, 1e-6);
  // PL_LOS = max(23.9 - 1.8 log10 30, 20) log10 d3D + 20 log10(40 pi 2 / 3) = 21.24116 * 3.00001 + 38.46237 = 102.18603
  // dB.
  EXPECT_NEAR(los_path_loss_db(Channel::RmaAv, 1000.0125, 30.0, 2.0), 102.18603, 1e-5);
  // PL_NLOS = max(PL_LOS, -12 + (35 - 5.3 log10 30) log10 d3D + 38.46237) = -12 + 27.17128 * 3.00001 + 38.46237 =
  // 107.97629 dB.
  EXPECT_NEAR(nlos_path_loss_db(Channel::RmaAv, 1000.0125, 30.0, 2.0), 107.97629, 1e-5);
  // sigma_LOS = 4.2 exp(-0.0046 * 30) = 3.65861 dB.
  EXPECT_NEAR(los_shadow_sigma_db(Channel::RmaAv, 30.0), 3.65861, 1e-5);
  EXPECT_EQ(los_probability(Channel::RmaAv, 5000.0, 41.0), 1.0);  // above 40 m: always LoS
}

TEST(AerialChannel, UmiAvAt60mAnd300m) {
  // h = 60 m, hBS = 10 m, d2D = 300 m: d3D = sqrt(300^2 + 50^2) = 304.13813 m.
  // d1 = max(294.05 log10 60 - 432.94, 18) = 89.92538; p1 = 233.98 log10 60 - 0.95 = 415.10183;
  // P_LOS = 0.299751 + exp(-0.722714) (1 - 0.299751) = 0.639675.
  EXPECT_NEAR(los_probability(Channel::UmiAv, 300.0, 60.0), 0.639675, 1e-6);
  // PL_FS = 20 log10(40 pi 304.13813 * 2 / 3) = 88.12379 dB;
  // 30.9 + (22.25 - 0.5 log10 60) log10 d3D + 20 log10 2 = 30.9 + 21.36093 * 2.48307 + 6.02060 = 89.96129 dB (the max).
  EXPECT_NEAR(los_path_loss_db(Channel::UmiAv, 304.13813, 60.0, 2.0), 89.96129, 1e-5);
  // NLOS: 32.4 + (43.2 - 7.6 log10 60) log10 d3D + 6.02060 = 32.4 + 29.68618 * 2.48307 + 6.02060 = 112.13317 dB.
  EXPECT_NEAR(nlos_path_loss_db(Channel::UmiAv, 304.13813, 60.0, 2.0), 112.13317, 1e-5);
  // sigma_LOS = max(5 exp(-0.6), 2) = 2.74406 dB; sigma_NLOS = 8 dB.
  EXPECT_NEAR(los_shadow_sigma_db(Channel::UmiAv, 60.0), 2.74406, 1e-5);
  EXPECT_EQ(los_shadow_sigma_db(Channel::UmiAv, 250.0), 2.0);  // 5 exp(-2.5) = 0.41 < 2
  EXPECT_EQ(nlos_shadow_sigma_db(Channel::UmiAv, 60.0), 8.0);
}

TEST(AerialChannel, TheFloorsAndHeightBranchesOfTableB1) {
  // RMa-AV, h = 15 m: 1350.8 log10 15 - 1602 = -13.34 < 18, so d1 = 18; p1 = 15021 * 1.176091 - 16053 = 1613.0668;
  // P_LOS(2000) = 18/2000 + exp(-2000/1613.0668) (1 - 0.009) = 0.009 + 0.289421 * 0.991 = 0.295816.
  EXPECT_NEAR(los_probability(Channel::RmaAv, 2000.0, 15.0), 0.295816, 1e-6);
  // RMa-AV, h = 11 m: 15021 log10 11 - 16053 = -410.24, so p1 = 1000: P_LOS(2000) = 0.009 + exp(-2) * 0.991 = 0.143117.
  EXPECT_NEAR(los_probability(Channel::RmaAv, 2000.0, 11.0), 0.143117, 1e-6);
  // RMa-AV at 40 m is still the formula (10 < h <= 40): d1 = 1350.8 * 1.602060 - 1602 = 562.0626,
  // p1 = 15021 * 1.602060 - 16053 = 8011.5431; P_LOS(3000) = 0.187354 + exp(-0.374460) * 0.812646 = 0.187354 + 0.687661
  // * 0.812646 = 0.746179.
  EXPECT_NEAR(los_probability(Channel::RmaAv, 3000.0, 40.0), 0.746179, 1e-6);
  EXPECT_EQ(los_probability(Channel::RmaAv, 3000.0, 40.5), 1.0);
  // UMa-AV at 100 m is the formula (22.5 < h <= 100): d1 = 920 - 700 = 220, p1 = 8600 - 3800 = 4800;
  // P_LOS(1000) = 0.22 + exp(-1000/4800) * 0.78 = 0.22 + 0.811936 * 0.78 = 0.853310.
  EXPECT_NEAR(los_probability(Channel::UmaAv, 1000.0, 100.0), 0.853310, 1e-6);
  EXPECT_EQ(los_probability(Channel::UmaAv, 1000.0, 100.5), 1.0);
  // UMa-AV, h = 30 m: 460 log10 30 - 700 = -20.52, so d1 = 18; p1 = 4300 * 1.477121 - 3800 = 2551.6214;
  // P_LOS(200) = 0.09 + exp(-200/2551.6214) * 0.91 = 0.09 + 0.924612 * 0.91 = 0.931397.
  EXPECT_NEAR(los_probability(Channel::UmaAv, 200.0, 30.0), 0.931397, 1e-6);
  // UMi-AV, h = 30 m: 294.05 * 1.477121 - 432.94 = 1.41, so d1 = 18; p1 = 233.98 * 1.477121 - 0.95 = 344.6668;
  // P_LOS(200) = 0.09 + exp(-0.580271) * 0.91 = 0.09 + 0.559747 * 0.91 = 0.599370.
  EXPECT_NEAR(los_probability(Channel::UmiAv, 200.0, 30.0), 0.599370, 1e-6);
  // UMi-AV at 300 m (the formula holds up to 300 m): d1 = 294.05 * 2.477121 - 432.94 = 295.4575,
  // p1 = 233.98 * 2.477121 - 0.95 = 578.6468; P_LOS(1000) = 0.295458 + 0.177609 * 0.704542 = 0.420591.
  EXPECT_NEAR(los_probability(Channel::UmiAv, 1000.0, 300.0), 0.420591, 1e-6);
}

TEST(AerialChannel, TheFloorsOfTableB2) {
  // RMa-AV LoS exponent 23.9 - 1.8 log10 200 = 19.758 is floored at 20: at d3D = 1000 m and 0.7 GHz,
  // PL = 20 * 3 + 20 log10(40 pi 0.7 / 3) = 60 + 29.34373 = 89.34373 dB.
  EXPECT_NEAR(los_path_loss_db(Channel::RmaAv, 1000.0, 200.0, 0.7), 89.34373, 1e-5);
  // UMi-AV LoS is floored by free space: at h = 300 m, d3D = 10 m, 2 GHz the formula gives
  // 30.9 + (22.25 - 0.5 * 2.477121) * 1 + 6.02060 = 57.93204 dB, free space 20 log10(40 pi 10 * 2 / 3) = 58.46237 dB.
  EXPECT_NEAR(los_path_loss_db(Channel::UmiAv, 10.0, 300.0, 2.0), 58.46237, 1e-5);
  // sigma_LOS at 200 m: RMa-AV 4.2 exp(-0.92) = 1.67378 dB, UMa-AV 4.64 exp(-1.32) = 1.23951 dB.
  EXPECT_NEAR(los_shadow_sigma_db(Channel::RmaAv, 200.0), 1.67378, 1e-5);
  EXPECT_NEAR(los_shadow_sigma_db(Channel::UmaAv, 200.0), 1.23951, 1e-5);
  EXPECT_EQ(nlos_shadow_sigma_db(Channel::RmaAv, 200.0), 6.0);
}

TEST(AerialChannel, HeightRangesAreTheReports) {
  EXPECT_FALSE(height_error(Channel::UmaAv, 22.6).has_value());
  EXPECT_FALSE(height_error(Channel::UmaAv, 300.0).has_value());
  EXPECT_TRUE(height_error(Channel::UmaAv, 22.5).has_value());  // (22.5, 300]
  EXPECT_TRUE(height_error(Channel::UmaAv, 300.5).has_value());
  EXPECT_TRUE(height_error(Channel::RmaAv, 10.0).has_value());  // (10, 300]
  EXPECT_FALSE(height_error(Channel::RmaAv, 10.5).has_value());
  EXPECT_FALSE(height_error(Channel::FreeSpace, 5000.0).has_value());
  EXPECT_EQ(max_horizontal_distance(Channel::RmaAv), 10'000.0);
  EXPECT_EQ(max_horizontal_distance(Channel::UmiAv), 4'000.0);
}

LinkBudget uma_at_50m() {
  LinkBudget b;
  b.channel = Channel::UmaAv;
  b.uav_altitude = 50.0;
  b.gbs_height = 25.0;
  b.carrier_ghz = 2.0;
  b.snr_ref_db = 141.0 - free_space_path_loss_db(1.0, 2.0);  // P + G - N = 46 + 0 + 95 = 141 dB before path loss
  b.snr_min_db = 25.9;
  b.coverage_probability = 0.95;
  return b;
}

TEST(AerialBudget, CoverageProbabilityMixesLosAndNlos) {
  // At 500 m (numbers of UmaAvAt50mAnd500m): LoS SNR = 141 - 93.40987 = 47.59013 dB, NLoS
  // 141 - 113.03520 = 27.96480 dB. P = 0.888749 Phi((47.59013 - 25.9) / 3.33581)
  //   + 0.111251 Phi((27.96480 - 25.9) / 6) = 0.888749 * 1.000000 + 0.111251 * 0.634610 = 0.959352.
  EXPECT_NEAR(uma_at_50m().coverage_probability_at(500.0), 0.959352, 1e-6);
  // Median SNR in dB: 141 - (0.888749 * 93.40987 + 0.111251 * 113.03520) = 45.40678 dB.
  EXPECT_NEAR(uma_at_50m().snr_db(500.0), 45.40678, 1e-5);
}

TEST(AerialBudget, RadiusIsWhereTheProbabilityFirstDropsBelowTheTarget) {
  // An independent scan of the same P(d) on a 0.01 m grid, refined by bisection, crosses 0.95
  // at 530.2315 m (P decreases over [0, 4000] m there, checked on a 1 m grid).
  const LinkBudget b = uma_at_50m();
  const double r = b.coverage_radius().value();
  EXPECT_NEAR(r, 530.2315, 1e-3);
  EXPECT_GE(b.coverage_probability_at(r), 0.95);
  EXPECT_LT(b.coverage_probability_at(r + 1e-3), 0.95);
  // A margin is a higher target: the radius shrinks.
  LinkBudget m = b;
  m.margin_db = 3.0;
  EXPECT_LT(m.coverage_radius().value(), r);
  // Asking for more certainty shrinks it too.
  LinkBudget sure = b;
  sure.coverage_probability = 0.99;
  EXPECT_LT(sure.coverage_radius().value(), r);
}

TEST(AerialBudget, NoCoverageAboveTheStationIsNoRadius) {
  LinkBudget b = uma_at_50m();
  b.snr_min_db = 120.0;  // far above the 141 - 28 - 22 log10 25 - 6 = 76 dB LoS SNR at d = 0
  EXPECT_FALSE(b.coverage_radius().has_value());
}

TEST(AerialBudget, CappedAtTheModelsDistanceRange) {
  LinkBudget b = uma_at_50m();
  b.snr_min_db = -50.0;  // everything within 4 km is covered
  EXPECT_EQ(b.coverage_radius().value(), 4000.0);
}

const char* kStations = R"("stations": [{"id": "a", "x": 0, "y": 0},
    {"id": "b", "x": 900, "y": 0, "link": {"snr_ref_db": 83}},
    {"id": "c", "x": 1800, "y": 0, "radius": 300},
    {"id": "d", "x": 2700, "y": 0, "link": {}}], "start": [0, 0], "goal": [2700, 0]})";

TEST(StationLinks, EachStationKeepsItsResolvedBudget) {
  const Scenario sc = parse_scenario(std::string("{\"link\": {\"snr_min_db\": 25.9},") + kStations);
  ASSERT_EQ(sc.links.size(), 2u);  // the scenario's, and b's; d's equals the scenario's
  EXPECT_EQ(sc.stations[0].link, 0);
  EXPECT_EQ(sc.stations[1].link, 1);
  EXPECT_EQ(sc.stations[2].link, -1);
  EXPECT_EQ(sc.stations[3].link, 0);
  EXPECT_EQ(sc.link_of(2), nullptr);
  EXPECT_NEAR(sc.stations[0].radius, 501.0323, 1e-4);
  // b: 3 dB more: sqrt(10^5.71 - 6006.25) = sqrt(512861.38 - 6006.25) = 711.9376 m.
  EXPECT_NEAR(sc.stations[1].radius, 711.9376, 1e-4);
  EXPECT_EQ(sc.stations[2].radius, 300.0);
  EXPECT_EQ(sc.link_of(1)->snr_ref_db, 83.0);
  EXPECT_EQ(sc.link_of(1)->snr_min_db, 25.9);  // from the scenario's link
}

TEST(StationLinks, MarginShrinksEveryBudgetsRadius) {
  Scenario sc = parse_scenario(
      std::string("{\"link\": {},") +
      R"("stations": [[0, 0], {"x": 900, "y": 0, "link": {"snr_ref_db": 83}}], "start": [0, 0], "goal": [900, 0]})");
  set_link_margin(sc, 3.0, "m.json");
  EXPECT_NEAR(sc.stations[0].radius, 350.4550, 1e-4);
  // sqrt(10^5.41 - 6006.25) = 501.0323 m: 3 dB more power, 3 dB margin.
  EXPECT_NEAR(sc.stations[1].radius, 501.0323, 1e-4);
  const RadiusRange range = radius_range(sc);
  EXPECT_EQ(range.smallest, sc.stations[0].radius);
  EXPECT_EQ(range.largest, sc.stations[1].radius);
}

TEST(StationLinks, MarginNeedsABudget) {
  Scenario sc = parse_scenario(R"({"radius": 500, "stations": [[0, 0]], "start": [0, 0], "goal": [0, 0]})");
  try {
    set_link_margin(sc, 3.0, "m.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(
        e.what(),
        "m.json: an SNR margin of 3 dB needs a link budget, but g0 (stations[0]) has its radius given directly");
  }
}

TEST(StationLinks, ScenarioMarginAndThreeGppModel) {
  const Scenario sc = parse_scenario(R"({"link": {"model": "uma-av", "uav_altitude": 50, "gbs_height": 25,
      "tx_power_dbm": 46, "coverage_probability": 0.95}, "stations": [[0, 0]], "start": [0, 0], "goal": [0, 0]})");
  EXPECT_NEAR(sc.stations[0].radius, 530.2315, 1e-3);  // AerialBudget.RadiusIsWhere...
  EXPECT_NEAR(sc.links[0].snr_ref_db, 102.53763, 1e-5);
  const Scenario margin =
      parse_scenario(R"({"link": {"margin_db": 3}, "stations": [[0, 0]], "start": [0, 0], "goal": [0, 0]})");
  EXPECT_NEAR(margin.stations[0].radius, 350.4550, 1e-4);
}

std::string error_of(const std::string& link) {
  try {
    (void)parse_scenario("{\"link\": " + link + R"(, "stations": [[0, 0]], "start": [0, 0], "goal": [0, 0]})",
                         "l.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StationLinks, OutOfRangeInputIsRejectedWithAMessage) {
  EXPECT_EQ(
      error_of(R"({"model": "uma-av", "uav_altitude": 15})"),
      "l.json: link: link.model \"uma-av\" is defined for UAV heights 22.5 m < uav_altitude <= 300 m (TR 36.777 "
      "Table B-2), got 15 m; below that the report uses the terrestrial UMa model of TR 38.901, which cellfly does "
      "not implement");
  EXPECT_EQ(error_of(R"({"model": "rma-av", "uav_altitude": 400})"),
            "l.json: link: link.model \"rma-av\" is defined for UAV heights 10 m < uav_altitude <= 300 m (TR 36.777 "
            "Table B-2), got 400 m");
  EXPECT_EQ(error_of(R"({"model": "hata"})"),
            "l.json: link.model must be one of \"free-space\", \"rma-av\", \"uma-av\", \"umi-av\", got \"hata\"");
  EXPECT_EQ(error_of(R"({"coverage_probability": 1.5, "model": "umi-av", "uav_altitude": 60})"),
            "l.json: link.coverage_probability must be in (0, 1), got 1.5");
  EXPECT_EQ(
      error_of(R"({"coverage_probability": 0.9})"),
      "l.json: link.coverage_probability applies to the 3GPP models (rma-av, uma-av, umi-av); the free-space model "
      "has no fading");
  EXPECT_EQ(error_of(R"({"snr_ref_db": 80, "tx_power_dbm": 46})"),
            "l.json: link: give either snr_ref_db or the transmit budget (tx_power_dbm, antenna_gain_dbi, "
            "noise_figure_db, bandwidth_mhz), not both");
  EXPECT_EQ(error_of(R"({"margin_db": -1})"), "l.json: link.margin_db must not be negative, got -1");
  EXPECT_EQ(error_of(R"({"carrier_ghz": 0})"), "l.json: link.carrier_ghz must be positive, got 0");
  EXPECT_EQ(error_of(R"({"bandwidth_mhz": null})"),
            "l.json: link.bandwidth_mhz must be a number, got null (NaN and infinite values are not allowed)");
  EXPECT_EQ(error_of(R"({"margin_db": 60})"),
            "l.json: the link budget gives no coverage at the UAV's altitude: gamma0 / s_min = 0.25704 m^2 <= "
            "(H - Hg)^2 = 6006.25 m^2 (with the margin)");
}

TEST(StationLinks, AStationCannotGiveBothRadiusAndLink) {
  try {
    (void)parse_scenario(
        R"({"stations": [{"x": 0, "y": 0, "radius": 5, "link": {}}], "start": [0, 0], "goal": [0, 0]})", "s.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "s.json: stations[0]: give either \"radius\" or \"link\", not both");
  }
}

}  // namespace
}  // namespace cellfly::core
