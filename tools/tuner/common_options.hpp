#pragma once
// Options shared by the commands that build a problem (simulate, tune).
#include <CLI/CLI.hpp>

#include "problem_builder.hpp"
#include "request_values.hpp"
#include "tuner/registry.hpp"

namespace tuner::app {

// The --plugin-dir folders, then `more_dirs` (a report's), then the default ones.
PluginRegistry make_registry(const RequestValues& request,
                             const std::vector<Given>& more_dirs = {});

// The settings from --set and the --duration/--dt/--theta0 shorthands, in that order.
std::vector<Setting> problem_settings(const RequestValues& request);

// One-line warnings about skipped plugin files, on stderr.
void print_registry_warnings(const PluginRegistry& registry);

// Runs CLI11 on args (with --version; a negative value needs no '=': --gains -1,2); returns
// false after printing help or the version (the caller exits 0).
bool parse_command_line(CLI::App& app, std::vector<std::string> args);

}  // namespace tuner::app
