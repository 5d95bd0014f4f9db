// Output files in a folder other users can write to, end to end through the built tuner binary:
// nothing planted at a temporary name or at the target is written through, permissions follow
// the umask, no temporary file outlives a second signal, and writable plugin folders are named.
// (The refusals, a FIFO, folder or device at an output path, a read-only report, a resume from
// a link, FIFO or device, are rows of the bad-input table in docs/errors.md.)
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "held_run.hpp"
#include "run_tuner.hpp"
#include "support/scoped_env.hpp"

namespace tuner {
namespace {

namespace fs = std::filesystem;
using testing::deliver;
using testing::HeldRun;
using testing::ScopedEnv;
using testing::start_tuner;
using testing::TunerFolder;
using testing::wait_status;

const std::string kShortRun =
    "--controller state-feedback --optimizer mcs --iterations 2 --duration 1 --seed 3 --quiet";
const std::string kVictim = "a file the run must not touch\n";

bool is_plain_file(const fs::path& path) { return fs::is_regular_file(fs::symlink_status(path)); }

// The names in `dir` that look like temporary output files (".NAME.tmp-...").
std::vector<std::string> temporaries(const TunerFolder& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(".") && name.find(".tmp") != std::string::npos) names.push_back(name);
  }
  return names;
}

// Whether `name` appears in `dir` within 10 s (a started run is under way).
bool appears(const TunerFolder& dir, const std::string& name) {
  for (int i = 0; i < 20000; ++i) {
    if (fs::exists(dir / name)) return true;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return false;
}

// Sets an environment variable for the runs of one test.
// A folder holding a victim file that links planted by "another user" point to.
class OutputFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir.write("victim.txt", kVictim); }
  void plant_link(const std::string& name) const { fs::create_symlink("victim.txt", dir / name); }
  // The victim unchanged and `name` a regular file holding a completed run's report.
  void expect_victim_kept_and_report_in(const std::string& name) const {
    EXPECT_EQ(dir.read("victim.txt"), kVictim);
    ASSERT_TRUE(is_plain_file(dir / name)) << name;
    EXPECT_EQ(dir.json(name)["status"], "completed") << name;
  }
  const TunerFolder dir;
};

TEST_F(OutputFiles, TheIssuesReproductionLeavesTheVictimAndWritesARegularReport) {
  // A link planted, as soon as the pid is known, at the temporary name tuner used to take.
  const pid_t pid = start_tuner(dir,
                                "--controller state-feedback --max-evaluations 3000 "
                                "--quiet --report r.json");
  plant_link(".r.json.tmp." + std::to_string(pid));
  ASSERT_EQ(wait_status(pid), 0) << dir.read("stderr.txt");
  expect_victim_kept_and_report_in("r.json");
}

TEST_F(OutputFiles, ALinkAtTheTemporaryNameIsNeitherFollowedNorReplaced) {
  // The test hook makes the names known: .r.json.tmp-test0, -test1, ... (docs/reliability.md).
  const ScopedEnv predictable("TUNER_TEST_PREDICTABLE_TEMPORARY", "1");
  plant_link(".r.json.tmp-test0");
  const auto r = dir.run(kShortRun + " --report r.json");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_victim_kept_and_report_in("r.json");
  EXPECT_EQ(fs::read_symlink(dir / ".r.json.tmp-test0"), "victim.txt");  // not ours to remove
  EXPECT_EQ(temporaries(dir), std::vector<std::string>{".r.json.tmp-test0"});
}

TEST_F(OutputFiles, LinksAtEveryTemporaryNameItTriesRefuseTheRunAndTouchNothing) {
  const ScopedEnv predictable("TUNER_TEST_PREDICTABLE_TEMPORARY", "1");
  for (int i = 0; i < 100; ++i) plant_link(".r.json.tmp-test" + std::to_string(i));
  const auto r = dir.run(kShortRun + " --report r.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "tuner: cannot write report 'r.json' (File exists: no free temporary name in 100 "
            "tries)\n");
  EXPECT_EQ(dir.read("victim.txt"), kVictim);
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "r.json")));
}

TEST_F(OutputFiles, ASymlinkAtTheTargetIsReplacedByTheReportNotWrittenThrough) {
  plant_link("r.json");
  fs::create_symlink("ghost.json", dir / "dangling.json");  // a link to no file: none is made
  ASSERT_EQ(dir.run(kShortRun + " --report r.json").status, 0);
  ASSERT_EQ(dir.run(kShortRun + " --report dangling.json").status, 0);
  EXPECT_FALSE(fs::exists(dir / "ghost.json"));
  expect_victim_kept_and_report_in("r.json");
  expect_victim_kept_and_report_in("dangling.json");
}

TEST_F(OutputFiles, ASymlinkAtTheCheckpointIsReplacedAndTheAppendsGoToTheNewFile) {
  plant_link("ck.json");
  const auto r = dir.run(kShortRun + " --checkpoint ck.json --report r.json");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_victim_kept_and_report_in("r.json");
  ASSERT_TRUE(is_plain_file(dir / "ck.json"));
  // Every append landed in the new file: its last line ends the run the report describes.
  const std::string journal = dir.read("ck.json");
  const auto last_line_start = journal.rfind('\n', journal.size() - 2) + 1;
  const auto last = nlohmann::json::parse(journal.substr(last_line_start));
  EXPECT_EQ(last["iteration"][0], 2);
  EXPECT_EQ(last["evaluations"], dir.json("r.json")["evaluations"]);
  const auto resumed = dir.run("--resume ck.json --report resumed.json");
  EXPECT_EQ(resumed.status, 0) << resumed.err;
}

