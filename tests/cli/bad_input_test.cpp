// Bad input: one line on stderr naming the value and its source, exit status 2, no file written.
#include <gtest/gtest.h>

#include "run_tuner.hpp"

namespace tuner {
namespace {

using testing::TunerFolder;

struct BadInput {
  const char* args;
  const char* expected;  // a piece of the one-line message
};

class BadTuneInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadTuneInput, IsRefusedWithOneLineExitTwoAndNoFile) {
  const TunerFolder dir;
  dir.write("malformed.json", "{\"iterations\": 3,");
  dir.write("typed.json", R"({"iterations": "many"})");
  dir.write("unknown.json", R"({"iteratons": 3})");
  dir.write("scenario-bad.json", R"({"reference": {"kind": "ramp"}, "duration": 5})");
  dir.write("scenario-key.json", R"({"reference": {"kind": "step", "amplitude": 1},
                                     "duration": 5, "colour": "red"})");
  dir.write("scenario-neg.json", R"({"reference": {"kind": "step", "amplitude": 1},
                                     "duration": -5})");
  dir.write("scenario-fall.json", R"({"reference": {"kind": "step", "amplitude": 1},
                                      "duration": 5, "theta_fall": 2})");
  dir.write("scenario-payload.json", R"({"reference": {"kind": "step", "amplitude": 1},
                                         "duration": 5, "plant": {"M": -3}})");
  dir.write("scenario-missing.json", R"({"reference": {"kind": "step", "amplitude": 1}})");
  const std::size_t files_before = dir.file_count();
  const BadInput& bad = GetParam();
  const auto r = dir.run(std::string(bad.args) + " --quiet");
  EXPECT_EQ(r.status, 2) << bad.args << "\n" << r.err;
  EXPECT_NE(r.err.find(bad.expected), std::string::npos) << bad.args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("tuner: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(dir.file_count(), files_before) << "a file was left behind by: " << bad.args;
}

