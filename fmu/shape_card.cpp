#include "shape_card.hpp"

#include <cmath>
#include <fstream>
#include <iterator>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::fmu {

namespace {
constexpr std::size_t kMaxFileBytes = 1 << 20;  // the engine's bound on every input file
constexpr double kHuge = 1e300;

std::size_t state_index(const std::vector<Quantity>& states, const std::string& name,
                        const std::string& where) {
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].name == name) return i;
  std::string known;
  for (const Quantity& q : states) known += (known.empty() ? "" : ", ") + q.name;
  throw UsageError(where + " names state '" + name +
                   "', which the model does not have (states: " + known + ")");
}
}  // namespace

nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& what) {
  const std::string where = what + " '" + path.string() + "'";
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec)) throw UsageError(where + ": cannot be read");
  std::string text(kMaxFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxFileBytes)
    throw UsageError(where + ": is larger than 1 MiB (1048576 bytes)");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(where + ": not JSON (" + e.what() + ")");
  }
}

double finite_number(const nlohmann::json& j, const std::string& key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) throw UsageError(where + ": " + key + " is missing");
  if (!it->is_number())
    throw UsageError(where + ": " + key + " = " + it->dump() + " is not a number");
  const double v = it->get<double>();
  if (!std::isfinite(v)) throw UsageError(where + ": " + key + " is not finite");
  return v;
}

void refuse_unknown_keys(const nlohmann::json& j, const std::vector<std::string>& known,
                         const std::string& where) {
  if (!j.is_object()) throw UsageError(where + ": is not a JSON object");
  for (const auto& [key, value] : j.items()) {
    bool found = false;
    for (const std::string& k : known) found |= k == key;
    if (!found) throw UsageError(where + ": unknown key '" + key + "'");
  }
}

ShapeCard read_shape_card(const nlohmann::json& j, const std::string& where) {
  ShapeCard card;
  if (j.contains("input_limit")) {
    card.input_limit = finite_number(j, "input_limit", where);
    if (!(*card.input_limit > 0.0))
      throw UsageError(where + ": input_limit = " + format_number(*card.input_limit) +
                       " must be positive");
  }
  if (j.contains("step")) {
    card.step = finite_number(j, "step", where);
    if (!(*card.step > 0.0))
      throw UsageError(where + ": step = " + format_number(*card.step) + " must be positive");
  }
  if (j.contains("default_step")) {
    card.default_step = finite_number(j, "default_step", where);
    if (*card.default_step == 0.0) throw UsageError(where + ": default_step = 0 must be non-zero");
  }
  if (const auto it = j.find("terminal_windows"); it != j.end()) {
    if (!it->is_array()) throw UsageError(where + ": terminal_windows is not a list");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const nlohmann::json& w = (*it)[i];
      const std::string at = where + ": terminal_windows[" + std::to_string(i) + "]";
      refuse_unknown_keys(w, {"state", "lower", "upper", "verb"}, at);
      TerminalWindow window;
      if (!w.contains("state") || !w["state"].is_string())
        throw UsageError(at + ": state is missing or not a name");
      window.state = w["state"].get<std::string>();
      if (w.contains("lower")) window.lower = finite_number(w, "lower", at);
      if (w.contains("upper")) window.upper = finite_number(w, "upper", at);
      if (!window.lower && !window.upper) throw UsageError(at + ": has neither lower nor upper");
      if (window.lower && window.upper && !(*window.lower < *window.upper))
        throw UsageError(at + ": lower = " + format_number(*window.lower) +
                         " is not below upper = " + format_number(*window.upper));
      if (w.contains("verb")) {
        if (!w["verb"].is_string() || w["verb"].get<std::string>().empty())
          throw UsageError(at + ": verb is not a word");
        window.verb = w["verb"].get<std::string>();
      }
      card.terminal_windows.push_back(window);
    }
  }
  if (const auto it = j.find("operating_point"); it != j.end()) {
    const std::string at = where + ": operating_point";
    refuse_unknown_keys(*it, {"state", "input"}, at);
    if (it->contains("input")) card.operating_input = finite_number(*it, "input", at);
    if (const auto s = it->find("state"); s != it->end()) {
      if (!s->is_object()) throw UsageError(at + ": state is not an object of state values");
      for (const auto& [name, value] : s->items())
        card.operating_state.emplace_back(name, finite_number(*s, name, at + ".state"));
    }
  }
  return card;
}

MappedShape map_card_to_shape(std::vector<Quantity> states, Quantity input, std::size_t tracked,
                              const ShapeCard& card, const std::string& where) {
  MappedShape out;
  PlantShape& shape = out.shape;
  shape.operating_point = State(states.size());
  for (const auto& [name, value] : card.operating_state)
    shape.operating_point[state_index(states, name, where + ": operating_point.state")] = value;
  shape.operating_input = card.operating_input;
  shape.tracked_state = tracked;
  shape.input = std::move(input);
  out.parameters.push_back({"input_limit", card.input_limit.value_or(0.0), 0.0, kHuge,
                            shape.input.unit, "|" + shape.input.name + "| limit (0: none)"});
  shape.input_limit_parameter = "input_limit";
  // The first window, when it is symmetric about 0, is the plant's watched terminal condition
  // (|s[i]| >= terminal_limit; its state gets the ise_ and max_abs_ metrics, as a plugin's
  // TerminalCondition does); every other window is a terminal window whose bounds are the plant
  // parameters <state>_min and <state>_max, so --set moves them as it moves a plugin's.
  const auto add_parameter = [&](const std::string& name, double value, const Quantity& q,
                                 const std::string& what) {
    for (const ParameterSpec& p : out.parameters)
      if (p.name == name)
        throw UsageError(where + ": terminal_windows: two windows bound " + q.name + " from the " +
                         what + " side (" + name + "); merge them into one");
    out.parameters.push_back(
        {name, value, -kHuge, kHuge, q.unit, q.name + " " + what + " bound of a terminal window"});
  };
  for (std::size_t k = 0; k < card.terminal_windows.size(); ++k) {
    const TerminalWindow& w = card.terminal_windows[k];
    const std::size_t i =
        state_index(states, w.state, where + ": terminal_windows[" + std::to_string(k) + "]");
    if (k == 0 && w.lower && w.upper && *w.lower == -*w.upper) {
      shape.terminal = TerminalCondition{i, "terminal_limit", w.verb};
      out.parameters.push_back({"terminal_limit", *w.upper, 1e-300, kHuge, states[i].unit,
                                "|" + w.state + "| >= this ends an episode (" + w.verb + ")"});
      continue;
    }
    tuner::TerminalWindow window{i, "", "", w.verb};
    if (w.lower) {
      window.lower_parameter = w.state + "_min";
      add_parameter(window.lower_parameter, *w.lower, states[i], "lower");
    }
    if (w.upper) {
      window.upper_parameter = w.state + "_max";
      add_parameter(window.upper_parameter, *w.upper, states[i], "upper");
    }
    shape.terminal_windows.push_back(std::move(window));
  }
  if (card.default_step) shape.default_step = *card.default_step;
  shape.states = std::move(states);
  validate(shape, where);
  return out;
}

}  // namespace tuner::fmu
