// Interrupts, checkpoints and resume, end to end through the built tuner binary.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "held_run.hpp"
#include "run_tuner.hpp"

namespace tuner {
namespace {

using nlohmann::json;
using testing::deliver;
using testing::HeldRun;
using testing::reproducible;
using testing::TunerFolder;

// A checkpoint journal's lines, and back.
std::vector<json> journal_lines(const std::string& text) {
  std::vector<json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  return lines;
}

std::string journal_text(const std::vector<json>& lines) {
  std::string text;
  for (const json& line : lines) text += line.dump() + "\n";
  return text;
}

// The run the interrupt tests signal while it is held after its first iteration (HeldRun): its
// length does not matter, only that it has more than one iteration.
const std::string kRun =
    "--controller state-feedback --optimizer mpso --iterations 30 --duration 1.5 --seed 11 "
    "--quiet";

class ResumeEachOptimizer : public ::testing::TestWithParam<const char*> {};

TEST_P(ResumeEachOptimizer, RunStoppedByItsTimeLimitAndResumedEqualsAnUninterruptedRun) {
  const TunerFolder dir;
  const std::string base = std::string("--controller ismc --optimizer ") + GetParam() +
                           " --iterations 12 --duration 4 --seed 5 --quiet";
  ASSERT_EQ(dir.run(base + " --report full.json").status, 0);
  // The time limit stops the run at the first iteration boundary after it.
  const auto first = dir.run(base + " --time-limit 1e-6 --checkpoint ck.json --report part.json");
  ASSERT_EQ(first.status, 0) << first.err;
  const json part = dir.json("part.json");
  EXPECT_EQ(part["stop_reason"], "time_limit");
  ASSERT_LT(part["history"].size(), 13u);
  const auto resumed = dir.run("--resume ck.json --report resumed.json");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const json full = dir.json("full.json"), res = dir.json("resumed.json");
  EXPECT_EQ(res["status"], "completed");
  EXPECT_EQ(res["history"].size(), 13u);
  EXPECT_EQ(reproducible(res).dump(), reproducible(full).dump()) << GetParam();
  // The config is the original one (the session's time limit is not carried over).
  EXPECT_EQ(res["config"], full["config"]);
  // The checkpoint kept being written: at the end it holds the whole run.
  const json last = journal_lines(dir.read("ck.json")).back();
  EXPECT_EQ(last["evaluations"], full["evaluations"]);
}

INSTANTIATE_TEST_SUITE_P(Cli, ResumeEachOptimizer,
                         ::testing::Values("mpso", "mcs", "pso", "cs", "cmaes", "de", "random",
                                           // The configurations of docs/tuning.md part c.
                                           "cmaes --population 30 --opt sigma0=0.5 --opt start=1",
                                           "de --population 20 --opt variant=2 --opt crossover=1 "
                                           "--opt bounds=1",
                                           "cmaes --population 30 --opt sigma0=0.5 --opt start=1 "
                                           "--opt restarts=0",
                                           "de --population 20 --opt variant=2 --opt crossover=1 "
                                           "--opt bounds=1 --opt mutation=1"));

TEST(Resume, BuildsTheRecordedProblemNotTheScenarioFileAsItIsNow) {
  const TunerFolder dir;
  const auto scenario = [&](double duration) {
    dir.write("my.json", R"({"name": "mine", "reference": {"kind": "step", "amplitude": 0.5},
                             "duration": )" +
                             std::to_string(duration) + R"(, "dt": 0.001})");
  };
  scenario(1.5);
  const std::string base =
      "--controller state-feedback --optimizer pso --iterations 4 --seed 2 --quiet "
      "--scenario my.json";
  ASSERT_EQ(dir.run(base + " --report full.json").status, 0);
  ASSERT_EQ(dir.run(base + " --time-limit 1e-6 --checkpoint ck.json --report part.json").status, 0);
  scenario(3.0);  // the file changed since: the run goes on with the problem it started with
  const auto resumed = dir.run("--resume ck.json --report resumed.json");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const json full = dir.json("full.json"), res = dir.json("resumed.json");
  EXPECT_EQ(res["scenarios"][0]["duration"], 1.5);
  EXPECT_EQ(reproducible(res).dump(), reproducible(full).dump());
}

TEST(Resume, FromAnotherWorkingFolderAndWithOtherPluginFoldersWhenThePluginsAreTheSame) {
  const TunerFolder first, elsewhere;
  // The rogue plant and controller exist only in these copies: a resume must find them there.
  std::filesystem::copy(ROGUE_PLUGIN_FOLDER, first / "plugs");
  std::filesystem::copy(ROGUE_PLUGIN_FOLDER, elsewhere / "other");
  const std::string base =
      "--plugin-dir plugs --plant rogue --controller rogue --optimizer pso --population 6 "
      "--iterations 6 --duration 0.5 --seed 3 --quiet";
  ASSERT_EQ(first.run(base + " --report full.json").status, 0);
  const auto part = first.run(base + " --time-limit 1e-6 --checkpoint ck.json --report part.json");
  ASSERT_EQ(part.status, 0) << part.err;
  ASSERT_EQ(first.json("part.json")["stop_reason"], "time_limit");
  const json full = first.json("full.json");
  EXPECT_EQ(full["config"]["plugin-dir"], json::array({(first.path() / "plugs").string()}));
  const std::string checkpoint = (first / "ck.json").string();

  // From another working folder: the checkpoint's folder, stored absolute, is found.
  const auto moved =
      elsewhere.run("--resume " + checkpoint + " --checkpoint ck2.json --report moved.json");
  ASSERT_EQ(moved.status, 0) << moved.err;
  EXPECT_EQ(reproducible(elsewhere.json("moved.json")).dump(), reproducible(full).dump());

  // With another plugin folder holding the same plugins (kind, name, version, API version).
  const auto other = elsewhere.run("--resume " + checkpoint +
                                   " --plugin-dir other --checkpoint ck3.json --report other.json");
  ASSERT_EQ(other.status, 0) << other.err;
  const json resumed = elsewhere.json("other.json");
  EXPECT_EQ(resumed["config"]["plugin-dir"], json::array({(elsewhere.path() / "other").string()}));
  for (const char* key : {"history", "result", "evaluations"})
    EXPECT_EQ(reproducible(resumed)[key].dump(), reproducible(full)[key].dump()) << key;
}

TEST(Interrupt, SigintFinishesTheBatchWritesAnInterruptedReportAndResumesToTheSameResult) {
  const TunerFolder dir;
  HeldRun run(dir, kRun + " --checkpoint ck.json --report part.json", "ck.json");
  ASSERT_TRUE(run.live()) << dir.read("stderr.txt");
  ASSERT_TRUE(deliver(run.pid(), SIGINT));
  ASSERT_EQ(run.wait(), 130) << dir.read("stderr.txt");
  // One line says how to go on, with the exact command (the resume below runs it).
  const std::string hint = "tuner: interrupted; the checkpoint is kept, go on with: ";
  const std::string err = dir.read("stderr.txt");
  ASSERT_NE(err.find(hint + "tuner --resume ck.json\n"), std::string::npos) << err;
  // Besides the run's own warnings (--quiet prints them on stderr), that line alone.
  std::istringstream lines(err);
  int other = 0;
  for (std::string line; std::getline(lines, line);)
    other += !line.starts_with("tuner: warning: ") && !line.starts_with(hint);
  EXPECT_EQ(other, 0) << err;
  const json part = dir.json("part.json");
  EXPECT_EQ(part["status"], "interrupted");
  EXPECT_EQ(part["stop_reason"], "signal");
  // Signalled during its first iteration, the run stops before the next batch.
  EXPECT_EQ(part["history"].size(), 1u);
  // The report's best is the best of everything evaluated, so no better than the full run's.
  const auto resumed = dir.run("--resume ck.json --threads 1 --report resumed.json");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  ASSERT_EQ(dir.run(kRun + " --report full.json").status, 0);
  const json full = dir.json("full.json"), res = dir.json("resumed.json");
  EXPECT_EQ(reproducible(res).dump(), reproducible(full).dump());
  EXPECT_GE(part["result"]["best"]["cost"].get<double>(),
            full["result"]["best"]["cost"].get<double>());
}

// kRun with `checkpoint` (as the shell reads it) and `more`, sent `signal` while it is held after
// its first iteration; its exit status (-1 if the run never got there).
int interrupted_run(const TunerFolder& dir, const std::string& checkpoint, const std::string& file,
                    const std::string& more, int signal) {
  HeldRun run(dir, kRun + " --checkpoint " + checkpoint + " " + more, file);
  if (!run.live() || !deliver(run.pid(), signal)) return -1;
  return run.wait();
}

TEST(Interrupt, SigtermExits143WithAnInterruptedReport) {
  const TunerFolder dir;
  ASSERT_EQ(interrupted_run(dir, "ck.json", "ck.json", "--report part.json", SIGTERM), 143);
  EXPECT_EQ(dir.json("part.json")["status"], "interrupted");
  EXPECT_NE(dir.read("stderr.txt").find("go on with: tuner --resume ck.json\n"), std::string::npos)
      << dir.read("stderr.txt");
}

TEST(Interrupt, TheResumeHintQuotesACheckpointPathForTheShell) {
  const TunerFolder dir;
  ASSERT_EQ(interrupted_run(dir, "\"it's here.json\"", "it's here.json", "--report p.json", SIGINT),
            130);
  const std::string err = dir.read("stderr.txt");
  const std::string command = "tuner --resume 'it'\\''s here.json'";
  ASSERT_NE(err.find("go on with: " + command + "\n"), std::string::npos) << err;
  // The command as printed, run by a shell, finds the checkpoint and goes on to the end.
  const auto resumed = dir.run(command.substr(std::string("tuner ").size()) + " --report r.json");
  EXPECT_EQ(resumed.status, 0) << resumed.err;
}

TEST(Interrupt, SecondSignalStopsAtOnceWithoutTouchingTheReportOrTheCheckpoint) {
  const TunerFolder dir;
  dir.write("part.json", "an earlier report\n");
  HeldRun run(dir, kRun + " --checkpoint ck.json --report part.json", "ck.json");
  ASSERT_TRUE(run.live()) << dir.read("stderr.txt");
  ASSERT_TRUE(deliver(run.pid(), SIGINT));
  ASSERT_TRUE(deliver(run.pid(), SIGTERM));
  EXPECT_EQ(run.wait(), 143);  // the second signal's status, at once, while the run was held
  EXPECT_EQ(dir.read("part.json"), "an earlier report\n");
  // The checkpoint still resumes (a torn last line, if the signal cut an append, is dropped).
  const auto resumed = dir.run("--resume ck.json --report resumed.json");
  EXPECT_EQ(resumed.status, 0) << resumed.err;
}

// As Slurm at a job's time limit: the step daemon and srun each send SIGTERM, 0.1 s apart. One
// request: the run ends as for one signal, with its interrupted report. Both are delivered while
// the run is held, so a second SIGTERM taken for a second request would end it with no report.
TEST(Interrupt, TheSameSignalTwiceWithinASecondIsOneRequest) {
  const TunerFolder dir;
  HeldRun run(dir, kRun + " --checkpoint ck.json --report part.json", "ck.json");
  ASSERT_TRUE(run.live()) << dir.read("stderr.txt");
  ASSERT_TRUE(deliver(run.pid(), SIGTERM));
  ASSERT_TRUE(deliver(run.pid(), SIGTERM));
  EXPECT_EQ(run.wait(), 143);
  ASSERT_TRUE(std::filesystem::exists(dir / "part.json")) << "the second SIGTERM stopped the run";
  const json part = dir.json("part.json");
  EXPECT_EQ(part["status"], "interrupted");
  EXPECT_EQ(part["history"].size(), 1u);
}

class Refusal : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto r = dir.run(
        "--controller state-feedback --optimizer mcs --iterations 3 --duration 2 --seed 2 --quiet "
        "--time-limit 1e-6 --checkpoint ck.json --report part.json");
    ASSERT_EQ(r.status, 0) << r.err;
    lines = journal_lines(dir.read("ck.json"));
    ASSERT_GE(lines.size(), 3u);  // header, the initial batch, the end of iteration 0
  }
  // Resumes from `text` written as bad.json; expects exit 2, one line naming `fragment`, no report.
  void expect_refused(const std::string& text, const std::string& extra,
                      const std::string& fragment) {
    dir.write("bad.json", text);
    const auto r = dir.run("--resume bad.json --report out.json " + extra);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));
  }
  void expect_refused(const std::vector<json>& doc, const std::string& extra,
                      const std::string& fragment) {
    expect_refused(journal_text(doc), extra, fragment);
  }
  TunerFolder dir;
  std::vector<json> lines;
};

