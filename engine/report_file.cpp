#include "report_file.hpp"

#include "input_file.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

// Whether the subtree at `path` is kept: it lies inside a part, or holds one.
bool kept(const std::vector<std::string>& path, const ReportParts& parts) {
  std::string dotted;
  for (const std::string& key : path) dotted += (dotted.empty() ? "" : ".") + key;
  for (const std::string& part : parts)
    if (part == dotted || part.starts_with(dotted + ".") || dotted.starts_with(part + "."))
      return true;
  return false;
}

}  // namespace

json read_report(const std::filesystem::path& path, const std::string& what,
                 const ReportParts& parts) {
  const std::string text = read_input_file(path, what, kMaxReportBytes);
  if (parts.empty()) return parse_input_json(text, what);
  // Keys are dropped while parsing, so a report's time responses never become a DOM.
  std::vector<std::string> keys;  // the object keys from the top to the value being parsed
  const json::parser_callback_t keep = [&](int depth, json::parse_event_t event, json& parsed) {
    if (event != json::parse_event_t::key) return true;
    keys.resize(static_cast<std::size_t>(depth - 1));
    keys.push_back(parsed.get<std::string>());
    return kept(keys, parts);
  };
  try {
    return json::parse(text, keep);
  } catch (const json::exception&) {
    return parse_input_json(text, what);  // the error as every reader words it
  }
}

}  // namespace tuner::app
