#include "campaign/run_claim.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "campaign/run_folder.h"

namespace tacsim::app {
namespace {

constexpr const char* kClaimsDir = ".claims";

std::string ReadFirstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "?";
  return name;
}

// field 22 of /proc/PID/stat: the start time in clock ticks since boot; 0 when unknown
long long ProcessStart(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!std::getline(in, stat)) return 0;
  // the command name (field 2) is in parentheses and may hold spaces
  const size_t close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22; ++i) {
    if (!(fields >> field)) return 0;
  }
  try {
    return std::stoll(field);
  } catch (const std::exception&) {
    return 0;
  }
}

bool PidAlive(long pid) {
  return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string HolderJson(const ClaimHolder& holder) {
  nlohmann::ordered_json j = {{"pid", holder.pid},
                              {"host", holder.host},
                              {"boot_id", holder.boot_id},
                              {"start_ticks", holder.start},
                              {"since", holder.since}};
  return j.dump() + "\n";
}

enum class LockState { kFree, kHeld, kUnsupported };

// whether somebody holds an flock on `fd` (this process does not)
LockState ProbeLock(int fd) {
  if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
    flock(fd, LOCK_UN);
    return LockState::kFree;
  }
  return errno == EWOULDBLOCK ? LockState::kHeld : LockState::kUnsupported;
}

bool SameFile(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

std::string SafeName(const std::string& name) {
  std::string safe = name;
  for (char& c : safe) {
    if (c == '/') c = '_';
  }
  return safe;
}

std::atomic<unsigned> temporary_counter{0};

}  // namespace

bool ClaimHolder::SameHostAs(const ClaimHolder& other) const {
  return host == other.host && boot_id == other.boot_id;
}

std::string ClaimHolder::Describe() const {
  return "pid " + std::to_string(pid) + " on " + host + " since " + since;
}

ClaimHolder ThisProcess() {
  ClaimHolder holder;
  holder.pid = static_cast<long>(getpid());
  holder.host = HostName();
  holder.boot_id = ReadFirstLine("/proc/sys/kernel/random/boot_id");
  holder.start = ProcessStart(holder.pid);
  static const std::string since = UtcNow();  // when this runner made its first claim
  holder.since = since;
  return holder;
}

std::optional<ClaimHolder> ReadClaim(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    ClaimHolder holder;
    holder.pid = j.at("pid").get<long>();
    holder.host = j.value("host", std::string());
    holder.boot_id = j.value("boot_id", std::string());
    holder.start = j.value("start_ticks", 0LL);
    holder.since = j.value("since", std::string());
    return holder;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool ClaimStale(const std::string& path, const ClaimHolder& holder) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;  // gone: released, nothing to take over
  const LockState lock = ProbeLock(fd);
  close(fd);
  const ClaimHolder self = ThisProcess();
  if (holder.SameHostAs(self)) {
    if (!PidAlive(holder.pid)) return true;
    // the pid was reused by another process
    const long long start = ProcessStart(holder.pid);
    return holder.start != 0 && start != 0 && start != holder.start;
  }
  // another host: its pid means nothing here, its lock does (NFS forwards flock to the server)
  return lock == LockState::kFree;
}

