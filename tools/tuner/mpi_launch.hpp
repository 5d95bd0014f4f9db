#pragma once
// Whether a tune command line starts an MPI job, decided from its text before it is parsed, on
// every rank alike (so that only rank 0 prints help or reports bad input).
#include <string>
#include <vector>

namespace tuner::app {

// True when args ask for the MPI evaluator: --evaluator mpi (or --evaluator=mpi), or else the
// "evaluator" key of the --config file (the command line wins, as for every key). Decided
// before the run reads its options, on every rank, so that only rank 0 reports bad input.
bool wants_mpi(const std::vector<std::string>& args);

}  // namespace tuner::app