TEST_F(Refusal, AChangedSettingIsNamedWithBothValues) {
  expect_refused(lines, "--seed 3", "config.seed is 2 there but 3 here");
  expect_refused(lines, "--set M=5", "config.set");
}

TEST_F(Refusal, AnotherToolVersionOrFormat) {
  auto other = lines;
  other[0]["tool_version"] = "0.0.9";
  expect_refused(other, "", "written by tuner 0.0.9");
  other = lines;
  other[0]["checkpoint_format"] = 7;
  expect_refused(other, "", "checkpoint format 7");
}

TEST_F(Refusal, AnotherPluginVersion) {
  auto other = lines;
  // Plugins are the same by kind, name and versions, not by path (a moved build still resumes).
  const json& problem = lines[0]["run"]["problem"];
  EXPECT_FALSE(problem["plant"].contains("path"));
  EXPECT_FALSE(lines[0]["run"]["optimizer"].contains("path"));
  // The problem is built from the recorded description: its plugins are checked by name.
  other[0]["run"]["problem"]["controller"]["version"] = "9.9.9";
  expect_refused(other, "",
                 "controller 'state-feedback' is version " +
                     problem["controller"]["version"].get<std::string>() +
                     ", the problem needs version 9.9.9");
  other = lines;
  other[0]["run"]["optimizer"]["version"] = "9.9.9";
  expect_refused(other, "", "is from another run: optimizer.version is \"9.9.9\" there");
}

