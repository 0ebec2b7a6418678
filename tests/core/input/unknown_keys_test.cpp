#include <gtest/gtest.h>

#include <array>
#include <string>
#include <string_view>

#include "cellfly/core/input/did_you_mean.hpp"
#include "cellfly/core/input/input_warnings.hpp"
#include "cellfly/core/input/known_keys.hpp"
#include "cellfly/core/scenario_json.hpp"

namespace cellfly::core {
namespace {

using std::literals::string_view_literals::operator""sv;

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("radius", "radius"), 0u);
  EXPECT_EQ(edit_distance("raduis", "radius"), 1u);   // one adjacent swap "iu" -> "ui"
  EXPECT_EQ(edit_distance("radis", "radius"), 1u);    // one insertion
  EXPECT_EQ(edit_distance("Radius", "radius"), 0u);   // case does not count
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k->s, e->i, +g
  EXPECT_EQ(edit_distance("snr_min", "snr_min_db"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
}

TEST(DidYouMean, SuggestsNearMissesAndPrefixesOnly) {
  constexpr std::array names{"radius"sv, "radii"sv, "stations"sv, "snr_min_db"sv, "speed"sv};
  EXPECT_EQ(did_you_mean("raduis", names), "radius");
  EXPECT_EQ(did_you_mean("station", names), "stations");
  EXPECT_EQ(did_you_mean("snr_min", names), "snr_min_db");  // distance 3 > 10/4 + ..., but a prefix
  EXPECT_EQ(did_you_mean("spede", names), "speed");         // one swap
  EXPECT_FALSE(did_you_mean("colour", names).has_value());
  EXPECT_FALSE(did_you_mean("r", names).has_value());  // too short for a prefix, 4 edits from radii
}

TEST(UnknownKeys, NamesKeyPathAndSuggestion) {
  constexpr std::array names{"speed"sv, "max_speed"sv};
  constexpr std::array aliases{std::pair{"vmax"sv, "max_speed"sv}};
  const nlohmann::json uav = {{"speed", 30}, {"vmax", 70}, {"colour", "red"}};
  const auto got = unknown_keys(uav, "uav", {names, aliases});
  ASSERT_EQ(got.size(), 2u);  // nlohmann orders object keys: colour, speed, vmax
  EXPECT_EQ(got[0], "unknown key \"colour\" at uav.colour");
  EXPECT_EQ(got[1], "unknown key \"vmax\" at uav.vmax (did you mean \"max_speed\"?)");
  EXPECT_EQ(unknown_keys({{"spede", 1}}, "", {names})[0],
            "unknown key \"spede\" at the top level (did you mean \"speed\"?)");
  EXPECT_TRUE(unknown_keys({{"speed", 1}}, "uav", {names}).empty());
}

TEST(InputWarnings, StrictThrowsTheSameLine) {
  InputWarnings lenient;
  lenient.add("s.json", "unknown key \"r\" at the top level");
  ASSERT_EQ(lenient.messages().size(), 1u);
  EXPECT_EQ(lenient.messages()[0], "s.json: unknown key \"r\" at the top level");
  InputWarnings strict(InputWarnings::Policy::Strict);
  try {
    strict.add("s.json", "unknown key \"r\" at the top level");
    FAIL() << "no exception";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "s.json: unknown key \"r\" at the top level");
  }
}

TEST(InputWarnings, KeepsTwentyAndCountsTheRest) {
  InputWarnings w;
  for (int i = 0; i < 25; ++i) w.add("f", "m" + std::to_string(i));
  const auto m = w.messages();
  ASSERT_EQ(m.size(), 21u);
  EXPECT_EQ(m[19], "f: m19");
  EXPECT_EQ(m[20], "... and 5 more warnings");
}

const char* kMisspelt = R"({"stations": [{"x": 0, "y": 0, "r": 400}, [800, 0]], "raduis": 500, "radius": 500,
  "start": [0, 0], "goal": [800, 0], "uav": {"vmax": 70}, "queries": [{"start": [0, 0], "goal": [1, 0], "via": 3}]})";

TEST(ScenarioUnknownKeys, EachIsAWarningWithItsPath) {
  InputWarnings w;
  const Scenario sc = parse_scenario(kMisspelt, "m.json", w);
  EXPECT_EQ(sc.stations[0].radius, 500.0);  // "r" was not read as the radius
  const std::vector<std::string> expected{
      "m.json: unknown key \"raduis\" at the top level (did you mean \"radius\"?)",
      "m.json: unknown key \"r\" at stations[0].r (did you mean \"radius\"?)",
      "m.json: unknown key \"via\" at queries[0].via",
      "m.json: unknown key \"vmax\" at uav.vmax (did you mean \"max_speed\"?)",
  };
  EXPECT_EQ(w.messages(), expected);
}

TEST(ScenarioUnknownKeys, StrictStopsAtTheFirst) {
  InputWarnings w(InputWarnings::Policy::Strict);
  try {
    (void)parse_scenario(kMisspelt, "m.json", w);
    FAIL() << "no exception";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "m.json: unknown key \"raduis\" at the top level (did you mean \"radius\"?)");
  }
}

TEST(ScenarioUnknownKeys, TheWrittenFormatHasNone) {
  Scenario sc = make_scenario({{0, 0}, {800, 0}}, 500, {0, 0}, {800, 0});
  sc.queries.push_back({{0, 0}, {10, 0}});
  InputWarnings w(InputWarnings::Policy::Strict);
  EXPECT_NO_THROW((void)parse_scenario(scenario_to_json(sc), "back.json", w));
}

TEST(ScenarioUnknownKeys, LinkKeysAreChecked) {
  InputWarnings w;
  (void)parse_scenario(R"({"stations": [[0, 0]], "link": {"snr_min": 20}, "start": [0, 0], "goal": [0, 0]})", "l.json",
                       w);
  ASSERT_EQ(w.messages().size(), 1u);
  EXPECT_EQ(w.messages()[0], "l.json: unknown key \"snr_min\" at link.snr_min (did you mean \"snr_min_db\"?)");
}

}  // namespace
}  // namespace cellfly::core
