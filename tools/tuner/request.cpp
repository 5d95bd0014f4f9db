#include "request.hpp"

#include <charconv>
#include <nlohmann/json.hpp>

#include "input_file.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {

// What an option's value is, as --help shows it ("--seed INT=1"); TEXT for the others.
std::string value_type(const std::string& option) {
  static const std::map<std::string, std::string> types{{"iterations", "INT"},
                                                        {"population", "INT"},
                                                        {"max-evaluations", "INT"},
                                                        {"seed", "INT"},
                                                        {"threads", "INT"},
                                                        {"target-cost", "NUMBER"},
                                                        {"time-limit", "SECONDS"},
                                                        {"duration", "SECONDS"},
                                                        {"dt", "SECONDS"},
                                                        {"theta0", "RAD"},
                                                        {"report", "FILE"},
                                                        {"config", "FILE"},
                                                        {"checkpoint", "FILE"},
                                                        {"resume", "FILE"},
                                                        {"trajectory", "FILE"},
                                                        {"summary", "FILE"},
                                                        {"plugin-dir", "DIR"},
                                                        {"set", "KEY=VALUE"},
                                                        {"opt", "KEY=VALUE"},
                                                        {"fix", "NAME=VALUE"},
                                                        {"bounds", "NAME=LO:HI"},
                                                        {"cost", "EXPR"},
                                                        {"aggregate", "mean|max|cvar:F"},
                                                        {"scenario", "NAME|FILE"},
                                                        {"gains", "V1,V2,..."},
                                                        {"plant", "NAME"},
                                                        {"controller", "NAME"},
                                                        {"optimizer", "NAME"},
                                                        {"samples", "N|all"},
                                                        {"from-report", "FILE"},
                                                        {"vary", "NAME=LO:HI"},
                                                        {"vary-samples", "N"}};
  const auto it = types.find(option);
  return it == types.end() ? "TEXT" : it->second;
}

// A help text that starts with the type --help shows anyway ("FILE: the run's state") without it.
std::string without_type(const std::string& help, const std::string& option) {
  const std::string prefix = value_type(option) + ": ";
  return help.starts_with(prefix) ? help.substr(prefix.size()) : help;
}

}  // namespace

void Request::add_scalar(CLI::App& app, const std::string& name, const std::string& help,
                         const std::string& default_text) {
  Slot& slot = slots_[name];
  // The default is shown by --help, not used by CLI11: an option not given has no value here,
  // so a config file's value is not overridden by it.
  slot.option = app.add_option("--" + name, slot.cli_value, without_type(help, name))
                    ->type_name(value_type(name));
  if (!default_text.empty()) slot.option->default_str(default_text);
}

void Request::add_list(CLI::App& app, const std::string& name, const std::string& help) {
  Slot& slot = slots_[name];
  slot.is_list = true;
  slot.option =
      app.add_option("--" + name, slot.cli_values, without_type(help, name) + " (repeatable)")
          ->type_name(value_type(name))
          ->expected(1)
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void Request::add_flag(CLI::App& app, const std::string& name, const std::string& help) {
  Slot& slot = slots_[name];
  slot.is_flag = true;
  slot.option = app.add_flag("--" + name, slot.cli_flag, help);
}

void Request::take_command_line() {
  for (auto& [name, slot] : slots_) {
    if (slot.option->count() == 0) continue;
    if (slot.is_flag) {
      flags_[name] = slot.cli_flag;
    } else if (slot.is_list) {
      // The command line's list replaces the config file's, item order kept.
      std::vector<Given> items;
      for (const auto& v : slot.cli_values) items.push_back({v, "--" + name + " " + v});
      lists_[name] = items;
    } else {
      scalars_[name] = {slot.cli_value, "--" + name};
    }
  }
}

namespace {

std::string scalar_text(const json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number_float()) return format_exact(v.get<double>());
  throw UsageError(where + " must be a string or a number, not " + v.dump());
}

}  // namespace

void Request::load_config(const std::string& path) {
  const std::string file = "config file '" + path + "'";
  const json doc = parse_input_json(read_input_file(path, file), file);
  load_config(doc, file);
}

