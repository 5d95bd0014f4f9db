// libFuzzer target: a problem description's JSON text (a checkpoint's "problem", what rank 0 sends
// an MPI worker), read by problem_description_from_json. Any input must end in a UsageError or in
// a description; another exception, a crash or a sanitizer report is a bug. A description that
// was accepted must write a JSON form that reads back to the same description.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "input_file.hpp"
#include "tuner/error.hpp"
#include "tuner/problem_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json once;
  try {
    const nlohmann::json doc = tuner::app::parse_input_json(text, "problem 'fuzz.json'");
    once = tuner::to_json(tuner::problem_description_from_json(doc, "problem 'fuzz.json'"));
  } catch (const tuner::UsageError&) {
    return 0;
  }
  // Outside the try: a refusal of the description's own JSON form is a bug too.
  const nlohmann::json twice =
      tuner::to_json(tuner::problem_description_from_json(once, "the round trip"));
  if (once != twice) std::abort();
  return 0;
}
