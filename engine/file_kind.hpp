#pragma once
// What an existing path is when it is not a plain file, for the messages that refuse it.
#include <filesystem>
#include <optional>
#include <string>

namespace tuner::app {

// "a symbolic link", "a directory", "a FIFO", "a device" or "a socket" for what is at `path`
// itself (a final symbolic link is not followed); nothing for a regular file or no entry.
std::optional<std::string> special_file_at(const std::filesystem::path& path);

}  // namespace tuner::app
