#include "atomic_file.hpp"

#include <system_error>
#include <unistd.h>

#include "tuner/error.hpp"

namespace tuner::app {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(fs::path target, const std::string& what)
    : target_(std::move(target)), what_(what) {
  std::error_code ec;
  // A path that cannot be written is bad input (exit 2), found before any work is done.
  if (fs::is_directory(target_, ec))
    throw UsageError(what_ + " '" + target_.string() + "' is a directory");
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  temporary_ = dir / ("." + target_.filename().string() + ".tmp." + std::to_string(::getpid()));
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_)
    throw UsageError("cannot write " + what_ + " '" + target_.string() + "' (" +
                   std::error_code(errno, std::generic_category()).message() + ")");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  std::error_code ec;
  if (!ok) {
    fs::remove(temporary_, ec);
    throw RunError("writing " + what_ + " '" + target_.string() + "' failed");
  }
  fs::rename(temporary_, target_, ec);
  if (ec) {
    fs::remove(temporary_, ec);
    throw RunError("cannot write " + what_ + " '" + target_.string() + "' (" + ec.message() +
                   ")");
  }
  committed_ = true;
}

}  // namespace tuner::app
