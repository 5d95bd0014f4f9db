#pragma once
// The lines a tune run ends with on a terminal: the summary on stdout (none with --quiet, whose
// warnings go to stderr) and the closing lines on stderr.
#include <ostream>

#include "tune_plan.hpp"
#include "tune_search.hpp"

namespace tuner::app {

// Prints the run's summary (`out`, `err`: null writes nowhere); returns the exit status: 0, 3
// for a run whose every episode failed or whose best gains --require-verified refuses, 130 for
// an interrupted one.
int print_summary(const TunePlan& plan, const TuneOutcome& outcome, std::ostream* out,
                  std::ostream* err);

}  // namespace tuner::app
