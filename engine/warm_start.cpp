#include "warm_start.hpp"

#include <algorithm>
#include <cmath>

#include "report_file.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

// The free gains' defaults: what a row starts from.
std::vector<double> free_defaults(const GainLayout& layout) {
  std::vector<double> values;
  for (std::size_t i : layout.free_indices()) values.push_back(layout.all()[i].default_value);
  return values;
}

std::size_t free_position(const GainLayout& layout, const std::string& name,
                          const std::string& where) {
  for (std::size_t j = 0; j < layout.free_indices().size(); ++j)
    if (layout.all()[layout.free_indices()[j]].name == name) return j;
  if (find_parameter(layout.all(), name))
    throw UsageError(where + ": " + name + " is held by --fix, so a starting value means nothing");
  throw UsageError(where + ": the controller has no parameter '" + name +
                   "' (it has: " + parameter_names(layout.all()) + ")");
}

std::string free_names(const GainLayout& layout) {
  std::string names;
  for (std::size_t i : layout.free_indices())
    names += (names.empty() ? "" : ", ") + layout.all()[i].name;
  return names;
}

// Throws unless every value is finite and inside the box.
void check_in_box(const StartRow& row, const GainLayout& layout) {
  const Box& box = layout.natural_box();
  for (std::size_t j = 0; j < row.values.size(); ++j) {
    const std::string& name = layout.all()[layout.free_indices()[j]].name;
    const double v = row.values[j];
    if (!std::isfinite(v))
      throw UsageError(row.where + ": " + name + " = " + format_number(v) + " is not finite");
    if (v < box.lower[j] || v > box.upper[j])
      throw UsageError(row.where + ": " + name + " = " + format_number(v) +
                       " is outside the search box [" + format_number(box.lower[j]) + ", " +
                       format_number(box.upper[j]) + "] (widen it with --bounds)");
  }
}

StartRow parse_initial(const Given& g, const GainLayout& layout) {
  StartRow row{free_defaults(layout), g.where};
  const std::size_t count = layout.free_indices().size();
  if (g.text.find('=') == std::string::npos) {
    const std::vector<double> values = parse_number_list(g.text, g.where);
    if (values.size() != count)
      throw UsageError(g.where + ": " + std::to_string(values.size()) + " values for the " +
                       std::to_string(count) + " tuned gains (" + free_names(layout) +
                       "); give them all in this order, or NAME=VALUE pairs");
    row.values = values;
    return row;
  }
  std::size_t start = 0;
  while (start <= g.text.size()) {
    const std::size_t comma = g.text.find(',', start);
    const std::string item =
        g.text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto [name, value] = split_assignment(item, g.where);
    row.values[free_position(layout, name, g.where)] = parse_number(value, g.where);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return row;
}

StartRow row_from_report(const Given& g, const GainLayout& layout, const std::string& controller) {
  const std::string what = "--initial-from report '" + g.text + "'";
  const json doc = read_report(g.text, what, {"config.controller", "result.best"});
  const json* gains = nullptr;
  if (doc.is_object() && doc.contains("result") && doc["result"].is_object() &&
      doc["result"].contains("best") && doc["result"]["best"].is_object() &&
      doc["result"]["best"].contains("gains") && doc["result"]["best"]["gains"].is_object())
    gains = &doc["result"]["best"]["gains"];
  if (!gains) throw UsageError(what + ": not a tuning report (no result.best.gains)");
  if (doc.contains("config") && doc["config"].is_object() && doc["config"].contains("controller") &&
      doc["config"]["controller"].is_string() && doc["config"]["controller"] != controller)
    throw UsageError(what + ": its gains are for controller '" +
                     doc["config"]["controller"].get<std::string>() + "', not '" + controller +
                     "'");
  StartRow row{free_defaults(layout), what};
  for (std::size_t j = 0; j < layout.free_indices().size(); ++j) {
    const std::string& name = layout.all()[layout.free_indices()[j]].name;
    if (!gains->contains(name) || !(*gains)[name].is_number())
      throw UsageError(what + ": result.best.gains has no number for " + name);
    row.values[j] = (*gains)[name].get<double>();
  }
  return row;
}

}  // namespace

std::vector<StartRow> user_start_rows(const std::vector<Given>& initial,
                                      const std::optional<Given>& initial_from,
                                      const GainLayout& layout, const std::string& controller) {
  std::vector<StartRow> rows;
  for (const Given& g : initial) rows.push_back(parse_initial(g, layout));
  if (initial_from) rows.push_back(row_from_report(*initial_from, layout, controller));
  for (const StartRow& row : rows) check_in_box(row, layout);
  return rows;
}

std::optional<StartRow> default_start_row(const GainLayout& layout, std::string& skipped) {
  StartRow row{free_defaults(layout), "the controller's defaults"};
  const Box& box = layout.natural_box();
  for (std::size_t j = 0; j < row.values.size(); ++j)
    if (row.values[j] < box.lower[j] || row.values[j] > box.upper[j]) {
      skipped = "the warm start leaves out the controller's default gains: " +
                layout.all()[layout.free_indices()[j]].name + " = " + format_number(row.values[j]) +
                " lies outside the search box [" + format_number(box.lower[j]) + ", " +
                format_number(box.upper[j]) + "]";
      return std::nullopt;
    }
  return row;
}

std::string row_text(const std::vector<double>& values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : ",") + format_exact(v);
  return text;
}

Batch start_batch(const std::vector<StartRow>& rows, GainLayout& layout, std::size_t population) {
  if (rows.size() > population)
    throw UsageError("--initial: " + std::to_string(rows.size()) +
                     " starting candidates (the defaults count unless --no-warm-start) for a " +
                     "population of " + std::to_string(population) +
                     "; give fewer or a larger --population");
  Batch batch(rows.size(), layout.box().dim());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double> search = layout.pin(rows[i].values);
    std::ranges::copy(search, batch.row(i).begin());
  }
  return batch;
}

StartOutcome check_first_batch(const std::vector<StartRow>& rows, const Batch& initial,
                               const Batch& first) {
  StartOutcome out;
  for (std::size_t r = 0; r < initial.size() && r < rows.size(); ++r) {
    const auto wanted = initial.row(r);
    bool held = false;
    for (std::size_t i = 0; !held && i < first.size(); ++i)
      held = std::ranges::equal(first.row(i), wanted);
    if (!held) out.missing.push_back(rows[r].where);
  }
  return out;
}

std::string StartOutcome::warning(const std::string& optimizer, std::size_t rows) const {
  if (missing.empty()) return {};
  std::string names;
  for (const std::string& m : missing) names += (names.empty() ? "" : "; ") + m;
  return "optimizer '" + optimizer + "' left " + std::to_string(missing.size()) + " of the " +
         std::to_string(rows) + " start rows out of its first batch, so they were not evaluated (" +
         names + ")";
}

}  // namespace tuner::app
