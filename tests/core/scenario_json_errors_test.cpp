#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/scenario_limits.hpp"
#include "support/scenario_error_cases.hpp"

namespace cellfly::core {
namespace {

using cellfly::testing::ScenarioErrorCase;

std::string message_of(const std::string& text) {
  try {
    (void)parse_scenario(text, "t.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

class ScenarioErrorTable : public ::testing::TestWithParam<ScenarioErrorCase> {};

TEST_P(ScenarioErrorTable, GivesItsMessage) {
  const ScenarioErrorCase& c = GetParam();
  const std::string expected = "t.json: " + c.message;
  const std::string got = message_of(c.text);
  if (c.prefix) {
    EXPECT_EQ(got.substr(0, expected.size()), expected) << got;
  } else {
    EXPECT_EQ(got, expected);
  }
  EXPECT_EQ(got.find('\n'), std::string::npos) << "one line only";
}

INSTANTIATE_TEST_SUITE_P(Loader, ScenarioErrorTable, ::testing::ValuesIn(cellfly::testing::scenario_error_cases()),
                         [](const auto& info) { return info.param.label; });

// The table's cases differ from a valid file only in the one thing they test: the valid
// neighbours load.
TEST(ScenarioErrors, ValidNeighboursLoad) {
  const Scenario sc =
      parse_scenario(cellfly::testing::with_stations(R"("radius": 500, "start": [0, 0], "goal": [800, 0])"));
  ASSERT_EQ(sc.stations.size(), 2u);
  EXPECT_EQ(sc.stations[1].id, "g1");
  EXPECT_DOUBLE_EQ(sc.stations[1].radius, 500.0);
  const Scenario linked =
      parse_scenario(cellfly::testing::with_stations(R"("link": {}, "start": [0, 0], "goal": [800, 0])"));
  // Default budget: sqrt(10^5.41 - 77.5^2) = sqrt(257039.58 - 6006.25) = 501.03 m.
  EXPECT_NEAR(linked.stations[0].radius, 501.03, 0.01);
  // Limits are inclusive.
  EXPECT_NO_THROW(
      (void)parse_scenario(R"({"stations": [[1e9, -1e9]], "radius": 1e9, "start": [1e9, -1e9], "goal": [1e9, -1e9]})"));
  EXPECT_NO_THROW((void)parse_scenario(R"({"stations": [[0, 0]], "radius": 1e-3, "start": [0, 0], "goal": [0, 0]})"));
  // Precision: a 1 m disk has a 2e-9 m tolerance. Doubles are 2^-31 = 4.7e-10 m apart at
  // 4e6 m (accepted) and 2^-29 = 1.9e-9 m at 1e7 m, more than half the tolerance (refused).
  EXPECT_NO_THROW(
      (void)parse_scenario(R"({"stations": [[4e6, 0]], "radius": 1, "start": [4e6, 0], "goal": [4e6, 0]})"));
  EXPECT_THROW((void)parse_scenario(R"({"stations": [[1e7, 0]], "radius": 1, "start": [1e7, 0], "goal": [1e7, 0]})"),
               ScenarioError);
  // UTM-like coordinates with 20 m cells: 5e6 m northings, step 2^-30 = 9.3e-10 m, tolerance 2.1e-8 m.
  EXPECT_NO_THROW(
      (void)parse_scenario(R"({"stations": [[6e5, 5e6]], "radius": 20, "start": [6e5, 5e6], "goal": [6e5, 5e6]})"));
  // Ids are compared as given: "a" and "A" are different stations.
  EXPECT_NO_THROW((void)parse_scenario(
      R"({"stations": [{"id": "a", "x": 0, "y": 0}, {"id": "A", "x": 1, "y": 0}], "radius": 5, "start": [0, 0], "goal": [1, 0]})"));
}

TEST(ScenarioErrors, TooManyStations) {
  std::string text = R"({"radius": 500, "start": [0, 0], "goal": [0, 0], "stations": [)";
  text.reserve(text.size() + 6 * (kMaxStations + 1) + 8);
  for (std::size_t i = 0; i <= kMaxStations; ++i) text += i ? ",[0,0]" : "[0,0]";
  text += "]}";
  EXPECT_EQ(message_of(text), "t.json: too many stations (1000001 > 1,000,000)");
}

// The JSON parser and the document's destructor are iterative: depth costs no stack.
TEST(ScenarioErrors, DeeplyNestedArrays) {
  // 100,000 levels: 80 bytes of an 8 MiB stack per level would already overflow a recursive parser.
  const std::size_t depth = 100000;
  EXPECT_EQ(message_of(std::string(depth, '[') + std::string(depth, ']')),
            "t.json: the top level must be a JSON object, got array");
  EXPECT_EQ(message_of(R"({"stations": )" + std::string(1000, '[') + std::string(1000, ']') + "}")
                .rfind("t.json: stations[0] must be [x, y], got an array of 1", 0),
            0u);
  EXPECT_EQ(message_of(std::string(1000, '[')).rfind("t.json: not valid JSON: parse error at line 1, column 1001", 0),
            0u);
}

std::filesystem::path temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("cellfly_loader_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

std::string load_message(const std::filesystem::path& path) {
  try {
    (void)load_scenario(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioFileErrors, MissingFile) {
  const auto path = temp_dir() / "absent.json";
  EXPECT_EQ(load_message(path), path.string() + ": no such file");
}

TEST(ScenarioFileErrors, Directory) {
  const auto dir = temp_dir();
  EXPECT_EQ(load_message(dir), dir.string() + ": is a directory, not a scenario file");
}

TEST(ScenarioFileErrors, EmptyPath) { EXPECT_EQ(load_message(""), "no scenario file given (empty path)"); }

TEST(ScenarioFileErrors, EmptyFile) {
  const auto path = temp_dir() / "empty.json";
  std::ofstream(path).close();
  EXPECT_EQ(load_message(path), path.string() + ": empty file (expected a JSON object)");
}

// A device that never ends: the reader stops at the size cap instead of exhausting memory
// (a 1 MiB cap here; the default of 256 MiB takes seconds under the sanitizers).
TEST(ScenarioFileErrors, EndlessInputStopsAtTheCap) {
  if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  std::string message = "(no error)";
  try {
    (void)load_scenario("/dev/zero", 1u << 20);
  } catch (const ScenarioError& e) {
    message = e.what();
  }
  EXPECT_EQ(message, "/dev/zero: larger than 1 MiB, too large for a scenario file");
}

TEST(ScenarioFileErrors, FileAboveTheCap) {
  const auto path = temp_dir() / "big.json";
  std::ofstream(path) << std::string(1001, ' ');
  std::string message = "(no error)";
  try {
    (void)load_scenario(path, 1000);
  } catch (const ScenarioError& e) {
    message = e.what();
  }
  EXPECT_EQ(message, path.string() + ": larger than 1000 bytes, too large for a scenario file");
  EXPECT_EQ(kMaxScenarioBytes, 256u << 20);
}

TEST(ScenarioFileErrors, NameDefaultsToTheFileStem) {
  const auto path = temp_dir() / "corridor.json";
  std::ofstream(path) << R"({"stations": [[0, 0]], "radius": 5, "start": [0, 0], "goal": [1, 0]})";
  EXPECT_EQ(load_scenario(path).name, "corridor");
}

}  // namespace
}  // namespace cellfly::core
