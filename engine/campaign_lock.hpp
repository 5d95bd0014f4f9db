#pragma once
// One campaign at a time per output folder: an exclusive advisory lock (flock(2)) on the file
// .campaign.lock in the folder, held for the campaign's life by the process that writes the
// folder (rank 0 under mpirun). The kernel releases it when that process ends, however it ends
// (even by SIGKILL), so a lock is never stale. While held, the file names its holder ("pid 1234
// on host node7"), for the refusal; the holder deletes it as it releases the lock.
#include <filesystem>
#include <string>

namespace tuner::app {

class CampaignLock {
 public:
  // Takes the lock of `folder` (which exists). Throws UsageError starting with `where` and
  // naming the holder's pid and host if another process holds it, or if the lock file cannot be
  // made.
  CampaignLock(const std::filesystem::path& folder, const std::string& where);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

  static constexpr const char* kFileName = ".campaign.lock";

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace tuner::app
