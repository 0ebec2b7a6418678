#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"

namespace cellfly::test {
namespace {

std::size_t line_count(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

// docs/methods.md carries the parameter table as `cellfly methods --markdown` prints it.
TEST(MethodsCommand, DocsTableIsTheGeneratedOne) {
  const CommandResult r = run_cellfly("methods --markdown");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string doc = read_file(source_path("docs/methods.md"));
  const std::string begin = "<!-- BEGIN methods table: cellfly methods --markdown -->\n";
  const std::string end = "<!-- END methods table -->";
  const std::size_t b = doc.find(begin);
  const std::size_t e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), r.out)
      << "regenerate the table: cellfly methods --markdown";
  EXPECT_NE(r.out.find("| `method2` | `quantisation` | `--q N` | integer | 8 | >= 1"), std::string::npos) << r.out;
}

TEST(MethodsCommand, ListsEveryMethodWithItsFlags) {
  const CommandResult r = run_cellfly("methods");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = "\n" + r.out;
  for (const char* m : {"paper: ", "visibility: ", "method1: ", "method2: ", "global: "}) {
    EXPECT_NE(text.find(std::string("\n") + m), std::string::npos) << m;  // each method starts a line
  }
  EXPECT_NE(r.out.find("--no-bound"), std::string::npos);
  EXPECT_NE(r.out.find("--global-search WORD"), std::string::npos);
}

TEST(MisspeltArguments, UnknownCommandSuggestsTheNearOne) {
  const CommandResult r = run_cellfly("plna x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("unknown command \"plna\" (did you mean \"plan\"?)"), std::string::npos) << r.err;
}

TEST(MisspeltArguments, UnknownOptionSuggestsTheNearOne) {
  const std::string scenario = source_path("examples/scenarios/default.json");
  CommandResult r = run_cellfly("plan '" + scenario + "' --tolernce 1e-9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("unknown option --tolernce for plan (did you mean \"--tolerance\"?)"), std::string::npos)
      << r.err;
  r = run_cellfly("campaign merge --outt x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option --outt for campaign merge (did you mean \"--out\"?)"), std::string::npos)
      << r.err;
  r = run_cellfly("plan '" + scenario + "' --method papr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("unknown method \"papr\" (did you mean \"paper\"?)"), std::string::npos) << r.err;
}

TEST(MisspeltArguments, OutOfRangeValuesGetOneShortLine) {
  const std::string scenario = source_path("examples/scenarios/default.json");
  CommandResult r = run_cellfly("plan '" + scenario + "' --tolerance -3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "cellfly: error: --tolerance must be a number > 0, got -3\n");
  r = run_cellfly("plan '" + scenario + "' --method method2 --q 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "cellfly: error: --q must be a whole number >= 1 and <= 2147483647, got 0\n");
  r = run_cellfly("plan '" + scenario + "' --method global --global-search corner");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "cellfly: error: --global-search must be auto, intervals or corners, got \"corner\" (did you "
            "mean \"corners\"?)\n");
  r = run_cellfly("campaign --radius -1 --out x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_LT(r.err.size(), 120u) << r.err;  // no range printed up to the largest double
  EXPECT_NE(r.err.find("--radius: must be a positive number, got \"-1\""), std::string::npos) << r.err;
}

TEST(MisspeltArguments, AParameterOfAnotherMethodIsIgnoredWithAWarning) {
  const std::string scenario = source_path("examples/scenarios/default.json");
  const CommandResult with_q = run_cellfly("plan '" + scenario + "' --q 3 --json -");
  const CommandResult plain = run_cellfly("plan '" + scenario + "' --json -");
  ASSERT_EQ(with_q.exit_code, 0) << with_q.err;
  EXPECT_NE(with_q.err.find("cellfly: warning: --q is not a parameter of method paper; ignored"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(with_q.out)["length"], nlohmann::json::parse(plain.out)["length"]);
}

}  // namespace
}  // namespace cellfly::test
