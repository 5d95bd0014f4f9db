#include "campaign_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "tuner/error.hpp"

namespace tuner::app {

namespace {

// "pid 1234 on host node7": what the holder writes into the file once it holds the lock.
std::string holder_text() {
  std::array<char, 256> host{};
  if (::gethostname(host.data(), host.size() - 1) != 0) std::strcpy(host.data(), "?");
  return "pid " + std::to_string(::getpid()) + " on host " + host.data();
}

// The holder as its file names it; a holder that has not written it yet is only "another
// process".
std::string read_holder(int fd) {
  std::array<char, 320> text{};
  const ssize_t n = ::pread(fd, text.data(), text.size() - 1, 0);
  if (n <= 0) return "another process";
  std::string holder(text.data(), static_cast<std::size_t>(n));
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) holder.pop_back();
  return holder.empty() ? "another process" : holder;
}

}  // namespace

CampaignLock::CampaignLock(const std::filesystem::path& folder, const std::string& where)
    : path_(folder / kFileName) {
  // A holder deletes the file as it releases it, so a lock taken on a file that is no longer the
  // one at the path (deleted between our open and our flock) is no lock: open it again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0)
      throw UsageError(where + ": its lock file '" + path_.string() + "' cannot be opened (" +
                       std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = error == EWOULDBLOCK ? read_holder(fd_) : std::strerror(error);
      ::close(fd_);
      fd_ = -1;
      if (error != EWOULDBLOCK)
        throw UsageError(where + ": its lock file '" + path_.string() + "' cannot be locked (" +
                         holder + ")");
      throw UsageError(where + " is in use by another campaign (" + holder +
                       "); wait for it to end, or give another output folder");
    }
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev)
      break;
    ::close(fd_);
    fd_ = -1;
  }
  if (fd_ < 0)
    throw UsageError(where + ": its lock file '" + path_.string() +
                     "' keeps being replaced; is another campaign starting and stopping there?");
  // Best effort: a holder that cannot write its name is "another process" to a refused one.
  const std::string text = holder_text() + "\n";
  const bool named =
      ::pwrite(fd_, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size());
  static_cast<void>(named);
}

CampaignLock::~CampaignLock() {
  if (fd_ < 0) return;
  // Deleted while still held, so that a campaign leaves the folder as it found it (a refused one
  // too); one killed leaves the file, unlocked, which the next holder takes and deletes.
  ::unlink(path_.c_str());
  ::close(fd_);  // releases the lock
}

}  // namespace tuner::app
