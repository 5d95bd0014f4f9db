// libFuzzer target: linear-model plant files (docs/fmu.md), whose keys are also an FMU's plant
// card's (input_limit, terminal_windows, operating_point, default_step, step). Any input must
// either give a plant that can be made at its defaults and stepped once, or a UsageError;
// another exception, a crash or a sanitizer report is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "tuner/error.hpp"
#include "tuner/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The registry reads a plant file by its path, as --plant gives it; one file per process.
  static const std::string path =
      "/tmp/tuner-fuzz-plant-" + std::to_string(static_cast<long>(::getpid())) + ".json";
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    // A new registry each time: it keeps one factory per file.
    const tuner::PluginRegistry registry({});
    const auto factory = registry.plant(path);
    const tuner::PlantShape shape = factory->shape();
    const auto plant = tuner::make_plant(factory, tuner::default_values(factory->parameters()));
    (void)plant->limit_input(1.0);
    if (!shape.operating_point.empty()) {
      try {
        (void)plant->step(shape.operating_point, {shape.operating_input, 0.0}, 1e-3);
      } catch (const tuner::UsageError&) {  // a discrete model stepped at another dt
      }
    }
  } catch (const tuner::UsageError&) {
  }
  return 0;
}
