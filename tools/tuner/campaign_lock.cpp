#include "campaign_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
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

CampaignLock::CampaignLock(const std::filesystem::path& folder, const std::string& where) {
  const std::filesystem::path path = folder / kFileName;
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0)
    throw UsageError(where + ": its lock file '" + path.string() + "' cannot be opened (" +
                     std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = error == EWOULDBLOCK ? read_holder(fd_) : std::strerror(error);
    ::close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK)
      throw UsageError(where + ": its lock file '" + path.string() + "' cannot be locked (" +
                       holder + ")");
    throw UsageError(where + " is in use by another campaign (" + holder +
                     "); wait for it to end, or give another output folder");
  }
  // Best effort: a holder that cannot write its name is "another process" to a refused one.
  const std::string text = holder_text() + "\n";
  const bool named = ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, text.data(), text.size(), 0) ==
                                                     static_cast<ssize_t>(text.size());
  static_cast<void>(named);
}

CampaignLock::~CampaignLock() {
  if (fd_ < 0) return;
  // Emptied again, so that a campaign leaves the file as it found it (a refused one too); one
  // killed leaves its name, which the next holder overwrites.
  const bool emptied = ::ftruncate(fd_, 0) == 0;
  static_cast<void>(emptied);
  ::close(fd_);  // releases the lock
}

}  // namespace tuner::app
