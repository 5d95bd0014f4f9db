#include "plugins_listing.hpp"

#include "report.hpp"
#include "tuner/optimizer.hpp"

namespace tuner::app {

// A plant's parameters, and its shape in *shape.
ParameterList plugin_parameters(const LoadedPlugin& plugin, std::string* extra,
                                std::optional<PlantShape>* shape) {
  const auto factory = plugin.make_factory();
  if (const auto* p = dynamic_cast<const PlantFactory*>(factory.get())) *shape = p->shape();
  if (const auto* o = dynamic_cast<const OptimizerFactory*>(factory.get()))
    *extra = "population " + std::to_string(o->default_population()) + ", iterations " +
             std::to_string(o->default_iterations()) + ", evaluations " +
             std::to_string(o->initial_evaluations(o->default_population())) + " + " +
             std::to_string(o->evaluations_per_iteration(o->default_population())) +
             " per iteration";
  return factory->parameters();
}

nlohmann::json plugins_listing(const PluginRegistry& registry) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : registry.plugins()) {
    nlohmann::json j = plugin_json(p.info());
    j["description"] = p.info().description;
    std::string extra;
    std::optional<PlantShape> shape;
    try {
      j["parameters"] = parameters_json(plugin_parameters(p, &extra, &shape));
      if (shape) j["shape"] = shape_json(*shape);
    } catch (const std::exception& e) {
      j["error"] = e.what();
    }
    list.push_back(j);
  }
  nlohmann::json warnings = registry.warnings();
  return {{"plugins", list}, {"warnings", warnings}};
}

}  // namespace tuner::app
