#include "plugin_permissions.hpp"

#include <sys/stat.h>

#include <cstdio>

namespace tuner::detail {

namespace {

void check(const std::filesystem::path& path, const char* what,
           std::vector<std::string>& warnings) {
  struct stat st {};
  // stat, not lstat: what matters is the file the loader opens, wherever a link leads.
  if (::stat(path.c_str(), &st) != 0 || (st.st_mode & (S_IWGRP | S_IWOTH)) == 0) return;
  char mode[8];
  std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
  warnings.push_back(path.string() + ": " + what + " is writable by " +
                     ((st.st_mode & S_IWOTH) ? "others" : "its group") + " (mode " + mode +
                     "): whoever can write it chooses the code tuner runs (chmod go-w)");
}

}  // namespace

void warn_if_writable_by_others(const std::filesystem::path& folder,
                                const std::vector<std::filesystem::path>& files,
                                std::vector<std::string>& warnings) {
  check(folder, "plugin folder", warnings);
  for (const auto& file : files) check(file, "plugin file", warnings);
}

}  // namespace tuner::detail
