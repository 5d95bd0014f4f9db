// libFuzzer target: config file bytes, read from a file as `tuner --config` reads them, into a
// request store with one option of each shape (scalar, whole number, number, list, name=value list,
// flag), then resolved the way the commands resolve them. Any input must end in a UsageError or
// in values; another exception, a crash or a sanitizer report is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "request_values.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace {

const std::string& config_path() {
  static const std::string path = "/tmp/tuner-fuzz-config-" + std::to_string(::getpid()) + ".json";
  return path;
}

void resolve(const tuner::app::RequestValues& r) {
  (void)r.text("controller", "mismc");
  (void)r.count("iterations", 1, 1'000'000);
  (void)r.count("seed", 0, UINT64_MAX);
  (void)r.number("dt");
  (void)r.flag("quiet");
  for (const auto& n : tuner::app::named_numbers(r.list("set"))) (void)n.value;
  for (const auto& g : r.list("bounds")) {
    const auto [name, range] = tuner::split_assignment(g.text, g.where);
    const std::size_t colon = range.find(':');
    if (colon == std::string::npos) continue;
    (void)tuner::parse_number(range.substr(0, colon), g.where);
    (void)tuner::parse_number(range.substr(colon + 1), g.where);
  }
  (void)r.list("scenario");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::ofstream(config_path(), std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  using tuner::app::ValueKind;
  tuner::app::RequestValues request({{"controller", ValueKind::scalar, "", ""},
                                     {"iterations", ValueKind::scalar, "", ""},
                                     {"seed", ValueKind::scalar, "", ""},
                                     {"dt", ValueKind::scalar, "", ""},
                                     {"config", ValueKind::scalar, "", ""},
                                     {"set", ValueKind::list, "", ""},
                                     {"bounds", ValueKind::list, "", ""},
                                     {"scenario", ValueKind::list, "", ""},
                                     {"quiet", ValueKind::flag, "", ""}});
  try {
    request.load_config(config_path());
    resolve(request);
  } catch (const tuner::UsageError&) {
  }
  return 0;
}
