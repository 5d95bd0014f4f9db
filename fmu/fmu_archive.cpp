#include "fmu_archive.hpp"

#include <zip.h>

#include <fstream>
#include <memory>
#include <vector>

#include "tuner/error.hpp"

namespace tuner::fmu {

namespace {

struct ArchiveCloser {
  void operator()(zip_t* z) const { zip_discard(z); }  // read only: nothing to write back
};
struct EntryCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

// An entry name that stays inside the folder: relative, no "..", no empty name.
bool safe_entry_name(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos) return false;
  for (const auto& part : std::filesystem::path(name))
    if (part == "..") return false;
  return true;
}

}  // namespace

void unzip(const std::filesystem::path& archive, const std::filesystem::path& into) {
  const std::string where = "FMU '" + archive.string() + "'";
  int error = 0;
  std::unique_ptr<zip_t, ArchiveCloser> z(zip_open(archive.c_str(), ZIP_RDONLY, &error));
  if (!z) {
    zip_error_t e;
    zip_error_init_with_code(&e, error);
    const std::string why = zip_error_strerror(&e);
    zip_error_fini(&e);
    throw UsageError(where + ": is not a zip archive (" + why + ")");
  }
  const zip_int64_t entries = zip_get_num_entries(z.get(), 0);
  std::vector<char> buffer(1 << 16);
  for (zip_int64_t i = 0; i < entries; ++i) {
    const char* raw = zip_get_name(z.get(), static_cast<zip_uint64_t>(i), 0);
    const std::string name = raw ? raw : "";
    if (!safe_entry_name(name))
      throw UsageError(where + ": entry '" + name + "' would be unpacked outside the FMU's folder");
    const std::filesystem::path target = into / name;
    std::error_code ec;
    if (name.back() == '/') {
      std::filesystem::create_directories(target, ec);
      if (ec) throw RunError(where + ": cannot make '" + target.string() + "': " + ec.message());
      continue;
    }
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) throw RunError(where + ": cannot make '" + target.string() + "': " + ec.message());
    std::unique_ptr<zip_file_t, EntryCloser> in(
        zip_fopen_index(z.get(), static_cast<zip_uint64_t>(i), 0));
    if (!in)
      throw UsageError(where + ": cannot read entry '" + name + "' (" + zip_strerror(z.get()) +
                       ")");
    std::ofstream out(target, std::ios::binary | std::ios::trunc);
    if (!out) throw RunError(where + ": cannot write '" + target.string() + "'");
    for (;;) {
      const zip_int64_t got = zip_fread(in.get(), buffer.data(), buffer.size());
      if (got < 0)
        throw UsageError(where + ": entry '" + name + "' is damaged (" +
                         zip_file_strerror(in.get()) + ")");
      if (got == 0) break;
      out.write(buffer.data(), static_cast<std::streamsize>(got));
    }
    if (!out) throw RunError(where + ": cannot write '" + target.string() + "'");
  }
}

}  // namespace tuner::fmu