TEST_F(Refusal, ACheckpointOfTheFormatBeforeProblemDescriptions) {
  auto other = lines;
  other[0]["checkpoint_format"] = 1;
  expect_refused(other, "",
                 "checkpoint format 1, this tuner reads format 4 (format 1 records no "
                 "problem description: run it again)");
}

TEST_F(Refusal, AMalformedProblemDescriptionIsNamedByItsKey) {
  auto other = lines;
  other[0]["run"]["problem"]["cases"][0]["scenario"]["dt"] = "fast";
  expect_refused(other, "", "checkpoint 'bad.json': cases[0].scenario.dt: is not a number");
}

TEST_F(Refusal, ABatchTheOptimizerDoesNotAskForAgain) {
  auto other = lines;
  other[1]["digest"] = "123abc";
  expect_refused(other, "", "batch 0 asked for now differs from the recorded one");
}

TEST_F(Refusal, CostsThatDoNotAddUpOrAMalformedFile) {
  auto other = lines;
  other[1]["costs"].push_back(1.0);
  expect_refused(other, "", "costs but its state counts");
  other = lines;
  other[2].erase("best_gains");
  expect_refused(other, "", "line 3 is malformed");
  expect_refused("{\"status\": \"completed\"}\n", "", "not a tuner checkpoint");
  expect_refused("", "", "not a tuner checkpoint");
}

