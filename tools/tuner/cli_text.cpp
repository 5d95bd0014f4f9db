#include "cli_text.hpp"

#include <regex>
#include <sstream>

namespace tuner::app {

std::string parse_error_message(const CLI::ParseError& error) {
  const std::string text = error.what();
  std::smatch m;
  static const std::regex at_most(R"(^(-\S+): At Most (\d+) required but received (\d+)$)");
  static const std::regex missing(R"(^(-\S+): (\d+) required (\S+) missing$)");
  static const std::regex exactly(R"(^Expected exactly (\d+) arguments? to (-\S+), got (\d+)$)");
  static const std::regex extras(R"(^The following arguments? (?:was|were) not expected: (.*)$)");
  if (std::regex_match(text, m, at_most))
    return m[1].str() + ": given " + m[3].str() + " times (it takes one value; give it once)";
  if (std::regex_match(text, m, missing))
    return m[1].str() + ": needs a value (" + m[3].str() + ")";
  if (std::regex_match(text, m, exactly))
    return m[2].str() + ": needs " + m[1].str() + " value" + (m[1] == "1" ? "" : "s") + ", got " +
           m[3].str();
  if (std::regex_match(text, m, extras)) {
    if (m[1].str().starts_with("-"))
      return "unknown option " + m[1].str() + " (--help lists the options)";
    return "'" + m[1].str() + "': not an option, nor the value of one (values follow their " +
           "option: --seed 7; --help lists the options)";
  }
  return text;
}

namespace {

// Where a help line's description starts: after the option column's run of two or more spaces.
std::size_t description_column(const std::string& line) {
  const std::size_t first = line.find_first_not_of(' ');
  if (first == std::string::npos) return 0;
  const std::size_t gap = line.find("  ", first);
  if (gap == std::string::npos) return first;
  const std::size_t start = line.find_first_not_of(' ', gap);
  return start == std::string::npos ? first : start;
}

void wrap_line(const std::string& line, std::size_t columns, std::ostringstream& out) {
  if (line.size() <= columns) {
    out << line << '\n';
    return;
  }
  const std::size_t indent = description_column(line);
  std::string rest = line;
  bool first = true;
  while (rest.size() > columns) {
    std::size_t cut = rest.rfind(' ', columns);
    if (cut == std::string::npos || cut <= indent) cut = rest.find(' ', columns);
    if (cut == std::string::npos) break;  // one word longer than the line: left whole
    out << rest.substr(0, cut) << '\n';
    const std::size_t next = rest.find_first_not_of(' ', cut);
    rest = std::string(indent, ' ') + (next == std::string::npos ? "" : rest.substr(next));
    first = false;
  }
  if (!first || !rest.empty()) out << rest << '\n';
}

}  // namespace

std::string wrap_help(const std::string& help, std::size_t columns) {
  std::ostringstream out;
  std::istringstream in(help);
  std::string line;
  while (std::getline(in, line)) wrap_line(line, columns, out);
  return out.str();
}

}  // namespace tuner::app
