#pragma once
// An MPI worker rank's part of a tune run's request: its plugin folders (--plugin-dir, a config
// file's, a resumed checkpoint's, made absolute), the plant card and --threads, in the config
// schema, as rank 0 resolved them. Rank 0 sends it with the problem description
// (MpiOptions::worker_request), so a worker takes its request from rank 0 and reads no command
// line; what differs between nodes comes from the node: $TUNER_PLUGIN_PATH and the plugin folder
// of its installation, searched after the request's folders (docs/distributed.md).
#include <nlohmann/json.hpp>

#include "request_values.hpp"

namespace tuner::app {

struct TuneRequest;

// `request` resolved from the store `given`.
nlohmann::json worker_request_json(const TuneRequest& request, const RequestValues& given);

}  // namespace tuner::app
