// The claim primitive of a batch folder's runs (src/campaign/run_claim.h): claim, a second claim
// refused while the holder lives, release, and stale claims (a dead pid on this host, a free lock
// of another host's holder) taken over.
#include "campaign/run_claim.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "temp_folder_test.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

class RunClaimTest : public TempFolderTest {
 protected:
  // a claim file as another runner would have written it
  void WriteClaim(const std::string& name, const ClaimHolder& holder) {
    const nlohmann::json j = {{"pid", holder.pid},
                              {"host", holder.host},
                              {"boot_id", holder.boot_id},
                              {"start_ticks", holder.start},
                              {"since", holder.since}};
    std::ofstream(ClaimFolder(dir_.string()).PathOf(name)) << j.dump() << "\n";
  }
};

// a pid that is not alive: a child that has exited and been reaped
long DeadPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

TEST_F(RunClaimTest, ClaimRecordsTheHolderAndRefusesASecondClaim) {
  const ClaimFolder claims(dir_.string());
  ClaimFolder::Attempt first = claims.TryClaim("set1-seed1");
  ASSERT_TRUE(first.claim.held());
  EXPECT_FALSE(first.took_over);
  const std::optional<ClaimHolder> recorded = ReadClaim(claims.PathOf("set1-seed1"));
  ASSERT_TRUE(recorded);
  EXPECT_EQ(recorded->pid, getpid());
  EXPECT_EQ(recorded->host, ThisProcess().host);
  EXPECT_NE(recorded->start, 0);
  EXPECT_FALSE(recorded->since.empty());

  const ClaimFolder::Attempt second = claims.TryClaim("set1-seed1");
  EXPECT_FALSE(second.claim.held()) << "a claim of a live holder was taken";
  EXPECT_EQ(second.holder.pid, getpid());
  ASSERT_TRUE(claims.LiveHolder("set1-seed1"));

  // another run is another claim
  EXPECT_TRUE(claims.TryClaim("set1-seed2").claim.held());

  first.claim.Release();
  EXPECT_FALSE(fs::exists(claims.PathOf("set1-seed1")));
  EXPECT_FALSE(claims.LiveHolder("set1-seed1"));
  EXPECT_TRUE(claims.TryClaim("set1-seed1").claim.held());
  // no temporary files are left behind
  for (const auto& entry : fs::directory_iterator(claims.dir())) {
    EXPECT_EQ(entry.path().extension(), ".lock") << entry.path();
  }
}

TEST_F(RunClaimTest, ClaimOfADeadPidOnThisHostIsTakenOver) {
  const ClaimFolder claims(dir_.string());
  ClaimHolder dead = ThisProcess();
  dead.pid = DeadPid();
  dead.start = 12345;
  WriteClaim("set2-seed7", dead);
  EXPECT_TRUE(ClaimStale(claims.PathOf("set2-seed7"), dead));
  EXPECT_FALSE(claims.LiveHolder("set2-seed7"));

  const ClaimFolder::Attempt attempt = claims.TryClaim("set2-seed7");
  ASSERT_TRUE(attempt.claim.held());
  EXPECT_TRUE(attempt.took_over);
  EXPECT_EQ(attempt.stale.pid, dead.pid);
  EXPECT_EQ(ReadClaim(claims.PathOf("set2-seed7"))->pid, getpid());
}

TEST_F(RunClaimTest, RemoveStaleRemovesADeadHoldersClaimAndKeepsALiveOne) {
  const ClaimFolder claims(dir_.string());
  ClaimHolder dead = ThisProcess();
  dead.pid = DeadPid();
  WriteClaim("finished-by-the-dead", dead);
  claims.RemoveStale("finished-by-the-dead");
  EXPECT_FALSE(fs::exists(claims.PathOf("finished-by-the-dead")))
      << "a killed runner's claim on a finished run is left behind";
  const ClaimFolder::Attempt live = claims.TryClaim("finishing-here");
  ASSERT_TRUE(live.claim.held());
  claims.RemoveStale("finishing-here");
  EXPECT_TRUE(fs::exists(claims.PathOf("finishing-here"))) << "a live holder's claim was removed";
  claims.RemoveStale("never-claimed");
  EXPECT_FALSE(fs::exists(claims.PathOf("never-claimed")));
}

TEST_F(RunClaimTest, ReusedPidIsStale) {
  const ClaimFolder claims(dir_.string());
  ClaimHolder reused = ThisProcess();  // our pid, but another process's start time
  reused.start += 1000;
  WriteClaim("r", reused);
  EXPECT_TRUE(ClaimStale(claims.PathOf("r"), reused));
  EXPECT_TRUE(claims.TryClaim("r").took_over);
}

TEST_F(RunClaimTest, ClaimOfAKilledRunnerIsTakenOver) {
  const ClaimFolder claims(dir_.string());
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  if (child == 0) {
    const ClaimFolder::Attempt mine = ClaimFolder(dir_.string()).TryClaim("set3-seed1");
    const char ok = mine.claim.held() ? 'y' : 'n';
    (void)!write(ready[1], &ok, 1);
    pause();
    _exit(0);
  }
  char ok = 0;
  ASSERT_EQ(read(ready[0], &ok, 1), 1);
  ASSERT_EQ(ok, 'y');
  const ClaimFolder::Attempt refused = claims.TryClaim("set3-seed1");
  EXPECT_FALSE(refused.claim.held());
  EXPECT_EQ(refused.holder.pid, child);

  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  const ClaimFolder::Attempt taken = claims.TryClaim("set3-seed1");
  ASSERT_TRUE(taken.claim.held());
  EXPECT_TRUE(taken.took_over);
  EXPECT_EQ(taken.stale.pid, child);
  close(ready[0]);
  close(ready[1]);
}

TEST_F(RunClaimTest, ClaimOfAnotherHostIsStaleWhenItsLockIsFree) {
  const ClaimFolder claims(dir_.string());
  ClaimHolder remote;
  remote.pid = getpid();  // alive here, but it is another host's pid
  remote.host = "another-host-" + ThisProcess().host;
  remote.boot_id = "0";
  remote.start = 1;
  remote.since = "2026-01-01T00:00:00Z";
  WriteClaim("s", remote);
  const std::string path = claims.PathOf("s");

  // its holder's lock, held by a child process
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  if (child == 0) {
    const int fd = open(path.c_str(), O_RDONLY);
    const char ok = fd >= 0 && flock(fd, LOCK_EX) == 0 ? 'y' : 'n';
    (void)!write(ready[1], &ok, 1);
    pause();
    _exit(0);
  }
  char ok = 0;
  ASSERT_EQ(read(ready[0], &ok, 1), 1);
  ASSERT_EQ(ok, 'y');
  EXPECT_FALSE(ClaimStale(path, remote));
  EXPECT_FALSE(claims.TryClaim("s").claim.held());

  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(ClaimStale(path, remote));
  const ClaimFolder::Attempt taken = claims.TryClaim("s");
  EXPECT_TRUE(taken.claim.held());
  EXPECT_TRUE(taken.took_over);
  close(ready[0]);
  close(ready[1]);
}

TEST_F(RunClaimTest, MissingClaimIsNotStale) {
  const ClaimFolder claims(dir_.string());
  EXPECT_FALSE(ClaimStale(claims.PathOf("none"), ThisProcess()));
  EXPECT_FALSE(claims.LiveHolder("none"));
}

}  // namespace
}  // namespace tacsim::app
