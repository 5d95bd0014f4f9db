#include "model_description.hpp"

#include <charconv>
#include <pugixml.hpp>

#include "tuner/error.hpp"

namespace tuner::fmu {

const RealVariable* ModelDescription::find(const std::string& name) const {
  for (const RealVariable& v : variables)
    if (v.name == name) return &v;
  return nullptr;
}

namespace {

std::optional<double> number_attribute(const pugi::xml_node& node, const char* name,
                                       const std::string& where) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return std::nullopt;
  const std::string text = a.value();
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    throw UsageError(where + ": attribute " + name + "=\"" + text + "\" is not a number");
  return value;
}

std::size_t index_attribute(const pugi::xml_node& node, std::size_t count,
                            const std::string& where) {
  const std::string text = node.attribute("index").value();
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (ec != std::errc() || end != text.data() + text.size() || index < 1 || index > count)
    throw UsageError(where + ": index=\"" + text + "\" is not a ScalarVariable (1 to " +
                     std::to_string(count) + ")");
  return index - 1;
}

}  // namespace

ModelDescription read_model_description(const std::filesystem::path& xml,
                                        const std::filesystem::path& fmu) {
  const std::string where = "FMU '" + fmu.string() + "'";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(xml, ec))
    throw UsageError(where + ": has no modelDescription.xml");
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(xml.c_str());
  const std::string file = where + ": modelDescription.xml";
  if (!parsed)
    throw UsageError(file + ": not XML (" + parsed.description() + " at byte " +
                     std::to_string(parsed.offset) + ")");
  const pugi::xml_node root = doc.child("fmiModelDescription");
  if (!root) throw UsageError(file + ": no fmiModelDescription element");
  const std::string version = root.attribute("fmiVersion").value();
  if (version != "2.0")
    throw UsageError(file + ": fmiVersion=\"" + version + "\", this engine reads FMI 2.0");

  ModelDescription d;
  d.model_name = root.attribute("modelName").value();
  d.guid = root.attribute("guid").value();
  d.version = root.attribute("version").value();
  d.description = root.attribute("description").value();
  if (const auto me = root.child("ModelExchange"))
    d.model_exchange = me.attribute("modelIdentifier").value();
  if (const auto cs = root.child("CoSimulation"))
    d.co_simulation = cs.attribute("modelIdentifier").value();
  if (!d.model_exchange && !d.co_simulation)
    throw UsageError(file + ": declares neither ModelExchange nor CoSimulation");
  if (const auto n = number_attribute(root, "numberOfEventIndicators", file))
    d.event_indicators = static_cast<std::size_t>(*n);

  // Every ScalarVariable counts for the 1-based indices of ModelStructure; only Reals are kept.
  std::vector<std::optional<std::size_t>> real_at;  // ScalarVariable index -> variables index
  for (const pugi::xml_node& sv : root.child("ModelVariables").children("ScalarVariable")) {
    const pugi::xml_node real = sv.child("Real");
    if (!real) {
      real_at.push_back(std::nullopt);
      continue;
    }
    const std::string at = file + ": variable '" + sv.attribute("name").value() + "'";
    RealVariable v;
    v.name = sv.attribute("name").value();
    v.reference = sv.attribute("valueReference").as_uint();
    if (const auto a = sv.attribute("causality")) v.causality = a.value();
    if (const auto a = sv.attribute("variability")) v.variability = a.value();
    v.initial = sv.attribute("initial").value();
    v.description = sv.attribute("description").value();
    v.start = number_attribute(real, "start", at);
    v.min = number_attribute(real, "min", at);
    v.max = number_attribute(real, "max", at);
    v.unit = real.attribute("unit").value();
    real_at.push_back(d.variables.size());
    d.variables.push_back(std::move(v));
  }
  const auto real_index = [&](const pugi::xml_node& node, const std::string& at) {
    const std::size_t i = index_attribute(node, real_at.size(), at);
    if (!real_at[i])
      throw UsageError(at + ": ScalarVariable " + std::to_string(i + 1) + " is not a Real");
    return *real_at[i];
  };
  const pugi::xml_node structure = root.child("ModelStructure");
  for (const pugi::xml_node& u : structure.child("Outputs").children("Unknown"))
    d.outputs.push_back(real_index(u, file + ": ModelStructure/Outputs"));
  for (const pugi::xml_node& u : structure.child("Derivatives").children("Unknown"))
    d.derivatives.push_back(real_index(u, file + ": ModelStructure/Derivatives"));
  // The derivative="k" attributes, checked now that every index is known.
  for (const pugi::xml_node& sv : root.child("ModelVariables").children("ScalarVariable")) {
    const pugi::xml_node real = sv.child("Real");
    if (!real || !real.attribute("derivative")) continue;
    const std::string at = file + ": variable '" + sv.attribute("name").value() + "' derivative";
    const std::string text = real.attribute("derivative").value();
    std::size_t k = 0;
    const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), k);
    if (err != std::errc() || end != text.data() + text.size() || k < 1 || k > real_at.size() ||
        !real_at[k - 1])
      throw UsageError(at + "=\"" + text + "\" is not a Real ScalarVariable");
    for (RealVariable& v : d.variables)
      if (v.name == sv.attribute("name").value()) v.derivative_of = *real_at[k - 1];
  }
  return d;
}

}  // namespace tuner::fmu
