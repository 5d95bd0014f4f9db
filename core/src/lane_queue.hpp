#pragma once
// What evaluate_slice hands the lane runner (lane_evaluation.cpp): one scenario's candidates of a
// slice in the order the lanes take them, through a counter the threads running that scenario
// share, so that a lane whose episode ended takes the next candidate whichever thread it is on.
#include <atomic>
#include <cstddef>
#include <span>

#include "tuner/episode.hpp"
#include "tuner/evaluator.hpp"

namespace tuner::detail {

// The episodes of candidates order[next...] (rows of `candidates`, in [begin, begin +
// out.size() / cases)) in scenario case `scenario`, taken one at a time from the shared counter
// `next` until none is left, each written to out[(row - begin) * cases + scenario]; on the lanes
// with refill when problem.lanes and both plugins offer them, else one evaluate_episode each.
// Returns the lane steps paid (BatchResult::lane_steps; an episode's steps without lanes).
std::size_t evaluate_queue(const EvaluationProblem& problem, const Batch& candidates,
                           std::size_t begin, std::span<const std::size_t> order,
                           std::atomic<std::size_t>& next, std::size_t scenario,
                           std::span<EpisodeResult> out);

}  // namespace tuner::detail
