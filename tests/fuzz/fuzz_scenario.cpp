// libFuzzer target: scenario file text. Any input must either give a valid scenario or a
// UsageError; another exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "../support/position_tilt.hpp"
#include "scenario_file.hpp"
#include "tuner/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // For a four-state position-and-tilt plant: initial states by name or as an array of four.
    const tuner::Scenario s = tuner::app::parse_scenario(
        text, "scenario file 'fuzz.json'", "fuzz", tuner::testing::shared_position_tilt_shape());
    // A scenario that passed validation can be sampled over its whole duration.
    (void)s.reference.at(s.duration);
    (void)s.steps();
  } catch (const tuner::UsageError&) {
  }
  return 0;
}
