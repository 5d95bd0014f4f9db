#include "request_values.hpp"

#include <algorithm>
#include <charconv>
#include <nlohmann/json.hpp>

#include "input_file.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

using nlohmann::json;

RequestValues::RequestValues(OptionList options) : options_(std::move(options)) {}

const RequestOption* RequestValues::find(const std::string& name) const {
  for (const RequestOption& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

void RequestValues::set_scalar(const std::string& name, Given value) {
  scalars_[name] = std::move(value);
}

void RequestValues::set_list(const std::string& name, std::vector<Given> items) {
  lists_[name] = std::move(items);
}

void RequestValues::set_flag(const std::string& name, bool value) { flags_[name] = value; }

void RequestValues::overlay(const RequestValues& over) {
  for (const auto& [name, value] : over.scalars_) scalars_[name] = value;
  for (const auto& [name, items] : over.lists_) lists_[name] = items;
  for (const auto& [name, value] : over.flags_) flags_[name] = value;
}

namespace {

std::string scalar_text(const json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number_float()) return format_exact(v.get<double>());
  throw UsageError(where + " must be a string or a number, not " + v.dump());
}

}  // namespace

void RequestValues::load_config(const std::string& path) {
  const std::string file = "config file '" + path + "'";
  const json doc = parse_input_json(read_input_file(path, file), file);
  load_config(doc, file);
}

void RequestValues::load_config(const nlohmann::json& doc, const std::string& file) {
  if (!doc.is_object()) throw UsageError(file + ": a config file holds one JSON object");
  for (const auto& [key, value] : doc.items()) {
    const std::string where = file + ": " + key;
    // A file that names another file to read its configuration from is refused: no chains.
    const auto chains = [](const std::string& k) { return k == "config" || k == "resume"; };
    if (find(key) == nullptr || chains(key)) {
      std::vector<std::string> names;  // alphabetical, as the error table has them
      for (const RequestOption& o : options_) names.push_back(o.name);
      std::ranges::sort(names);
      std::string known;
      for (const std::string& name : names)
        if (!chains(name)) known += (known.empty() ? "" : ", ") + name;
      throw UsageError(file + ": unknown key '" + key + "' (known: " + known + ")");
    }
    load_value(key, value, where);
  }
}

void RequestValues::load_value(const std::string& key, const nlohmann::json& value,
                               const std::string& where) {
  const RequestOption* option = find(key);
  if (option == nullptr) throw UsageError(where + ": unknown key '" + key + "'");
  if (option->kind == ValueKind::flag) {
    if (!value.is_boolean()) throw UsageError(where + " must be true or false");
    flags_[key] = value.get<bool>();
  } else if (option->kind == ValueKind::scalar) {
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

std::optional<Given> RequestValues::scalar(const std::string& name) const {
  const auto it = scalars_.find(name);
  if (it == scalars_.end()) return std::nullopt;
  return it->second;
}

std::vector<Given> RequestValues::list(const std::string& name) const {
  const auto it = lists_.find(name);
  return it == lists_.end() ? std::vector<Given>{} : it->second;
}

bool RequestValues::flag(const std::string& name) const {
  const auto it = flags_.find(name);
  return it != flags_.end() && it->second;
}

std::string RequestValues::text(const std::string& name, const std::string& fallback) const {
  const auto v = scalar(name);
  if (!v) return fallback;
  if (v->text.empty()) throw UsageError(v->where + ": empty value");
  return v->text;
}

std::optional<double> RequestValues::number(const std::string& name) const {
  const auto v = scalar(name);
  if (!v) return std::nullopt;
  return parse_number(v->text, v->where);
}

std::optional<std::uint64_t> RequestValues::count(const std::string& name, std::uint64_t min,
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