INSTANTIATE_TEST_SUITE_P(
    Tune, BadTuneInput,
    ::testing::Values(
        BadInput{"--optimizer nope", "unknown optimizer 'nope' (installed: "},
        BadInput{"--controller nope", "unknown controller 'nope'"},
        BadInput{"--plant nope", "unknown plant 'nope'"},
        BadInput{"--scenario nope", "unknown scenario 'nope'"},
        BadInput{"--controller state-feedback --opt nope=1", "has no option 'nope'"},
        BadInput{"--controller state-feedback --optimizer mcs --opt pa=2", "pa = 2"},
        BadInput{"--controller state-feedback --opt w_max=nan", "--opt w_max=nan"},
        BadInput{"--controller state-feedback --population 1", "--population: 1 is outside"},
        BadInput{"--controller state-feedback --iterations 0", "--iterations: 0 is outside"},
        BadInput{"--controller state-feedback --iterations 2.5", "not a whole number"},
        BadInput{"--controller state-feedback --max-evaluations 0", "--max-evaluations"},
        BadInput{"--controller state-feedback --max-evaluations 10", "below one iteration"},
        BadInput{"--controller state-feedback --bounds k_x=5:1", "empty or inverted"},
        BadInput{"--controller state-feedback --bounds k_x=1:1", "empty or inverted"},
        BadInput{"--controller state-feedback --bounds k_x=1", "NAME=LO:HI"},
        BadInput{"--controller state-feedback --bounds k_q=1:2", "no parameter 'k_q'"},
        BadInput{"--controller state-feedback --bounds k_x=-inf:0", "not a finite number"},
        BadInput{"--controller state-feedback --fix k_q=1", "no parameter 'k_q'"},
        BadInput{"--controller state-feedback --threads -1", "--threads: '-1'"},
        BadInput{"--controller state-feedback --threads 0", "--threads: '0'"},
        BadInput{"--controller state-feedback --seed -4", "--seed: '-4'"},
        BadInput{"--controller state-feedback --time-limit 0", "--time-limit"},
        BadInput{"--controller state-feedback --cost ise+foo", "unknown metric 'foo'"},
        BadInput{"--controller state-feedback --aggregate median", "unknown aggregate"},
        BadInput{"--config missing.json", "config file 'missing.json' cannot be read"},
        BadInput{"--config malformed.json", "not valid JSON"},
        BadInput{"--config typed.json", "config file 'typed.json': iterations: 'many'"},
        BadInput{"--config unknown.json", "unknown key 'iteratons'"},
        BadInput{"--controller state-feedback --set M=-1", "--set M=-1: M = -1 is outside"},
        BadInput{"--controller state-feedback --set Mq=1", "unknown parameter 'Mq'"},
        BadInput{"--controller state-feedback --set M", "key=value"},
        BadInput{"--controller state-feedback --dt 0", "dt = 0"},
        BadInput{"--controller state-feedback --dt 5", "dt = 5 is too large"},
        BadInput{"--controller state-feedback --dt nan", "--dt: 'nan' is not a finite number"},
        BadInput{"--controller state-feedback --duration -1", "duration = -1"},
        BadInput{"--controller state-feedback --duration 1e308", "more than 1e8 steps"},
        BadInput{"--controller state-feedback --theta0 0.6", "theta0 = 0.6"},
        BadInput{"--controller state-feedback --report /nonexistent/dir/r.json",
                 "cannot write report '/nonexistent/dir/r.json'"},
        BadInput{"--controller state-feedback --report .", "is a directory"},
        BadInput{"--controller state-feedback --scenario scenario-bad.json",
                 "scenario-bad.json': reference: unknown kind 'ramp'"},
        BadInput{"--controller state-feedback --scenario scenario-key.json",
                 "unknown key 'colour'"},
        BadInput{"--controller state-feedback --scenario scenario-neg.json", "duration = -5"},
        BadInput{"--controller state-feedback --scenario scenario-fall.json", "theta_fall = 2"},
        BadInput{"--controller state-feedback --scenario scenario-payload.json",
                 "scenario-payload.json': plant: M = -3 is outside"},
        BadInput{"--controller state-feedback --scenario scenario-missing.json",
                 "missing field 'duration'"},
        BadInput{"--controller state-feedback --scenario step --scenario step", "given twice"},
        BadInput{"--plugin-dir /nonexistent", "'/nonexistent' is not a folder"},
        BadInput{"--frobnicate", "frobnicate"},
        BadInput{"frobnicate", "unknown command 'frobnicate'"}));

class BadSimulateInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadSimulateInput, IsRefusedWithOneLineExitTwoAndNoFile) {
  const TunerFolder dir;
  const BadInput& bad = GetParam();
  const auto r = dir.run(std::string("simulate ") + bad.args);
  EXPECT_EQ(r.status, 2) << bad.args << "\n" << r.err;
  EXPECT_NE(r.err.find(bad.expected), std::string::npos) << bad.args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(dir.file_count(), 0u) << "a file was left behind by: " << bad.args;
}

INSTANTIATE_TEST_SUITE_P(
    Simulate, BadSimulateInput,
    ::testing::Values(
        BadInput{"--controller state-feedback --gains=1,2", "expected 4 values"},
        BadInput{"--controller state-feedback --gains=1,2,x,4", "'x' is not a number"},
        BadInput{"--controller state-feedback --gains=1,2,1e999,4", "not a finite number"},
        BadInput{"--controller nope", "unknown controller 'nope'"},
        BadInput{"--scenario nope", "unknown scenario 'nope'"},
        BadInput{"--set M=-1", "M = -1 is outside its range"},
        BadInput{"--set Vmax=-1", "Vmax = -1 is outside its range"},
        BadInput{"--dt -0.001", "dt = -0.001"},
        BadInput{"--duration 0", "duration = 0"},
        BadInput{"--trajectory /nonexistent/t.csv", "cannot write trajectory"},
        BadInput{"--summary /nonexistent/s.json", "cannot write summary"}));

}  // namespace
}  // namespace tuner
