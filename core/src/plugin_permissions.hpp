#pragma once
// Plugin files and folders that users other than their owner may write: whoever can write them
// chooses the code tuner runs, so loading from them earns a warning (as ssh does for keys).
#include <filesystem>
#include <string>
#include <vector>

namespace tuner::detail {

// Appends to `warnings` one line for `folder` and one for each of `files` that is writable by
// its group or by others, naming the path and its mode.
void warn_if_writable_by_others(const std::filesystem::path& folder,
                                const std::vector<std::filesystem::path>& files,
                                std::vector<std::string>& warnings);

}  // namespace tuner::detail
