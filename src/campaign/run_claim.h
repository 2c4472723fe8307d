#pragma once
// Claims of the runs of a batch folder, so that several runners (`tacsim batch` or `tacsim
// sweep`, on one machine or on several that share the folder) split the runs instead of racing.
//
// The claim of run DIR is the file BATCH/.claims/DIR. A runner writes its holder record (pid,
// host, process start time, since) into a private temporary file, takes an flock on it and
// link()s it to the claim's name: link() fails with EEXIST when the claim exists, atomically,
// also on NFS (where O_EXCL used to be unreliable). The holder keeps the file open and locked
// until the run is finished (metrics.json or run_failure.json written) and then removes it.
//
// A claim is stale when its holder is gone: on the same host (hostname and boot id) when the pid
// is not alive or is another process now (its start time differs); on another host when its flock
// is no longer held. A stale claim is taken over under BATCH/.claims/.takeover.lock, so two
// runners never take over the same claim.

#include <optional>
#include <string>

namespace tacsim::app {

/// Who holds a claim.
struct ClaimHolder {
  long pid = 0;
  std::string host;     ///< hostname
  std::string boot_id;  ///< /proc/sys/kernel/random/boot_id ("" when unknown)
  long long start = 0;  ///< the process start time in clock ticks since boot (/proc/PID/stat)
  std::string since;    ///< when the holder made its first claim (UTC, ISO 8601)
  bool SameHostAs(const ClaimHolder& other) const;
  /// "pid 123 on host since 2026-12-23T17:40:00Z"
  std::string Describe() const;
};

/// This process as a holder (since = the time of its first call).
ClaimHolder ThisProcess();

/// The holder recorded in a claim file; nullopt when it is missing or unreadable.
std::optional<ClaimHolder> ReadClaim(const std::string& path);

/// True when the holder of the claim at `path` (recorded as `holder`) is gone (see above).
bool ClaimStale(const std::string& path, const ClaimHolder& holder);

/// A claim this process holds; released (removed) on destruction. Move-only.
class RunClaim {
 public:
  RunClaim() = default;
  RunClaim(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  RunClaim(RunClaim&& other) noexcept;
  RunClaim& operator=(RunClaim&& other) noexcept;
  RunClaim(const RunClaim&) = delete;
  RunClaim& operator=(const RunClaim&) = delete;
  ~RunClaim() { Release(); }

  bool held() const { return fd_ >= 0; }
  /// The open, flocked claim file (a child process that inherits it keeps the lock held).
  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  /// Removes the claim file (only when it is still ours) and closes it.
  void Release();

 private:
  std::string path_;
  int fd_ = -1;
};

/// The claims folder of one batch folder.
class ClaimFolder {
 public:
  /// Creates `batch_dir`/.claims when needed. @throws OutputError when it cannot.
  explicit ClaimFolder(const std::string& batch_dir);

  struct Attempt {
    RunClaim claim;          ///< held when this process got the run
    ClaimHolder holder;      ///< the other holder when not
    bool took_over = false;  ///< the run was claimed by a holder that is gone
    ClaimHolder stale;       ///< that holder
  };

  /// Claims run `name`: succeeds when nobody holds it or its holder is gone (taken over).
  /// @throws OutputError when the claim file cannot be written.
  Attempt TryClaim(const std::string& name) const;

  /// The holder of run `name`'s claim when there is one and it is not stale (a cheap look, no
  /// claim is made).
  std::optional<ClaimHolder> LiveHolder(const std::string& name) const;

  /// Removes run `name`'s claim when its holder is gone: a runner killed between writing a run's
  /// outcome and removing its claim leaves one on a finished run (call for finished runs only).
  void RemoveStale(const std::string& name) const;

  /// The path of run `name`'s claim.
  std::string PathOf(const std::string& name) const;
  const std::string& dir() const { return dir_; }

 private:
  std::string batch_dir_;
  std::string dir_;
};

/// An exclusive flock on a file of the claims folder, held for the lifetime of the object
/// (blocking); used to write a batch folder's summary files one runner at a time. Without flock
/// support on the file system it holds nothing.
class FolderLock {
 public:
  FolderLock(const std::string& batch_dir, const std::string& name);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace tacsim::app
