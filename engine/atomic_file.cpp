#include "atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <random>

#include "file_kind.hpp"
#include "live_temporaries.hpp"
#include "tuner/error.hpp"

namespace tuner::app {

namespace fs = std::filesystem;

namespace {

constexpr int kNameAttempts = 100;

std::string reason(int error) { return std::strerror(error); }

// The folder the target is in: where its temporary file goes, so the rename stays atomic.
fs::path folder_of(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

// The n-th name tried for the temporary file of `target`: random letters from the kernel's
// generator, or, under the test hook TUNER_TEST_PREDICTABLE_TEMPORARY, a known sequence so a
// test can plant links at the names (docs/reliability.md).
fs::path temporary_name(const fs::path& target, int attempt) {
  const fs::path dir = folder_of(target);
  std::string suffix;
  if (std::getenv("TUNER_TEST_PREDICTABLE_TEMPORARY") != nullptr) {
    suffix = "test" + std::to_string(attempt);
  } else {
    static constexpr char kLetters[] =
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    std::random_device entropy;  // getrandom(2) on Linux
    std::uniform_int_distribution<std::size_t> pick(0, sizeof kLetters - 2);
    for (int i = 0; i < 12; ++i) suffix += kLetters[pick(entropy)];  // 62^12, about 2^71
  }
  std::string name = ".";  // appended, not a chain of operator+ (GCC 12 warns falsely on it)
  name += target.filename().string();
  name += ".tmp-";
  name += suffix;
  return dir / name;
}

// An existing file the user may not write is not replaced, though the folder would allow the
// rename. Root may write anything, so a file with no write bit at all counts as read-only too.
bool read_only(const fs::path& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  return ::access(target.c_str(), W_OK) != 0 || (st.st_mode & 0222) == 0;
}

// The target checked and a new temporary file made beside it: its descriptor, held under an
// exclusive flock(2) for the writer's life so that remove_stale_temporaries can tell a file
// another writer is still filling (locked) from one a killed writer left (the kernel dropped the
// lock). A path that cannot be written is bad input (exit 2), found before any work is done.
int open_temporary(const fs::path& target, const std::string& what, fs::path& temporary) {
  const std::string where = what + " '" + target.string() + "'";
  const auto special = special_file_at(target);
  if (special == "a directory") throw UsageError(where + " is a directory");
  if (special && special != "a symbolic link")
    throw UsageError(where + " is " + *special + ", not a regular file");
  if (!special && read_only(target))
    throw UsageError(where + " is read-only (it is left as it is)");
  int fd = -1;
  int error = 0;
  for (int attempt = 0; attempt < kNameAttempts && fd < 0; ++attempt) {
    temporary = temporary_name(target, attempt);
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    error = fd < 0 ? errno : 0;
    if (fd < 0 && error != EEXIST) break;  // only a name in use is worth another try
  }
  if (fd < 0)
    throw UsageError(
        "cannot write " + where + " (" + reason(error) +
        (error == EEXIST ? ": no free temporary name in " + std::to_string(kNameAttempts) + " tries"
                         : "") +
        ")");
  ::flock(fd, LOCK_EX | LOCK_NB);  // a new file: no one else can hold it
  return fd;
}

// Whether `name` is one of temporary_name's for `target`: ".NAME.tmp-" and 12 letters or digits.
bool temporary_of(const std::string& name, const fs::path& target) {
  std::string prefix = ".";  // appended, as in temporary_name (GCC 12 warns falsely on a chain)
  prefix += target.filename().string();
  prefix += ".tmp-";
  if (name.size() != prefix.size() + 12 || !name.starts_with(prefix)) return false;
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix.size()), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

// Deletes the temporaries of `target` that a writer killed before its rename left behind: regular
// files of ours under the name pattern that no process holds locked. Best effort: a file that
// cannot be opened or locked is left.
void remove_stale_temporaries(const fs::path& target) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder_of(target), ec)) {
    const fs::path path = e.path();
    if (!temporary_of(path.filename().string(), target)) continue;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat opened {
    }, named{};
    if (::fstat(fd, &opened) == 0 && S_ISREG(opened.st_mode) && opened.st_uid == ::geteuid() &&
        ::flock(fd, LOCK_EX | LOCK_NB) == 0 && ::lstat(path.c_str(), &named) == 0 &&
        named.st_ino == opened.st_ino && named.st_dev == opened.st_dev)
      ::unlink(path.c_str());
    ::close(fd);
  }
}

}  // namespace

void AtomicFile::check_writable(const fs::path& target, const std::string& what) {
  fs::path probe;
  const int fd = open_temporary(target, what, probe);
  ::unlink(probe.c_str());
  ::close(fd);
}

AtomicFile::AtomicFile(fs::path target, const std::string& what)
    : target_(std::move(target)), what_(what) {
  const int fd = open_temporary(target_, what_, temporary_);
  live_slot_ = add_live_temporary(temporary_.string());
  out_ = std::make_unique<FdStream>(fd);
}

AtomicFile::~AtomicFile() {
  if (!committed_) abandon();
}

void AtomicFile::abandon() {
  if (out_) out_->close();
  ::unlink(temporary_.c_str());
  remove_live_temporary(live_slot_);
  live_slot_ = -1;
}

void AtomicFile::finish() {
  const std::string where = what_ + " '" + target_.string() + "'";
  // On disk before the rename: after a crash the target is the old file or the new one whole.
  struct stat written {};
  if (!out_->sync_to_disk() || ::fstat(out_->fd(), &written) != 0) {
    const int error = errno;
    abandon();
    throw RunError("writing " + where + " failed (" + reason(error) + ")");
  }
  // Still our file under its name? (In a folder without the sticky bit another user may have
  // swapped it; then it is not ours to move over the target, nor to delete.)
  struct stat named {};
  if (::lstat(temporary_.c_str(), &named) != 0 || named.st_dev != written.st_dev ||
      named.st_ino != written.st_ino) {
    const std::string message = "cannot write " + where + ": its temporary file '" +
                                temporary_.string() +
                                "' was replaced by another file while it was written";
    out_->close();
    remove_live_temporary(live_slot_);
    live_slot_ = -1;
    temporary_.clear();  // so the destructor leaves the other file alone
    throw RunError(message);
  }
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    abandon();
    throw RunError("cannot write " + where + " (" + reason(error) + ")");
  }
  committed_ = true;
  remove_live_temporary(live_slot_);
  live_slot_ = -1;
  remove_stale_temporaries(target_);
  // The rename itself on disk; a folder that cannot be synced is no error.
  const int dir_fd = ::open(folder_of(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

void AtomicFile::commit() {
  finish();
  if (!out_->close())
    throw RunError("writing " + what_ + " '" + target_.string() + "' failed (" + reason(errno) +
                   ")");
}

std::unique_ptr<FdStream> AtomicFile::commit_and_keep_open() {
  finish();
  return std::move(out_);
}

}  // namespace tuner::app
