// libFuzzer target: campaign file bytes, read from a file as `tuner campaign` reads them, into the
// grid of runs, each with its id, places and output paths. Any input must end in a UsageError or
// in a campaign; another exception, a crash, a sanitizer report or a hang is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "campaign_file.hpp"
#include "tuner/error.hpp"

namespace {

const std::string& campaign_path() {
  static const std::string path =
      "/tmp/tuner-fuzz-campaign-" + std::to_string(::getpid()) + ".json";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::ofstream(campaign_path(), std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const tuner::app::Campaign c = tuner::app::read_campaign(campaign_path());
    (void)c.identity().dump();
    (void)c.index_path();
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      (void)c.report_path(i);
      (void)c.checkpoint_path(i);
    }
  } catch (const tuner::UsageError&) {
  }
  return 0;
}
