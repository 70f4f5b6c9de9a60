// SIGINT and SIGTERM as the loops see them (exec/stop_signal.hpp): during a run they only ask
// for a stop; after it, the first one is let pass (a node's teardown goes on to its files and
// its exit status) and a second one has its default action. Each case in a child process, whose
// wait status says what the signals did.
#include <gtest/gtest.h>

#include <csignal>

#include <sys/wait.h>
#include <unistd.h>

#include "tecs/exec/stop_signal.hpp"

namespace tecs::exec {
namespace {

// The wait status of a child that runs body and exits with its return value.
template <typename Body>
int in_a_child(Body body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST(StopOnSignal, DuringTheRunASignalOnlyAsksForAStop) {
  const int status = in_a_child([] {
    const StopOnSignal stop;
    std::raise(SIGTERM);
    std::raise(SIGINT);
    return stop_requested() && stop_signal() == SIGINT ? 0 : 1;
  });
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(StopOnSignal, AfterTheRunTheFirstSignalIsLetPassAndTheSecondKills) {
  const int once = in_a_child([] {
    { const StopOnSignal run; }
    std::raise(SIGTERM);
    return 7;  // the teardown's own exit status
  });
  ASSERT_TRUE(WIFEXITED(once)) << "one late SIGTERM killed the teardown: signal " << WTERMSIG(once);
  EXPECT_EQ(WEXITSTATUS(once), 7);

  const int twice = in_a_child([] {
    { const StopOnSignal run; }
    std::raise(SIGTERM);
    std::raise(SIGINT);
    return 7;
  });
  ASSERT_TRUE(WIFSIGNALED(twice)) << "a second late signal did not end a hung teardown";
  EXPECT_EQ(WTERMSIG(twice), SIGINT);
}

TEST(StopOnSignal, ANewRunStartsWithNoStopAskedAndCountsLateSignalsAfresh) {
  const int status = in_a_child([] {
    { const StopOnSignal first; }
    std::raise(SIGTERM);  // one late signal after the first run
    const StopOnSignal second;
    if (stop_requested()) return 1;
    std::raise(SIGTERM);
    return stop_requested() ? 0 : 2;
  });
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace tecs::exec
