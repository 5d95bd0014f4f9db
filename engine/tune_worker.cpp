// Rank > 0 of a tune run's MPI job (engine.hpp: serve_tune_worker): the plugins and threads of
// the request rank 0 sends with each problem (tune_worker.hpp).
#include "tune_worker.hpp"

#include <filesystem>
#include <memory>

#include "engine.hpp"
#include "mpi_run.hpp"
#include "registry_setup.hpp"
#include "tune_request.hpp"

namespace tuner::app {

using nlohmann::json;

json worker_request_json(const TuneRequest& request, const RequestValues& given) {
  json out = json::object();
  if (!request.plugin_dirs.empty()) out["plugin-dir"] = request.plugin_dirs;
  if (const auto card = given.scalar("plant-card"))
    out["plant-card"] = std::filesystem::absolute(card->text).lexically_normal().string();
  if (request.threads > 0) out["threads"] = request.threads;
  return out;
}

int serve_tune_worker(MpiRun& mpi) {
  return mpi.serve([](const json& request) {
    RequestValues values(tune_options());
    values.load_config(request, "the request from rank 0");
    WorkerPlugins plugins;
    plugins.threads = resolve_tune_request(values).threads;
    plugins.registry = std::make_shared<const PluginRegistry>(make_registry(values));
    return plugins;
  });
}

}  // namespace tuner::app
