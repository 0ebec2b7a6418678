#include <gtest/gtest.h>

#include "cellfly/core/generators/rng.hpp"
#include "cellfly/verify/campaign/campaign_config.hpp"

namespace cellfly::verify {
namespace {

TEST(Shard, ParsesAndRejects) {
  EXPECT_EQ(parse_shard("0/2"), (Shard{0, 2}));
  EXPECT_EQ(parse_shard("3/4"), (Shard{3, 4}));
  for (const char* bad : {"2/2", "1/0", "a/b", "1", "1/", "/2", "-1/2", "1/2x"}) {
    EXPECT_THROW((void)parse_shard(bad), std::invalid_argument) << bad;
  }
  EXPECT_EQ(to_string(Shard{1, 3}), "1/3");
  const Shard s{1, 3};
  EXPECT_TRUE(s.contains(4));
  EXPECT_FALSE(s.contains(5));
}

TEST(CampaignInstance, StationCountsInBlocksAndSeedsFromTheIndex) {
  CampaignConfig c;
  c.instances = 3;
  c.stations = {5, 8};
  c.seed = 42;
  EXPECT_EQ(c.total_instances(), 6u);
  EXPECT_EQ(campaign_instance(c, 0).stations, 5u);
  EXPECT_EQ(campaign_instance(c, 2).stations, 5u);
  EXPECT_EQ(campaign_instance(c, 3).stations, 8u);
  EXPECT_EQ(campaign_instance(c, 5).seed, core::instance_seed(42, 5));
  EXPECT_THROW((void)campaign_instance(c, 6), std::invalid_argument);
  const core::Scenario sc = make_instance_scenario(c, campaign_instance(c, 4));
  EXPECT_EQ(sc.stations.size(), 8u);
}

TEST(CampaignConfigJson, RoundTrips) {
  CampaignConfig c;
  c.instances = 7;
  c.stations = {4, 9, 16};
  c.seed = 18446744073709551615ULL;
  c.methods = {"paper", "global"};
  c.layout.layout = core::Layout::Hex;
  c.layout.radius = 420.5;
  c.layout.isd = 700.0;
  c.method_options.max_sequences = 123;
  c.method_options.branch_and_bound = false;
  const CampaignConfig back = campaign_config_from_json(to_json(c), "test");
  EXPECT_EQ(to_json(back), to_json(c));
  EXPECT_EQ(back.seed, c.seed);
  EXPECT_EQ(back.layout.layout, core::Layout::Hex);
  EXPECT_EQ(back.method_options.max_sequences, 123u);
}

TEST(CampaignConfigJson, DefaultsForMissingKeysAndErrorsForBadOnes) {
  const CampaignConfig d = campaign_config_from_json(nlohmann::json::object(), "t");
  EXPECT_EQ(to_json(d), to_json(CampaignConfig{}));
  // Keys written by cellfly into campaign.json are accepted.
  EXPECT_NO_THROW((void)campaign_config_from_json({{"shard", "0/2"}, {"version", "x"}}, "t"));
  EXPECT_THROW((void)campaign_config_from_json({{"instance", 3}}, "t"), std::invalid_argument);
  EXPECT_THROW((void)campaign_config_from_json({{"instances", -3}}, "t"), std::invalid_argument);
  EXPECT_THROW((void)campaign_config_from_json({{"instances", 0}}, "t"), std::invalid_argument);
  EXPECT_THROW((void)campaign_config_from_json({{"stations", {3, 0}}}, "t"), std::invalid_argument);
  EXPECT_THROW((void)campaign_config_from_json({{"methods", {"paper", "paper"}}}, "t"), std::invalid_argument);
  EXPECT_THROW((void)campaign_config_from_json({{"layout", {{"type", "square"}}}}, "t"), std::invalid_argument);
  EXPECT_THROW((void)campaign_config_from_json({{"layout", {{"radius", -1.0}}}}, "t"), std::invalid_argument);
  try {
    (void)campaign_config_from_json({{"layout", {{"raduis", 3.0}}}}, "my.json");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("my.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("raduis"), std::string::npos);
  }
}

// The same unknown-key message as the scenario reader's (core::unknown_keys), as an error.
TEST(CampaignConfigJson, UnknownKeyNamesPathAndSuggestion) {
  try {
    (void)campaign_config_from_json({{"layout", {{"raduis", 3.0}}}}, "my.json");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "my.json: unknown key \"raduis\" at layout.raduis (did you mean \"radius\"?)");
  }
  try {
    (void)campaign_config_from_json({{"instance", 3}}, "my.json");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "my.json: unknown key \"instance\" at the top level (did you mean \"instances\"?)");
  }
}

}  // namespace
}  // namespace cellfly::verify
