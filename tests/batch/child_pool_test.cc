// The process pool of a batch (src/campaign/batch_runner.h) with real children (/bin/sh): the
// tail hook runs once, when every command has started and a worker is free, and the pool reaps
// only its own children, so a process the hook starts is still its owner's to wait for.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "campaign/batch_runner.h"

namespace tacsim::app {
namespace {

ChildCommand Sleep(double seconds) {
  return {{"/bin/sh", "-c", "sleep " + std::to_string(seconds)}, "/dev/null", -1};
}

TEST(ChildPoolTest, TheTailHookRunsOnceWhenTheLastCommandHasStartedAndAWorkerIsFree) {
  // 3 commands on 2 workers: the third starts when the short first ends; the hook must wait for
  // that start and for a free worker (the first or the second done)
  const std::vector<ChildCommand> commands = {Sleep(0.05), Sleep(0.6), Sleep(0.3)};
  size_t next = 0;
  std::vector<size_t> started, done;
  int tail_calls = 0;
  size_t started_at_tail = 0, done_at_tail = 0;
  const bool finished = RunDynamicPool(
      2,
      [&](ChildCommand* command, size_t* id) {
        if (next == commands.size()) return PoolNext::kDone;
        *command = commands[next];
        *id = next++;
        return PoolNext::kStart;
      },
      [&](size_t i) { started.push_back(i); },
      [&](size_t i, const ChildResult& result) {
        EXPECT_EQ(result.exit_code, 0) << "command " << i;
        done.push_back(i);
      },
      [&] {
        ++tail_calls;
        started_at_tail = started.size();
        done_at_tail = done.size();
      });
  ASSERT_TRUE(finished);
  EXPECT_EQ(tail_calls, 1) << "on_tail calls";
  EXPECT_EQ(started_at_tail, 3u) << "commands started when the tail hook ran";
  // three started on two workers and one free: two of them have finished by then
  EXPECT_EQ(done_at_tail, 2u) << "commands finished when the tail hook ran";
  EXPECT_EQ(done.size(), 3u);
}

TEST(ChildPoolTest, APoolReapsOnlyItsOwnChildren) {
  // a child of the caller that ends while the pool runs keeps its status for the caller
  const pid_t other = fork();
  ASSERT_GE(other, 0);
  if (other == 0) _exit(7);
  const std::vector<ChildCommand> commands = {Sleep(0.3)};
  std::vector<int> exits;
  ASSERT_TRUE(RunPool(
      commands, 1, [](size_t) {},
      [&](size_t, const ChildResult& result) { exits.push_back(result.exit_code); }));
  ASSERT_EQ(exits, std::vector<int>{0});
  int status = 0;
  ASSERT_EQ(waitpid(other, &status, 0), other) << "the pool reaped a child that was not its own";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7) << "exit status of the caller's own child";
}

TEST(ChildPoolTest, AChildReapedElsewhereIsAFailureNeverASuccess) {
  // on_start reaps the pool's only child itself (as a stray waitpid(-1) in the caller would):
  // the pool cannot know how it ended, and must not report the run as done
  const std::vector<ChildCommand> commands = {{{"/bin/sh", "-c", "exit 0"}, "/dev/null", -1}};
  std::vector<ChildResult> results;
  ASSERT_TRUE(RunPool(
      commands, 1,
      [](size_t) {
        int status = 0;
        ASSERT_GT(wait(&status), 0) << "the test's own reap of the child";
      },
      [&](size_t, const ChildResult& result) { results.push_back(result); }));
  ASSERT_EQ(results.size(), 1u) << "on_done calls";
  EXPECT_EQ(results[0].exit_code, -1) << "exit status of a child whose status was lost";
  EXPECT_EQ(results[0].signal, 0) << "signal of a child whose status was lost";
}

TEST(ChildPoolTest, WithoutATailHookThePoolRunsAsBefore) {
  const std::vector<ChildCommand> commands = {Sleep(0.01), Sleep(0.01), Sleep(0.01)};
  int done = 0;
  ASSERT_TRUE(RunPool(
      commands, 2, [](size_t) {}, [&](size_t, const ChildResult&) { ++done; }));
  EXPECT_EQ(done, 3);
}

}  // namespace
}  // namespace tacsim::app
