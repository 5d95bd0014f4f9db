#include "tuner/parameter.hpp"

#include <cmath>
#include <sstream>

#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/option_table.hpp"

namespace tuner {

const char* to_string(ParameterScale scale) {
  return scale == ParameterScale::log ? "log" : "linear";
}

std::optional<std::size_t> find_parameter(const ParameterList& params, const std::string& name) {
  for (std::size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) return i;
  return std::nullopt;
}

std::string parameter_names(const ParameterList& params) {
  std::string out;
  for (const auto& p : params) {
    if (!out.empty()) out += ", ";
    out += p.name;
  }
  return out;
}

std::vector<double> default_values(const ParameterList& params) {
  std::vector<double> v;
  v.reserve(params.size());
  for (const auto& p : params) v.push_back(p.default_value);
  return v;
}

void check_values(const ParameterList& params, std::span<const double> values,
                  const std::string& where) {
  if (values.size() != params.size())
    throw UsageError(where + ": expected " + std::to_string(params.size()) + " values (" +
                     parameter_names(params) + "), got " + std::to_string(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw UsageError(where + ": " + params[i].name + " = " + format_number(values[i]) +
                       " is not a finite number");
}

void check_in_range(const ParameterList& params, std::span<const double> values,
                    const std::string& where) {
  check_values(params, values, where);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i] < params[i].lower || values[i] > params[i].upper)
      throw UsageError(where + ": " + out_of_range_message(params[i], values[i]));
}

}  // namespace tuner
