#include "cases/run_directory.h"

#include <fcntl.h>
#include <hdf5.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "cases/output_error.h"

namespace foisph::cases {

namespace fs = std::filesystem;

void throw_output_failed(const fs::path& path, const std::string& what) {
  throw OutputFailed(path.string() + ": " + what + ": " + std::strerror(errno));
}

namespace {

void sync_path(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) throw_output_failed(path, "cannot open to sync");
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  // A directory on a file system that cannot sync directories reports EINVAL: nothing to do there.
  if (rc != 0 && !(errno == EINVAL && (flags & O_DIRECTORY))) throw_output_failed(path, "fsync failed");
}

}  // namespace

void skip_hdf5_cleanup_at_exit() { H5dont_atexit(); }

void commit_file(const fs::path& tmp, const fs::path& path) {
  sync_path(tmp, O_RDONLY);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw_output_failed(path, "cannot rename " + tmp.string() + " to it");
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  sync_path(dir, O_RDONLY | O_DIRECTORY);
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = path.string() + ".tmp";
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw_output_failed(tmp, "cannot create");
    write(out);
    out.flush();
    if (!out.good()) throw_output_failed(tmp, "write failed");
    out.close();
    if (!out.good()) throw_output_failed(tmp, "close failed");
  }
  commit_file(tmp, path);
}

RunDirectoryLock::RunDirectoryLock(const fs::path& directory) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw std::runtime_error(directory.string() + ": cannot create the run directory: " + ec.message());
  const fs::path lock = directory / ".lock";
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(directory.string() + ": cannot use the run directory (lock file " + lock.string() + ": " +
                             std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    std::string holder = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : std::string("unknown");
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    throw RunDirectoryBusy(directory.string() + ": the run directory is in use by another run (PID " + holder +
                           ", lock " + lock.string() + ")");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(directory.string() + ": cannot write the lock file " + lock.string() + ": " + reason);
  }
  if (::access(directory.c_str(), W_OK) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(directory.string() + ": the run directory is not writable: " + reason);
  }
}

RunDirectoryLock::~RunDirectoryLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace foisph::cases
