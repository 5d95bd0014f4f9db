#pragma once
// Output files written whole or not at all: a temporary file beside the target, renamed over it
// on commit(); abandoned (deleted) if the writer is destroyed without commit().
#include <filesystem>
#include <fstream>
#include <string>

namespace tuner::app {

class AtomicFile {
 public:
  // Opens the temporary file; throws RunError naming `what` and the path if it cannot.
  AtomicFile(std::filesystem::path target, const std::string& what);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // Flushes, closes and renames over the target; throws RunError on failure.
  void commit();
  const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::string what_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace tuner::app
