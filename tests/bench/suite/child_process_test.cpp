#include "bench/suite/child_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/unique_temp_path.hpp"

namespace peacock::bench {
namespace {

TEST(ChildProcess, ReportsExitCodesAndSignals) {
  const ChildExit ok = waitChild(startChild({"/bin/sh", "-c", "exit 0"}, ""));
  EXPECT_FALSE(ok.signaled);
  EXPECT_EQ(ok.exit_code, 0);
  const ChildExit three = waitChild(startChild({"/bin/sh", "-c", "exit 3"}, ""));
  EXPECT_EQ(three.exit_code, 3);
  EXPECT_EQ(three.describe(), "exit code 3");
  const ChildExit segv = waitChild(startChild({"/bin/sh", "-c", "kill -SEGV $$"}, ""));
  EXPECT_TRUE(segv.signaled);
  EXPECT_EQ(segv.signal, SIGSEGV);
  EXPECT_EQ(segv.describe().rfind("signal 11 (", 0), 0u) << segv.describe();
  // Issue 27 item 11: a program that cannot be executed is an error of the caller, not an
  // exit code 127 that reads like the program's own failure.
  EXPECT_THROW(startChild({"/nonexistent/program"}, ""), ChildStartError);
  EXPECT_THROW(startChild({"no-such-program-on-path-xyz"}, ""), ChildStartError);
  const auto plain = peacock::testing::uniqueTempPath("peacock_not_executable", ".txt");
  std::ofstream(plain) << "echo hello\n";
  std::filesystem::permissions(
      plain, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  EXPECT_THROW(startChild({plain.string()}, ""), ChildStartError);  // not executable
  EXPECT_EQ(findExecutable(plain.string()), "");
  std::filesystem::remove(plain);
  EXPECT_EQ(waitChild(startChild({"/bin/sh", "-c", "exit 127"}, "")).exit_code, 127);
}

TEST(ChildProcess, FindsExecutablesAsExecDoes) {
  EXPECT_EQ(findExecutable("/bin/sh"), "/bin/sh");
  EXPECT_FALSE(findExecutable("sh").empty());
  EXPECT_EQ(findExecutable("/nonexistent/program"), "");
  EXPECT_EQ(findExecutable("no-such-program-on-path-xyz"), "");
  EXPECT_EQ(findExecutable("/tmp"), "");  // a folder
  EXPECT_EQ(findExecutable(""), "");
}

TEST(ChildProcess, WritesOutputToTheLogAndKillGroupEndsGrandchildren) {
  const auto log = peacock::testing::uniqueTempPath("peacock_child_log", ".txt");
  EXPECT_EQ(waitChild(startChild({"/bin/sh", "-c", "echo out; echo err >&2"}, log)).exit_code, 0);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "out\nerr\n");
  std::filesystem::remove(log);

  const pid_t pid = startChild({"/bin/sh", "-c", "sleep 30 & wait"}, "");
  EXPECT_FALSE(pollChild(pid).has_value());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  killGroup(pid);
  const ChildExit e = waitChild(pid);
  EXPECT_TRUE(e.signaled);
  EXPECT_EQ(e.signal, SIGKILL);
}

TEST(ChildProcess, KnowsItsOwnExecutable) {
  EXPECT_NE(selfExecutable().find("bench_tests"), std::string::npos) << selfExecutable();
}

}  // namespace
}  // namespace peacock::bench
