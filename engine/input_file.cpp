#include "input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "tuner/error.hpp"

namespace tuner::app {

namespace {

UsageError too_large(const std::string& what, std::size_t max_bytes) {
  return UsageError(what + " is larger than the limit of " + std::to_string(max_bytes) + " bytes");
}

}  // namespace

std::string read_input_file(const std::filesystem::path& path, const std::string& what,
                            std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw UsageError(what + " is a directory");
  // A file that says its size is refused by it before a byte is read (a 50 MB log, a disk
  // image under a 1 GiB limit).
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes) throw too_large(what, max_bytes);
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw UsageError(what + " cannot be read" +
                     (errno != 0 ? " (" + std::string(std::strerror(errno)) + ")" : ""));
  // One byte past the limit tells "exactly at the limit" from "larger", without reading a
  // device like /dev/zero forever; a NUL byte ends the read at the chunk that holds it.
  // Read in chunks: the buffer grows with the file, not with the limit (a report's is 1 GiB).
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= max_bytes && in) {
    in.read(chunk, sizeof chunk);
    const std::size_t start = text.size();
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (const std::size_t nul = text.find('\0', start); nul != std::string::npos)
      throw UsageError(what + " holds a NUL byte at offset " + std::to_string(nul) +
                       " (not a JSON text file)");
  }
  if (in.bad()) throw UsageError(what + " cannot be read");
  if (text.size() > max_bytes) throw too_large(what, max_bytes);
  return text;
}

nlohmann::json parse_input_json(const std::string& text, const std::string& what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(what + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

}  // namespace tuner::app