void Request::load_config(const nlohmann::json& doc, const std::string& file) {
  if (!doc.is_object()) throw UsageError(file + ": a config file holds one JSON object");
  for (const auto& [key, value] : doc.items()) {
    const std::string where = file + ": " + key;
    const auto it = slots_.find(key);
    // A file that names another file to read its configuration from is refused: no chains.
    const auto chains = [](const std::string& k) { return k == "config" || k == "resume"; };
    if (it == slots_.end() || chains(key)) {
      std::string known;
      for (const auto& [name, slot] : slots_)
        if (!chains(name)) known += (known.empty() ? "" : ", ") + name;
      throw UsageError(file + ": unknown key '" + key + "' (known: " + known + ")");
    }
    load_value(key, value, where);
  }
}

void Request::load_value(const std::string& key, const nlohmann::json& value,
                         const std::string& where) {
  const auto it = slots_.find(key);
  if (it == slots_.end()) throw UsageError(where + ": unknown key '" + key + "'");
  const Slot& slot = it->second;
  if (slot.is_flag) {
    if (!value.is_boolean()) throw UsageError(where + " must be true or false");
    flags_[key] = value.get<bool>();
  } else if (!slot.is_list) {
    scalars_[key] = {scalar_text(value, where), where};
  } else {
    std::vector<Given> items;
    if (value.is_object()) {
      // {"M": 10} -> "M=10"; bounds {"k_x": [-10, 10]} -> "k_x=-10:10".
      for (const auto& [name, v] : value.items()) {
        const std::string item_where = where + "." + name;
        if (v.is_array()) {
          if (v.size() != 2 || !v[0].is_number() || !v[1].is_number())
            throw UsageError(item_where + " must be [lower, upper], not " + v.dump());
          items.push_back({name + "=" + format_exact(v[0].get<double>()) + ":" +
                               format_exact(v[1].get<double>()),
                           item_where});
        } else {
          items.push_back({name + "=" + scalar_text(v, item_where), item_where});
        }
      }
    } else if (value.is_array()) {
      for (std::size_t i = 0; i < value.size(); ++i)
        items.push_back({scalar_text(value[i], where + "[" + std::to_string(i) + "]"), where});
    } else {
      items.push_back({scalar_text(value, where), where});
    }
    lists_[key] = items;
  }
}

std::optional<Given> Request::scalar(const std::string& name) const {
  const auto it = scalars_.find(name);
  if (it == scalars_.end()) return std::nullopt;
  return it->second;
}

std::vector<Given> Request::list(const std::string& name) const {
  const auto it = lists_.find(name);
  return it == lists_.end() ? std::vector<Given>{} : it->second;
}

bool Request::flag(const std::string& name) const {
  const auto it = flags_.find(name);
  return it != flags_.end() && it->second;
}

std::string Request::text(const std::string& name, const std::string& fallback) const {
  const auto v = scalar(name);
  if (!v) return fallback;
  if (v->text.empty()) throw UsageError(v->where + ": empty value");
  return v->text;
}

std::optional<double> Request::number(const std::string& name) const {
  const auto v = scalar(name);
  if (!v) return std::nullopt;
  return parse_number(v->text, v->where);
}

std::optional<std::uint64_t> Request::count(const std::string& name, std::uint64_t min,
                                            std::uint64_t max) const {
  const auto v = scalar(name);
  if (!v) return std::nullopt;
  std::uint64_t value = 0;
  const char* first = v->text.data();
  const char* last = first + v->text.size();
  const auto r = std::from_chars(first, last, value);
  // A negative whole number is a whole number, only below the range: say so ("--seed -1").
  std::uint64_t magnitude = 0;
  if (v->text.size() > 1 && v->text[0] == '-') {
    const auto m = std::from_chars(first + 1, last, magnitude);
    if (m.ec == std::errc() && m.ptr == last && magnitude != 0)
      throw UsageError(v->where + " " + v->text + ": must be >= " + std::to_string(min));
  }
  if (v->text.empty() || r.ec != std::errc() || r.ptr != last)
    throw UsageError(v->where + ": '" + v->text + "' is not a whole number");
  if (value < min || value > max)
    throw UsageError(v->where + ": " + v->text + " is outside its range [" + std::to_string(min) +
                     ", " + std::to_string(max) + "]");
  return value;
}

std::vector<NamedNumber> named_numbers(const std::vector<Given>& items) {
  std::vector<NamedNumber> out;
  for (const Given& item : items) {
    const auto [name, value] = split_assignment(item.text, item.where);
    out.push_back({name, parse_number(value, item.where), item.where});
  }
  return out;
}

}  // namespace tuner::app