TEST_F(OutputFiles, OutputsGetTheModeTheUmaskGives) {
  for (const auto& [umask_bits, mode] : {std::pair{027, 0640}, std::pair{0, 0666}}) {
    const mode_t was = ::umask(static_cast<mode_t>(umask_bits));
    const auto r = dir.run("simulate --controller state-feedback --duration 1");
    const auto t = dir.run(kShortRun + " --checkpoint ck.json --report r.json");
    ::umask(was);
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_EQ(t.status, 0) << t.err;
    for (const char* name : {"tuner-trajectory.csv", "tuner-summary.json", "r.json", "ck.json"}) {
      struct stat st {};
      ASSERT_EQ(::stat((dir / name).c_str(), &st), 0) << name;
      EXPECT_EQ(st.st_mode & 07777, static_cast<mode_t>(mode))
          << name << " under umask 0" << std::oct << umask_bits;
    }
  }
}

TEST_F(OutputFiles, ASecondSignalLeavesNoTemporaryFileBehind) {
  HeldRun run(dir,
              "--controller state-feedback --optimizer mpso --iterations 30 --duration 1.5 "
              "--seed 11 --quiet --checkpoint ck.json --report part.json",
              "ck.json");
  ASSERT_TRUE(run.live()) << dir.read("stderr.txt");
  // The report's temporary is made only when the report is written, so a run cut before that
  // leaves none.
  // Two different signals: a second SIGINT sent while the first is pending would merge with it.
  ASSERT_TRUE(deliver(run.pid(), SIGINT));
  ASSERT_TRUE(deliver(run.pid(), SIGTERM));
  EXPECT_EQ(run.wait(), 143);
  EXPECT_EQ(temporaries(dir), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(dir / "part.json"));
}

// The report's temporary is made when the report is written, so a run killed before (SIGKILL
// runs no handler) leaves none; a later report of the same name deletes the temporaries that a
// killed writer left (unlocked, of its name pattern) and keeps one another writer holds.
TEST_F(OutputFiles, ASigkilledRunLeavesNoReportTemporaryAndARerunRemovesStaleOnes) {
  const pid_t pid = start_tuner(dir,
                                "--controller state-feedback --optimizer mpso --iterations 250 "
                                "--duration 1.5 --seed 11 --quiet --checkpoint ck.json "
                                "--report r.json");
  ASSERT_TRUE(appears(dir, "ck.json")) << dir.read("stderr.txt");
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_status(pid), 128 + SIGKILL);
  for (const std::string& name : temporaries(dir))
    EXPECT_FALSE(name.starts_with(".r.json.tmp-")) << name;

  dir.write(".r.json.tmp-Stale0123456", "left by a killed writer\n");
  dir.write(".r.json.tmp-Held01234567", "another writer's, still open\n");
  dir.write(".r.json.tmp-short", "not of the pattern\n");
  dir.write(".other.json.tmp-Stale0123456", "another target's\n");
  const int held = ::open((dir / ".r.json.tmp-Held01234567").c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX), 0);
  const auto r = dir.run(kShortRun + " --report r.json");
  ::close(held);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(dir.json("r.json")["status"], "completed");
  EXPECT_FALSE(fs::exists(dir / ".r.json.tmp-Stale0123456"));
  EXPECT_TRUE(fs::exists(dir / ".r.json.tmp-Held01234567"));
  EXPECT_TRUE(fs::exists(dir / ".r.json.tmp-short"));
  EXPECT_TRUE(fs::exists(dir / ".other.json.tmp-Stale0123456"));
}

// A plugin folder of its own holding a copy of one built plugin, with the modes given.
void plugin_folder(const TunerFolder& dir, fs::perms folder, fs::perms file) {
  fs::create_directories(dir / "plugins");
  fs::copy_file(fs::path(TUNER_TEST_PLUGIN_DIR) / "tuner-lqr.so", dir / "plugins/tuner-lqr.so",
                fs::copy_options::overwrite_existing);
  fs::permissions(dir / "plugins", folder);
  fs::permissions(dir / "plugins/tuner-lqr.so", file);
}

TEST(PluginPermissions, AFolderOrPluginOthersCanWriteIsNamedInOneWarningLine) {
  using fs::perms;
  const TunerFolder dir;
  const perms safe_dir = perms::owner_all | perms::group_read | perms::group_exec |
                         perms::others_read | perms::others_exec;  // 0755
  const perms safe_file = safe_dir;                                // 0755
  const std::string list = "plugins --plugin-dir " + (dir / "plugins").string();

  plugin_folder(dir, perms::all, safe_file);  // 0777
  auto r = dir.run(list);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("tuner: warning: " + (dir / "plugins").string() +
                       ": plugin folder is writable by others (mode 0777)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("plugin file"), std::string::npos) << r.err;

  plugin_folder(dir, safe_dir, safe_file | perms::group_write);  // 0775
  r = dir.run(list);
  EXPECT_NE(r.err.find("tuner: warning: " + (dir / "plugins/tuner-lqr.so").string() +
                       ": plugin file is writable by its group (mode 0775)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("plugin folder is"), std::string::npos) << r.err;

  plugin_folder(dir, safe_dir, safe_file);
  r = dir.run(list);
  EXPECT_EQ(r.err.find("writable"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace tuner
