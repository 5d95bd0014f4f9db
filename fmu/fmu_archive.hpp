#pragma once
// Unpacking an FMU (a zip archive) with libzip into a folder.
#include <filesystem>
#include <string>

namespace tuner::fmu {

// Extracts every entry of the zip at `archive` under `into`. Throws UsageError naming `archive`
// if it is not a zip, an entry's name would leave `into` (absolute, or with ".."), or an entry
// cannot be read; RunError if a file cannot be written.
void unzip(const std::filesystem::path& archive, const std::filesystem::path& into);

}  // namespace tuner::fmu
