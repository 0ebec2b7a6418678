#include <gtest/gtest.h>

#include <limits>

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
  c.method_options.set("max_sequences", 123LL);
  c.method_options.set("branch_and_bound", false);
  c.method_options.set("global_search", std::string("corners"));
  const CampaignConfig back = campaign_config_from_json(to_json(c), "test");
  EXPECT_EQ(to_json(back), to_json(c));
  EXPECT_EQ(back.seed, c.seed);
  EXPECT_EQ(back.layout.layout, core::Layout::Hex);
  EXPECT_EQ(back.method_options.count("max_sequences"), 123);
  EXPECT_FALSE(back.method_options.enabled("branch_and_bound"));
  EXPECT_EQ(back.method_options.choice("global_search"), "corners");
}

// method_options takes every parameter of every method (the one table of
// core::method_descriptions()), each checked against its kind and range.
TEST(CampaignConfigJson, MethodOptionsFollowTheMethodTable) {
  const CampaignConfig c = campaign_config_from_json(
      {{"method_options",
        {{"tolerance", 1e-9}, {"quantisation", 3}, {"max_expansions", 50}, {"optimum_floor", false}}}},
      "t");
  EXPECT_EQ(c.method_options.real("tolerance"), 1e-9);
  EXPECT_EQ(c.method_options.count("quantisation"), 3);
  EXPECT_EQ(c.method_options.count("max_expansions"), 50);
  EXPECT_FALSE(c.method_options.enabled("optimum_floor"));
  EXPECT_TRUE(c.method_options.enabled("branch_and_bound"));  // not given: the default
  // A whole number is a valid real.
  EXPECT_EQ(campaign_config_from_json({{"method_options", {{"tolerance", 1}}}}, "t").method_options.real("tolerance"),
            1.0);
  const auto message = [](const nlohmann::json& options) {
    try {
      (void)campaign_config_from_json({{"method_options", options}}, "c.json");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"quantisaton", 3}})
                .rfind("c.json: method_options: unknown method parameter \"quantisaton\" "
                       "(did you mean \"quantisation\"?)",
                       0),
            0u)
      << message({{"quantisaton", 3}});
  EXPECT_EQ(message({{"quantisation", 0}}),
            "c.json: method_options: quantisation must be a whole number >= 1 and <= "
            "2147483647, got 0");
  EXPECT_EQ(message({{"quantisation", 2.5}}),
            "c.json: method_options: quantisation must be a whole number >= 1 and <= 2147483647, got 2.5");
  EXPECT_EQ(message({{"tolerance", -1.0}}), "c.json: method_options: tolerance must be a number > 0, got -1");
  EXPECT_EQ(message({{"branch_and_bound", 1}}),
            "c.json: method_options: branch_and_bound must be on or off (true or false), got 1");
  EXPECT_EQ(message({{"global_search", "corner"}}),
            "c.json: method_options: global_search must be auto, intervals or corners, got \"corner\" (did you mean "
            "\"corners\"?)");
  EXPECT_EQ(message(nlohmann::json::array()), "c.json: \"method_options\" must be an object");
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

// "outage": the limits of every instance, stored only when given, checked like the scenario's.
TEST(CampaignConfigJson, OutageLimits) {
  const CampaignConfig c = campaign_config_from_json({{"outage", {{"max_duration_s", 5.0}}}}, "t");
  EXPECT_EQ(c.outage.max_duration_s, 5.0);
  EXPECT_FALSE(c.outage.total_duration_s.has_value());
  EXPECT_EQ(to_json(c)["outage"], nlohmann::json({{"max_duration_s", 5.0}}));
  EXPECT_EQ(to_json(campaign_config_from_json(to_json(c), "t")), to_json(c));
  EXPECT_FALSE(to_json(CampaignConfig{}).contains("outage"));
  const core::Scenario sc = make_instance_scenario(c, campaign_instance(c, 0));
  EXPECT_EQ(sc.outage.max_duration_s, 5.0);
  const CampaignConfig both =
      campaign_config_from_json({{"outage", {{"max_duration_s", 0.0}, {"total_duration_s", 12}}}}, "t");
  EXPECT_EQ(both.outage.total_duration_s, 12.0);
  for (const nlohmann::json& bad : {nlohmann::json({{"max_duration_s", -1.0}}), nlohmann::json({{"max_s", 1.0}}),
                                    nlohmann::json({{"total_duration_s", "5"}}), nlohmann::json::array({5})}) {
    try {
      (void)campaign_config_from_json({{"outage", bad}}, "my.json");
      ADD_FAILURE() << bad.dump();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("outage"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("my.json"), std::string::npos) << e.what();
    }
  }
  CampaignConfig nan_limit;
  nan_limit.outage.max_duration_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate(nan_limit), std::invalid_argument);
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
