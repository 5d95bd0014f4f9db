#pragma once
// The two kinds of error the command line tells apart by exit status.
#include <stdexcept>
#include <string>

#include "tuner/export.hpp"

namespace tuner {

// Bad input from the user: a flag, a config or scenario file, a plugin name. Exit status 2.
class TUNER_CORE_EXPORT UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Something that failed while running: a plugin that cannot be loaded, an unwritable output.
// Exit status 3.
class TUNER_CORE_EXPORT RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tuner
