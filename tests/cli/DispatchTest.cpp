#include <gtest/gtest.h>

#include "CliTestSupport.h"

namespace octotrav::cli_test {
namespace {

TEST(Dispatch, EverySubcommandHasHelpOnStdout) {
  for (const char* cmd : {"build", "info", "query", "export"}) {
    const RunResult r = runOctotrav({cmd, "--help"});
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find(std::string("usage: octotrav ") + cmd), std::string::npos) << r.out;
  }
  const RunResult top = runOctotrav({"--help"});
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("query"), std::string::npos);
}

TEST(Dispatch, UnknownOrMissingCommandIsBadUsage) {
  const RunResult none = runOctotrav({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.out, "");
  const RunResult unknown = runOctotrav({"frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("frobnicate"), std::string::npos) << unknown.err;
}

TEST(Dispatch, OtherPartsAnswerNotBuiltWhenAbsent) {
#if defined(OCTOTRAV_TEST_NO_TACTILE)
  const RunResult t = runOctotrav({"tactile", "render"});
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find("not built"), std::string::npos) << t.err;
#endif
#if defined(OCTOTRAV_TEST_NO_SCENARIOS)
  const RunResult s = runOctotrav({"scenario", "run", "--all"});
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("not built"), std::string::npos) << s.err;
#endif
#if !defined(OCTOTRAV_TEST_NO_TACTILE) && !defined(OCTOTRAV_TEST_NO_SCENARIOS)
  GTEST_SKIP() << "tactile and scenario commands are built; their parts test them";
#endif
}

}  // namespace
}  // namespace octotrav::cli_test
