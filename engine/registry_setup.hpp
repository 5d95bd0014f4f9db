#pragma once
// What every command that builds a problem reads from its request the same way: the plugin
// registry (--plugin-dir, --plant-card) and the problem's settings (--set and its shorthands).
#include <ostream>
#include <vector>

#include "problem_builder.hpp"
#include "request_values.hpp"
#include "tuner/registry.hpp"

namespace tuner::app {

// The --plugin-dir folders, then `more_dirs` (a report's), then the default ones.
PluginRegistry make_registry(const RequestValues& request,
                             const std::vector<Given>& more_dirs = {});

// The settings from --set and the --duration/--dt/--theta0 shorthands, in that order.
std::vector<Setting> problem_settings(const RequestValues& request);

// One-line warnings about skipped plugin files, on `err` (none when it is null).
void print_registry_warnings(const PluginRegistry& registry, std::ostream* err);

}  // namespace tuner::app
