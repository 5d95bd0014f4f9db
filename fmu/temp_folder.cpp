#include "temp_folder.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "tuner/error.hpp"

namespace tuner::fmu {

TempFolder::TempFolder() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/tuner-fmu-XXXXXX";
  // mkdtemp makes the folder with mode 0700 under a random name, failing if it exists.
  if (::mkdtemp(pattern.data()) == nullptr)
    throw RunError("cannot make a temporary folder '" + pattern + "' to unpack an FMU (" +
                   std::strerror(errno) + ")");
  path_ = pattern;
}

TempFolder::~TempFolder() {
  std::error_code ec;  // a destructor cannot report; nothing else can remove it later either
  std::filesystem::remove_all(path_, ec);
}

}  // namespace tuner::fmu
