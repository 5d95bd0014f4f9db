#pragma once
// What the user asked for, as text with its source, from the command line and a config file.
// Values stay text until they are resolved, so every error can name the value and where it came
// from ("--iterations: 'x' is not a number", "config file a.json: seed: ...").
#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tuner::app {

struct Given {
  std::string text;
  std::string where;
};

class Request {
 public:
  // Declares an option taking one value ("plant") or many ("set"), with its help text.
  void add_scalar(CLI::App& app, const std::string& name, const std::string& help,
                  const std::string& default_text = "");
  void add_list(CLI::App& app, const std::string& name, const std::string& help);
  void add_flag(CLI::App& app, const std::string& name, const std::string& help);

  // After CLI11 has parsed: the command-line values, over any the config file set.
  void take_command_line();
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
  struct Slot {
    bool is_list = false;
    bool is_flag = false;
    std::string cli_value;
    std::vector<std::string> cli_values;
    bool cli_flag = false;
    CLI::Option* option = nullptr;
  };
  std::map<std::string, Slot> slots_;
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
