#pragma once
// Reading a small input file (a config or scenario file) whole, with a size limit, so that a
// wrong path (a directory, /dev/zero, a 50 MB log) is refused at once instead of hanging or
// exhausting memory.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace tuner::app {

// Config and scenario files are a few hundred bytes; 1 MiB leaves room for comments and long
// lists while keeping the parse instant.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 20;

// The bytes of `path`. `what` names the file in errors ("config file 'x.json'"). Throws
// UsageError if the path is a directory, cannot be opened or read, is larger than `max_bytes`
// (read no further than that), or holds a NUL byte (JSON text has none; a parser would stop
// there and ignore the rest).
std::string read_input_file(const std::filesystem::path& path, const std::string& what,
                            std::size_t max_bytes = kMaxInputFileBytes);

// Parses JSON text read from `what`; throws UsageError naming it for a syntax error and for a
// number too large for a double (1e999), which the parser reports as another kind of error.
nlohmann::json parse_input_json(const std::string& text, const std::string& what);

}  // namespace tuner::app
