// Zips an FMU for the tests: fmu_pack OUT.fmu [modelDescription.xml] [binary.so IDENTIFIER]
// (either part may be left out, for the FMUs that lack one). The archive is written to a
// temporary name and renamed, so a failed build leaves no half-written FMU.
#include <zip.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

bool add_file(zip_t* z, const std::string& file, const std::string& entry) {
  zip_source_t* source = zip_source_file(z, file.c_str(), 0, -1);
  if (source == nullptr) return false;
  if (zip_file_add(z, entry.c_str(), source, ZIP_FL_OVERWRITE) < 0) {
    zip_source_free(source);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: fmu_pack OUT.fmu [modelDescription.xml] [binary.so IDENTIFIER]\n");
    return 2;
  }
  const std::string out = argv[1], partial = out + ".partial";
  std::filesystem::remove(partial);
  int error = 0;
  zip_t* z = zip_open(partial.c_str(), ZIP_CREATE | ZIP_EXCL, &error);
  if (z == nullptr) {
    std::fprintf(stderr, "fmu_pack: cannot create %s\n", partial.c_str());
    return 1;
  }
  bool ok = true;
  int next = 2;
  if (argc == 3 || argc == 5) ok &= add_file(z, argv[next++], "modelDescription.xml");
  if (argc >= 4) {
    ok &= zip_dir_add(z, "binaries/linux64", 0) >= 0;
    ok &= add_file(z, argv[next], std::string("binaries/linux64/") + argv[next + 1] + ".so");
  }
  ok &= zip_dir_add(z, "resources", 0) >= 0;
  if (!ok || zip_close(z) != 0) {
    std::fprintf(stderr, "fmu_pack: cannot write %s: %s\n", out.c_str(), zip_strerror(z));
    zip_discard(z);
    return 1;
  }
  std::filesystem::rename(partial, out);
  return 0;
}
