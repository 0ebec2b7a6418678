#include <gtest/gtest.h>

#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

const char* kMisspelt =
    R"({"stations": [[0, 0], [1.5, 0]], "radius": 1, "start": [-0.5, 0], "goal": [2, 0], "uav": {"vmax": 70}})";

TEST(UnknownKeysCli, PlanWarnsAndStillPlans) {
  TempDir dir;
  const auto sc = dir.write("m.json", kMisspelt);
  const CommandResult r = run_cellfly("plan '" + sc.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "cellfly: warning: " + sc.string() + ": unknown key \"vmax\" at uav.vmax (did you mean \"max_speed\"?)\n");
  EXPECT_NE(r.out.find("feasible: yes"), std::string::npos) << r.out;
}

TEST(UnknownKeysCli, StrictIsExitTwoWithTheSameLine) {
  TempDir dir;
  const auto sc = dir.write("m.json", kMisspelt);
  for (const char* command : {"plan", "verify", "tradeoff"}) {
    const CommandResult r = run_cellfly(std::string(command) + " '" + sc.string() + "' --strict");
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_EQ(r.err,
              "cellfly: error: " + sc.string() + ": unknown key \"vmax\" at uav.vmax (did you mean \"max_speed\"?)\n")
        << command;
    EXPECT_TRUE(r.out.empty()) << command << ": " << r.out;
  }
}

TEST(UnknownKeysCli, StrictCheckRejectsAnUnknownTrajectoryKey) {
  TempDir dir;
  const auto sc =
      dir.write("s.json", R"({"stations": [[0, 0], [1.5, 0]], "radius": 1, "start": [-0.5, 0], "goal": [2, 0]})");
  const auto tr = dir.write("t.json", R"({"waypoints": [[-0.5, 0], [2, 0]], "time": [0, 1]})");
  const CommandResult warned = run_cellfly("check '" + sc.string() + "' '" + tr.string() + "'");
  EXPECT_EQ(warned.exit_code, 0) << warned.err;
  const std::string line = tr.string() + ": unknown key \"time\" at the top level (did you mean \"times\"?)";
  EXPECT_NE(warned.err.find("cellfly: warning: " + line + "\n"), std::string::npos) << warned.err;
  const CommandResult strict = run_cellfly("check '" + sc.string() + "' '" + tr.string() + "' --strict");
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_EQ(strict.err, "cellfly: error: " + line + "\n");
}

TEST(UnknownKeysCli, QueriesFileKeysAreChecked) {
  TempDir dir;
  const auto sc =
      dir.write("s.json", R"({"stations": [[0, 0], [1.5, 0]], "radius": 1, "start": [-0.5, 0], "goal": [2, 0]})");
  const auto q = dir.write("q.json", R"([{"start": [-0.5, 0], "goal": [2, 0], "goals": [1, 0]}])");
  const CommandResult r = run_cellfly("plan '" + sc.string() + "' --queries '" + q.string() + "' --strict");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "cellfly: error: " + q.string() + ": unknown key \"goals\" at queries[0].goals (did you mean \"goal\"?)\n");
}

}  // namespace
}  // namespace cellfly::test
