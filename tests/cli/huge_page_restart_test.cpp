// cellfly restarts itself once with glibc's malloc on transparent huge pages unless
// GLIBC_TUNABLES is set (geometry::restart_with_huge_page_malloc): the restart must be invisible.
#include <gtest/gtest.h>

#include <string>

#include "run_command.hpp"

namespace cellfly::test {
namespace {

TEST(HugePageRestart, RestartedAndUnrestartedRunsAnswerAlike) {
  const std::string args = "generate --stations 40 --seed 2 --queries 3 --out -";
  const CommandResult restarted = run_cellfly(args, "env -u GLIBC_TUNABLES");
  const CommandResult as_is = run_cellfly(args, "env GLIBC_TUNABLES=glibc.malloc.hugetlb=0");
  ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
  ASSERT_EQ(as_is.exit_code, 0) << as_is.err;
  EXPECT_NE(restarted.out.find("\"stations\""), std::string::npos);
  EXPECT_EQ(restarted.out, as_is.out);
  EXPECT_EQ(restarted.err, as_is.err);
}

TEST(HugePageRestart, ArgumentsAndExitCodesSurviveTheRestart) {
  const CommandResult version = run_cellfly("--version", "env -u GLIBC_TUNABLES");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out, std::string("cellfly ") + CELLFLY_VERSION + "\n");  // printed once
  const CommandResult bad = run_cellfly("plan --method no-such-method nowhere.json", "env -u GLIBC_TUNABLES");
  EXPECT_EQ(bad.exit_code, run_cellfly("plan --method no-such-method nowhere.json", "env GLIBC_TUNABLES=x").exit_code);
  EXPECT_NE(bad.exit_code, 0);
}

}  // namespace
}  // namespace cellfly::test
