#pragma once
// A private temporary folder (mode 0700, a name no one can guess), removed with everything in it
// when the object is destroyed: an FMU is unpacked into one, so nothing is left behind whatever
// ends the command (a refusal, an exception, a normal exit).
#include <filesystem>

namespace tuner::fmu {

class TempFolder {
 public:
  // Creates $TMPDIR/tuner-fmu-XXXXXX (or /tmp); throws RunError if it cannot.
  TempFolder();
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace tuner::fmu
