#include "tuner/format.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "tuner/error.hpp"

namespace tuner {

std::string format_number(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

std::string format_exact(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 17);
  return std::string(buf, r.ptr);
}

double parse_number(std::string_view text, const std::string& where) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && *first == '+') ++first;  // from_chars refuses a leading '+'
  const auto r = std::from_chars(first, last, value);
  if (text.empty() || r.ec == std::errc::invalid_argument || r.ptr != last)
    throw UsageError(where + ": '" + std::string(text) + "' is not a number");
  if (r.ec == std::errc::result_out_of_range || !std::isfinite(value))
    throw UsageError(where + ": '" + std::string(text) + "' is not a finite number");
  return value;
}

std::vector<double> parse_number_list(std::string_view text, const std::string& where) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item =
        text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    values.push_back(parse_number(item, where));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return values;
}

std::pair<std::string, std::string> split_assignment(std::string_view text,
                                                     const std::string& where) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw UsageError(where + ": '" + std::string(text) + "' is not of the form key=value");
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

}  // namespace tuner
