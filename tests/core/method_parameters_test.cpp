#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "cellfly/core/baselines/method2_planner.hpp"
#include "cellfly/core/method_description.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/core/scenario.hpp"
#include "cellfly/core/text/nearest_name.hpp"

namespace cellfly::core {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(NearestName, EditDistanceCountsSingleEdits) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);       // k->s, e->i, +g
  EXPECT_EQ(edit_distance("tolernace", "tolerance"), 1u);  // one transposition
  EXPECT_EQ(edit_distance("Radius", "radius"), 0u);        // case folded
  EXPECT_EQ(edit_distance("r", "radius"), 5u);
}

TEST(NearestName, SuggestsOnlyPlausibleMisspellings) {
  const std::vector<std::string> keys{"radius", "radii", "max_speed", "speed"};
  EXPECT_EQ(nearest_name("raduis", keys), "radius");  // transposition
  EXPECT_EQ(nearest_name("radi", keys), "radii");     // one edit (and a prefix of both: the nearer wins)
  EXPECT_EQ(nearest_name("max_sped", keys), "max_speed");
  EXPECT_EQ(nearest_name("max", keys), "max_speed");  // a prefix
  EXPECT_FALSE(nearest_name("altitude", keys).has_value());
  EXPECT_FALSE(nearest_name("radius", keys).has_value());  // the word itself is not a suggestion
  EXPECT_EQ(did_you_mean_text("sped", keys), " (did you mean \"speed\"?)");
  EXPECT_EQ(did_you_mean_text("zzz", keys), "");
}

TEST(MethodTable, EveryMethodHasAUniqueNameAndValidDefaults) {
  std::set<std::string> names;
  std::set<std::string> flags;
  for (const MethodDescription& m : method_descriptions()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_FALSE(m.summary.empty()) << m.name;
    ASSERT_TRUE(m.make) << m.name;
    const std::unique_ptr<Planner> planner = m.make(MethodParameters{});
    EXPECT_EQ(planner->name(), m.name);
    for (const ParameterSpec& p : m.parameters) {
      EXPECT_NO_THROW(p.check(p.default_value)) << p.name;
      EXPECT_EQ(find_parameter(p.name)->cli_flag(), p.cli_flag()) << p.name;  // shared: one description
      EXPECT_FALSE(p.help.empty()) << p.name;
      EXPECT_EQ(p.cli_flag().rfind("--", 0), 0u) << p.name;
    }
  }
  for (const ParameterSpec& p : all_parameters()) EXPECT_TRUE(flags.insert(p.cli_flag()).second) << p.cli_flag();
  EXPECT_EQ(error_of([] { (void)method_description("papr"); }),
            "unknown method \"papr\" (did you mean \"paper\"?) (known: paper, visibility, method1, method2, global, "
            "outage, outage-dp)");
}

TEST(MethodTable, FlagsFollowTheNamesUnlessGiven) {
  EXPECT_EQ(find_parameter("max_iterations")->cli_flag(), "--max-iterations");
  EXPECT_EQ(find_parameter("quantisation")->cli_flag(), "--q");
  EXPECT_EQ(find_parameter("branch_and_bound")->cli_flag(), "--no-bound");
  EXPECT_EQ(find_parameter("no_such"), nullptr);
}

TEST(MethodParameters, ChecksKindAndRangeAndKeepsDefaults) {
  MethodParameters p;
  EXPECT_FALSE(p.given("tolerance"));
  EXPECT_EQ(p.real("tolerance"), 1e-12);  // AlternatingOptions' default
  EXPECT_EQ(p.count("quantisation"), 8);
  EXPECT_TRUE(p.enabled("branch_and_bound"));
  EXPECT_EQ(p.choice("global_search"), "auto");
  p.set("tolerance", 3LL);  // a whole number is a real one
  EXPECT_EQ(p.real("tolerance"), 3.0);
  p.set_text("quantisation", "5");
  EXPECT_EQ(p.count("quantisation"), 5);
  p.set_text("branch_and_bound", "off");
  EXPECT_FALSE(p.enabled("branch_and_bound"));
  EXPECT_EQ(p.given_names(), (std::vector<std::string>{"branch_and_bound", "quantisation", "tolerance"}));

  EXPECT_EQ(error_of([&] { p.set("tolerance", 0.0); }), "tolerance must be a number > 0, got 0");
  EXPECT_EQ(error_of([&] { p.set("tolerance", std::nan("")); }), "tolerance must be a number > 0, got nan");
  EXPECT_EQ(error_of([&] { p.set_text("tolerance", "1e-9x"); }), "tolerance must be a number > 0, got \"1e-9x\"");
  EXPECT_EQ(error_of([&] { p.set_text("max_sequences", "0"); }), "max_sequences must be a whole number >= 1, got 0");
  EXPECT_EQ(error_of([&] { p.set_text("max_sequences", "2.5"); }),
            "max_sequences must be a whole number >= 1, got \"2.5\"");
  EXPECT_EQ(error_of([&] { p.set_text("max_sequences", "99999999999999999999"); }),
            "max_sequences must be a whole number >= 1, got \"99999999999999999999\"");
  EXPECT_EQ(error_of([&] { p.set("branch_and_bound", std::string("yes")); }),
            "branch_and_bound must be on or off (true or false), got yes");
  EXPECT_EQ(error_of([&] { p.set("global_search", std::string("Corners")); }),
            "global_search must be auto, intervals or corners, got \"Corners\" (did you mean \"corners\"?)");
  EXPECT_EQ(
      error_of([&] {
        p.set("quantisaton", 2LL);
      }).rfind("unknown method parameter \"quantisaton\" (did you mean \"quantisation\"?) (known: tolerance, ", 0),
      0u);
  EXPECT_EQ(p.count("quantisation"), 5);  // a refused value leaves the old one
}

// The registry builds each method with its parameters: method2 with Q = 1 takes the lens
// midpoint, hand-computed for these two unit disks (see baselines_test).
TEST(MethodParameters, ReachThePlannerTheyDescribe) {
  const Scenario sc = make_scenario({{0.0, 0.0}, {1.6, 0.0}}, 1.0, {0.0, -0.9}, {1.6, -0.9});
  MethodParameters p;
  p.set("quantisation", 1LL);
  EXPECT_NEAR(make_planner("method2", p)->plan(sc).length, 2.0 * std::sqrt(1.45), 1e-12);
  // The paper method's cap on sequences: 1 sequence on a map that needs more is a limit.
  const paper::SequenceSearchOptions s = paper::paper_search_options(p);
  EXPECT_EQ(s.max_sequences, paper::SequenceSearchOptions{}.max_sequences);
  p.set("max_sequences", 7LL);
  p.set("optimum_floor", false);
  EXPECT_EQ(paper::paper_search_options(p).max_sequences, 7u);
  EXPECT_FALSE(paper::paper_search_options(p).optimum_floor);
}

}  // namespace
}  // namespace cellfly::core