TEST_F(Refusal, ATornLastLineAndAnUnfinishedIterationAreDroppedNotRefused) {
  // A run killed while appending leaves a partial line; the batches of an unfinished iteration
  // have no iteration line after them. Both are redone on resume.
  const std::string text = journal_text(lines) + journal_text({lines[1]}) + "{\"digest\": \"ab";
  dir.write("torn.json", text);
  const auto r = dir.run("--resume torn.json --report out.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(dir.json("out.json")["status"], "completed");
  // The rewritten checkpoint has whole lines only.
  for (const json& line : journal_lines(dir.read("torn.json"))) EXPECT_TRUE(line.is_object());
}

TEST_F(Refusal, ACheckpointWithNoCompletedIterationStartsTheRunOver) {
  dir.write("fresh.json", journal_text({lines[0]}));
  ASSERT_EQ(dir.run("--resume fresh.json --report out.json").status, 0);
  ASSERT_EQ(dir.run("--controller state-feedback --optimizer mcs --iterations 3 --duration 2 "
                    "--seed 2 --quiet --report full.json")
                .status,
            0);
  EXPECT_EQ(reproducible(dir.json("out.json")).dump(), reproducible(dir.json("full.json")).dump());
}

TEST_F(Refusal, ResumeWithAConfigFile) {
  dir.write("c.json", "{}");
  expect_refused(lines, "--config c.json", "cannot be combined with --config");
}

TEST_F(Refusal, AnUnwritableCheckpointIsRefusedBeforeAnyWork) {
  const auto r = dir.run(
      "--controller state-feedback --iterations 2 --checkpoint no/such/ck.json "
      "--report r.json --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot write checkpoint 'no/such/ck.json'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "r.json"));
}

}  // namespace
}  // namespace tuner
