#pragma once
// CLI11's texts in the project's form: its parse errors as one line naming the option, its help
// wrapped to a terminal's width.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>

namespace tuner::app {

// The help's lines are at most this wide (a description wraps, indented under itself).
inline constexpr std::size_t kHelpColumns = 100;

// The message of a CLI11 parse error, naming the option and what was wrong with it: "--seed:
// given 2 times (it takes one value)", "--seed: needs a value (INT)", "'7': not an option ...".
// Other errors keep CLI11's text.
std::string parse_error_message(const CLI::ParseError& error);

// `help` with every line longer than `columns` wrapped at spaces, the continuation indented to
// where the line's description starts.
std::string wrap_help(const std::string& help, std::size_t columns = kHelpColumns);

}  // namespace tuner::app
