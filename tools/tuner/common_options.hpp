#pragma once
// The command line of every sub-command: CLI11 run with --help (naming the plugins found) and
// --version.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace tuner::app {

// Runs CLI11 on args (with --version; a negative value needs no '=': --gains -1,2); returns
// false after printing help or the version (the caller exits 0).
bool parse_command_line(CLI::App& app, std::vector<std::string> args);

}  // namespace tuner::app
