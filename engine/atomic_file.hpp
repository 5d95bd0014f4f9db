#pragma once
// Output files written whole or not at all, safely in a folder other users can write to.
//
// The content goes to a new temporary file beside the target, created with an unpredictable
// name and O_CREAT | O_EXCL | O_NOFOLLOW (so nothing planted in the folder, a symbolic link
// above all, is ever opened or written through) and mode 0666 less the umask (what the target
// would get if it were created directly). commit() puts it on disk and renames it over the
// target: the target is then a regular file, whatever was at its path before (a symbolic link
// is replaced, not followed). A writer destroyed without commit() deletes its temporary file; a
// second signal deletes it too (live_temporaries.hpp). A temporary is locked (flock) while its
// writer lives; a commit deletes the unlocked temporaries of the same target, which only a
// writer killed by SIGKILL (or a crash) leaves behind.
#include <filesystem>
#include <memory>
#include <string>

#include "fd_stream.hpp"

namespace tuner::app {

class AtomicFile {
 public:
  // Creates the temporary file. Throws UsageError naming `what` and the path if the target is a
  // directory, FIFO, device or socket, an existing file it may not write (read-only), or in a
  // folder where no file can be made.
  AtomicFile(std::filesystem::path target, const std::string& what);
  // The same checks without keeping a file: for an output written only at the end of a run (the
  // report), whose temporary is then made when it is written, so that a run killed before has
  // left none.
  static void check_writable(const std::filesystem::path& target, const std::string& what);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return *out_; }
  // Writes, syncs and renames over the target; throws RunError on failure.
  void commit();
  // The same, and keeps the file open for appending: the stream writes to the file now at the
  // target, never reopened by its name (nothing put at that path later is written to).
  std::unique_ptr<FdStream> commit_and_keep_open();
  const std::filesystem::path& target() const { return target_; }

 private:
  void finish();
  void abandon();

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::string what_;
  std::unique_ptr<FdStream> out_;
  int live_slot_ = -1;
  bool committed_ = false;
};

}  // namespace tuner::app
