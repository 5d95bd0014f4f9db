#pragma once
// What every command that builds a problem reads from its request the same way: the plugin
// registry (--plugin-dir, --plant-card) and the problem's settings (--set and its shorthands).
#include <optional>
#include <ostream>
#include <vector>

#include "problem_builder.hpp"
#include "request_values.hpp"
#include "tuner/registry.hpp"

namespace tuner::app {

// The --plugin-dir folders, then `more_dirs` (a report's), then the default ones.
PluginRegistry make_registry(const RequestValues& request,
                             const std::vector<Given>& more_dirs = {});
// The same from a typed request's folders and --plant-card, each as given (an error names it).
PluginRegistry make_registry(const std::vector<Given>& plugin_dirs,
                             const std::optional<Given>& plant_card,
                             const std::vector<Given>& more_dirs = {});

// The settings from --set and the --duration/--dt/--theta0 shorthands, in that order.
std::vector<Setting> problem_settings(const RequestValues& request);
// Its parts, for a request that lists every problem: --set's settings, and one shorthand's.
inline constexpr const char* kSettingShorthands[] = {"duration", "dt", "theta0"};
std::vector<Setting> set_settings(const RequestValues& request);
std::optional<Setting> shorthand_setting(const RequestValues& request, const char* key);

// One-line warnings about skipped plugin files, on `err` (none when it is null).
void print_registry_warnings(const PluginRegistry& registry, std::ostream* err);

}  // namespace tuner::app
