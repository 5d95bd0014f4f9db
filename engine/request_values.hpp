#pragma once
// What the user asked for, as text with its source, from a config file, keywords or the command
// line. Values stay text until they are resolved, so every error can name the value and where it
// came from ("--iterations: 'x' is not a number", "config file a.json: seed: ...").
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "request_options.hpp"

namespace tuner::app {

struct Given {
  std::string text;
  std::string where;
};

// The values given for one command's options (request_options.hpp), each with where it came
// from: a config file, a checkpoint's configuration, a campaign's entry, Python keywords or the
// command line (which the CLI stores through set_scalar/set_list/set_flag). Knows no CLI11.
class RequestValues {
 public:
  explicit RequestValues(OptionList options);

  const OptionList& options() const { return options_; }
  // The option of this name, or nullptr.
  const RequestOption* find(const std::string& name) const;

  void set_scalar(const std::string& name, Given value);
  // A list replaces the one given before, item order kept.
  void set_list(const std::string& name, std::vector<Given> items);
  void set_flag(const std::string& name, bool value);
  // Every value `over` holds replaces this one's (the command line over a config file).
  void overlay(const RequestValues& over);

  // A JSON config file with the same keys as the long options; throws UsageError.
  void load_config(const std::string& path);
  // The same from a parsed object (a checkpoint's configuration); `file` names its source.
  void load_config(const nlohmann::json& doc, const std::string& file);
  // One key of a config object, as load_config reads it; `where` names it in errors.
  void load_value(const std::string& key, const nlohmann::json& value, const std::string& where);

  std::optional<Given> scalar(const std::string& name) const;
  std::vector<Given> list(const std::string& name) const;
  bool flag(const std::string& name) const;

  std::string text(const std::string& name, const std::string& fallback) const;
  std::optional<double> number(const std::string& name) const;
  // A whole number in [min, max]; throws UsageError naming the option.
  std::optional<std::uint64_t> count(const std::string& name, std::uint64_t min,
                                     std::uint64_t max) const;

 private:
  OptionList options_;
  std::map<std::string, Given> scalars_;
  std::map<std::string, std::vector<Given>> lists_;
  std::map<std::string, bool> flags_;
};

// Parses "name=value" lists into (name, number) with each item's source.
struct NamedNumber {
  std::string name;
  double value;
  std::string where;
};
std::vector<NamedNumber> named_numbers(const std::vector<Given>& items);

}  // namespace tuner::app
