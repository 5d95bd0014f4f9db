#include "run_identity.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {

json report_view_of(json config, const json& scenarios, json plugins) {
  config.erase("time-limit");
  config.erase("plugin-dir");
  for (json& p : plugins)
    if (p.is_object()) p.erase("path");
  return {{"config", std::move(config)}, {"scenarios", scenarios}, {"plugins", std::move(plugins)}};
}

}  // namespace

json checkpoint_view(json config, json problem, json optimizer) {
  config.erase("time-limit");
  return {{"config", std::move(config)},
          {"problem", std::move(problem)},
          {"optimizer", std::move(optimizer)}};
}

json RunIdentity::checkpoint_view() const {
  return app::checkpoint_view(config, problem, optimizer);
}

json RunIdentity::report_view() const { return report_view_of(config, scenarios, plugins); }

json report_view(const json& report) {
  return report_view_of(report.at("config"), report.value("scenarios", json()),
                        report.at("plugins"));
}

}  // namespace tuner::app
