#pragma once
// Runs the built tuner binary in a fresh folder and captures its exit status and output.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace tuner::testing {

struct TunerRun {
  int status = -1;
  std::string out, err;
};

class TunerFolder {
 public:
  TunerFolder() {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("tuner-cli-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TunerFolder() { std::filesystem::remove_all(dir_); }

  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }

  TunerRun run(const std::string& args) const {
    const std::string cmd = "cd '" + dir_.string() + "' && " + TUNER_TEST_BIN + " " + args +
                            " > stdout.txt 2> stderr.txt < /dev/null";
    TunerRun r;
    const int raw = std::system(cmd.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = read("stdout.txt");
    r.err = read("stderr.txt");
    std::filesystem::remove(dir_ / "stdout.txt");
    std::filesystem::remove(dir_ / "stderr.txt");
    return r;
  }

  std::string read(const std::string& name) const {
    std::ifstream in(dir_ / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  nlohmann::json json(const std::string& name) const { return nlohmann::json::parse(read(name)); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  // Files other than those the test wrote itself.
  std::size_t file_count() const {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) n += e.is_regular_file();
    return n;
  }

 private:
  std::filesystem::path dir_;
};

// Starts tuner in `dir` (output to files there) and returns its pid, without waiting for it.
inline pid_t start_tuner(const TunerFolder& dir, const std::string& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.path().c_str()) != 0) _exit(120);
    const std::string cmd = std::string("exec ") + TUNER_TEST_BIN + " " + args +
                            " > stdout.txt 2> stderr.txt < /dev/null";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(121);
  }
  return pid;
}

// The exit status of a started tuner, 128 + N if signal N ended it.
inline int wait_status(pid_t pid) {
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

// The reproducible part of a report: everything but wall-clock times (what two runs of the same
// configuration and seed share at any thread count, and a resumed run with an uninterrupted one).
inline nlohmann::json reproducible(nlohmann::json report) {
  for (auto& h : report["history"]) h.erase("wall_s");
  return nlohmann::json{{"history", report["history"]},
                        {"result", report["result"]},
                        {"evaluations", report["evaluations"]},
                        {"config", report["config"]}};
}

}  // namespace tuner::testing