RunClaim::RunClaim(RunClaim&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

RunClaim& RunClaim::operator=(RunClaim&& other) noexcept {
  if (this != &other) {
    Release();
    path_ = std::move(other.path_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

void RunClaim::Release() {
  if (fd_ < 0) return;
  struct stat mine {
  }, named{};
  // remove the name only when it is still our file (never another runner's claim)
  if (fstat(fd_, &mine) == 0 && stat(path_.c_str(), &named) == 0 && SameFile(mine, named)) {
    unlink(path_.c_str());
  }
  close(fd_);
  fd_ = -1;
}

ClaimFolder::ClaimFolder(const std::string& batch_dir)
    : batch_dir_(batch_dir), dir_(batch_dir + "/" + kClaimsDir) {
  if (mkdir(dir_.c_str(), 0755) != 0 && errno != EEXIST) {
    throw OutputError(dir_ + ": cannot create the claims folder: " + std::strerror(errno));
  }
  ThisProcess();  // fixes this runner's `since`
}

std::string ClaimFolder::PathOf(const std::string& name) const {
  return dir_ + "/" + SafeName(name);
}

std::optional<ClaimHolder> ClaimFolder::LiveHolder(const std::string& name) const {
  const std::string path = PathOf(name);
  std::optional<ClaimHolder> holder = ReadClaim(path);
  if (!holder || ClaimStale(path, *holder)) return std::nullopt;
  return holder;
}

void ClaimFolder::RemoveStale(const std::string& name) const {
  const std::string path = PathOf(name);
  const std::optional<ClaimHolder> holder = ReadClaim(path);
  if (!holder || !ClaimStale(path, *holder)) return;
  // taken over under the take-over lock like any stale claim, and removed as `leftover` goes
  const Attempt leftover = TryClaim(name);
}

ClaimFolder::Attempt ClaimFolder::TryClaim(const std::string& name) const {
  const std::string path = PathOf(name);
  const ClaimHolder self = ThisProcess();
  // the record is complete before the claim's name exists: written to a private file, linked
  const std::string temporary = dir_ + "/." + SafeName(name) + "." + self.host + "." +
                                std::to_string(self.pid) + "." +
                                std::to_string(temporary_counter++) + ".tmp";
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(temporary + ": cannot write a claim: " + std::strerror(errno));
  flock(fd, LOCK_EX | LOCK_NB);  // a fresh file: nobody else can hold it
  const std::string record = HolderJson(self);
  const bool written =
      write(fd, record.data(), record.size()) == static_cast<ssize_t>(record.size());
  if (!written || fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    close(fd);
    unlink(temporary.c_str());
    throw OutputError(temporary + ": cannot write a claim: " + reason);
  }
  // link() is atomic on NFS too; a lost reply of a link that was made shows as 2 links
  const auto link_claim = [&]() {
    if (link(temporary.c_str(), path.c_str()) == 0) return true;
    struct stat st {};
    return fstat(fd, &st) == 0 && st.st_nlink == 2;
  };
  Attempt attempt;
  const auto claimed = [&]() {
    unlink(temporary.c_str());
    attempt.claim = RunClaim(path, fd);
    return std::move(attempt);
  };
  if (link_claim()) return claimed();
  for (int tries = 0; tries < 3; ++tries) {
    struct stat st {};
    std::optional<ClaimHolder> holder = ReadClaim(path);
    if (!holder) {
      if (stat(path.c_str(), &st) != 0) {  // released meanwhile
        if (link_claim()) return claimed();
        continue;
      }
      holder = ClaimHolder{};  // a record we cannot read: only its lock tells
    }
    if (!ClaimStale(path, *holder)) {
      attempt.holder = *holder;
      break;
    }
    {
      // take the stale claim over, one runner at a time, checking again under the lock
      FolderLock takeover(batch_dir_, ".takeover.lock");
      const std::optional<ClaimHolder> again = ReadClaim(path);
      const bool same = again ? again->pid == holder->pid && again->host == holder->host &&
                                    again->start == holder->start && again->since == holder->since
                              : holder->pid == 0 && stat(path.c_str(), &st) == 0;
      if (same) {
        if (holder->SameHostAs(self)) {
          // a child of the dead holder may hold the lock a few moments longer (it got SIGTERM)
          for (int i = 0; i < 100; ++i) {
            const int old = open(path.c_str(), O_RDONLY | O_CLOEXEC);
            if (old < 0) break;
            const LockState lock = ProbeLock(old);
            close(old);
            if (lock != LockState::kHeld) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
          }
        }
        unlink(path.c_str());
        if (link_claim()) {
          attempt.took_over = true;
          attempt.stale = *holder;
          return claimed();
        }
      }
    }
    if (link_claim()) return claimed();
  }
  if (attempt.holder.pid == 0) {
    if (std::optional<ClaimHolder> holder = ReadClaim(path)) attempt.holder = *holder;
  }
  close(fd);
  unlink(temporary.c_str());
  return attempt;
}

FolderLock::FolderLock(const std::string& batch_dir, const std::string& name) {
  const std::string dir = batch_dir + "/" + kClaimsDir;
  mkdir(dir.c_str(), 0755);
  fd_ = open((dir + "/" + name).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) return;
  while (flock(fd_, LOCK_EX) != 0) {
    if (errno != EINTR) {
      close(fd_);
      fd_ = -1;
      return;
    }
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace tacsim::app
