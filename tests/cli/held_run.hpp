#pragma once
// A tuner run that waits after its first iteration until the test lets it go on, through the test
// hook TUNER_TEST_HOLD_FILE (docs/reliability.md): a signal sent while it is held lands in a live
// run however fast the machine, so the interrupt tests do not race the run's length.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "run_tuner.hpp"

namespace tuner::testing {

// Whether `pid` has no signal pending: one sent to it has been delivered (its handler entered).
inline bool no_signal_pending(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  bool pending = false;
  for (std::string line; std::getline(in, line);)
    if (line.starts_with("SigPnd:") || line.starts_with("ShdPnd:"))
      pending = pending || line.find_first_not_of("0\t ", 7) != std::string::npos;
  return !pending;
}

// Sends `signal` to `pid` and returns once it is delivered (false if it never is within 60 s).
inline bool deliver(pid_t pid, int signal) {
  ::kill(pid, signal);
  for (int i = 0; i < 60000; ++i) {
    if (no_signal_pending(pid)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

class HeldRun {
 public:
  // Starts tuner with `args` in `dir`; it holds once `checkpoint` (a file in `dir` that the args
  // name with --checkpoint) records its first iteration.
  HeldRun(const TunerFolder& dir, const std::string& args, const std::string& checkpoint)
      : hold_(dir / "hold-the-run") {
    std::ofstream(hold_) << "the test removes this file to let the run go on\n";
    ::setenv("TUNER_TEST_HOLD_FILE", hold_.c_str(), 1);
    pid_ = start_tuner(dir, args);
    ::unsetenv("TUNER_TEST_HOLD_FILE");
    // Header, the first batch, the first iteration; the run holds right after writing them.
    for (int i = 0; i < 60000 && !live_; ++i) {
      const std::string text = dir.read(checkpoint);
      live_ = std::count(text.begin(), text.end(), '\n') >= 3;
      if (!live_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  ~HeldRun() {
    if (!ended_) wait();
  }
  HeldRun(const HeldRun&) = delete;
  HeldRun& operator=(const HeldRun&) = delete;

  // Whether the run reached its hold (false: it failed or took over a minute to get there).
  bool live() const { return live_; }
  pid_t pid() const { return pid_; }
  // Lets the run go on and returns its exit status (128 + N if signal N ended it).
  int wait() {
    std::error_code ignored;
    std::filesystem::remove(hold_, ignored);
    ended_ = true;
    return wait_status(pid_);
  }

 private:
  std::filesystem::path hold_;
  pid_t pid_ = -1;
  bool live_ = false, ended_ = false;
};

}  // namespace tuner::testing
