#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "support/run_command.hpp"
#include "support/xml_check.hpp"

namespace {

namespace fs = std::filesystem;
using cellfly::testing::quoted;
using cellfly::testing::run_command;

const std::string kExe = CELLFLY_EXE;
const std::string kDefault = std::string(CELLFLY_SOURCE_DIR) + "/examples/scenarios/default.json";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("cellfly_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

TEST(TradeoffCommand, PrintsSpeedsAndEndPointsAndWritesCsvAndSvg) {
  const fs::path dir = scratch("tradeoff");
  const auto r = run_command(kExe + " tradeoff " + quoted(kDefault) + " --csv " + quoted((dir / "t.csv").string()) +
                             " --svg " + quoted((dir / "t.svg").string()) + " --samples 41");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("minimum-power speed V_mp: 10.2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("minimum-energy speed V_mr: 18.3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(Tmin, E_Tmin)"), std::string::npos);
  EXPECT_NE(r.output.find("(T_Emin, Emin)"), std::string::npos);

  std::istringstream csv(read(dir / "t.csv"));
  std::string line;
  std::vector<std::array<double, 3>> rows;
  bool header = false;
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      EXPECT_EQ(line, "speed,time,energy");
      header = true;
      continue;
    }
    std::array<double, 3> v{};
    char c1 = 0;
    char c2 = 0;
    std::istringstream(line) >> v[0] >> c1 >> v[1] >> c2 >> v[2];
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), 41u);
  EXPECT_EQ(rows.front()[0], 70.0);  // Vmax of the default scenario
  EXPECT_NEAR(rows.back()[0], 18.3, 0.05);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_GT(rows[i][1], rows[i - 1][1]);
    EXPECT_LT(rows[i][2], rows[i - 1][2]);
    // T = D / V with the same D on every row.
    EXPECT_NEAR(rows[i][1] * rows[i][0], rows[0][1] * rows[0][0], 1e-6 * rows[0][1] * rows[0][0]);
  }
  const auto xml = cellfly::testing::check_xml(read(dir / "t.svg"));
  EXPECT_EQ(xml.problem, "");
  EXPECT_EQ(xml.count.at("polyline"), 2);  // the boundary and the dominated speeds
  fs::remove_all(dir);
}

TEST(TradeoffCommand, InfeasibleScenarioSaysSoAndExitsZero) {
  const fs::path dir = scratch("tradeoff_infeasible");
  {
    std::ofstream out(dir / "apart.json");
    out << R"({"stations": [{"id": "a", "x": 0, "y": 0, "radius": 100}, {"id": "b", "x": 1000, "y": 0, "radius": 100}],
               "start": [0, 0], "goal": [1000, 0]})";
  }
  const auto r = run_command(kExe + " tradeoff " + quoted((dir / "apart.json").string()) + " --csv " +
                             quoted((dir / "t.csv").string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("feasible: no (disconnected)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "t.csv"));
  fs::remove_all(dir);
}

TEST(TradeoffCommand, UnknownMethodIsBadInput) {
  const auto r = run_command(kExe + " tradeoff " + quoted(kDefault) + " --method simplex");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown method"), std::string::npos) << r.output;
}

}  // namespace
