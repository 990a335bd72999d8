#pragma once
// The run directory as a place that never holds half a file and is used by
// one run at a time.
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace foisph::cases {

/// Another live process holds the run directory (exit code 2).
class RunDirectoryBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An exclusive lock on a run directory: flock(2) on DIR/.lock, which holds
/// the PID of the locking process. The lock goes with the process, so a
/// killed run leaves no stale lock behind. Creates DIR when missing.
/// Throws RunDirectoryBusy naming the PID of the holder, and
/// std::runtime_error (naming the path and the reason) when the directory
/// cannot be created or written.
class RunDirectoryLock {
 public:
  explicit RunDirectoryLock(const std::filesystem::path& directory);
  ~RunDirectoryLock();
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

/// Makes `tmp` the file `path`: fsync(tmp), rename(tmp, path), fsync of the
/// directory. A crash at any point leaves either the old or the new file.
/// Throws OutputFailed naming the file and the reason.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path);

/// Writes `path` through `path.tmp` and commit_file: `write` fills the
/// stream; a stream that is not good() after closing throws OutputFailed.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

/// Call before any other HDF5 use: HDF5 then registers no clean-up at exit.
/// That clean-up flushes files still open, and a file whose close failed
/// (disk full) stays open and crashes it; the writers close every file
/// themselves, so nothing is lost.
void skip_hdf5_cleanup_at_exit();

/// Throws OutputFailed "PATH: REASON" with the reason from errno.
[[noreturn]] void throw_output_failed(const std::filesystem::path& path, const std::string& what);

}  // namespace foisph::cases
