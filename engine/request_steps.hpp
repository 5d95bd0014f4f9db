#pragma once
// A typed request (tune_request.hpp, simulate_request.hpp) resolved from its store in steps, each
// some options into the request. A step throws UsageError for the first problem of its options
// and reads nothing another step writes, so that the list of every problem can go on after a
// step that failed; resolving stops at the first, which is therefore the list's first line.
#include <span>
#include <string>
#include <vector>

#include "request_values.hpp"
#include "tuner/error.hpp"

namespace tuner::app {

template <class Request>
using RequestStep = void (*)(const RequestValues& given, Request& request);

// Every step's problem, in step order; empty when the store resolves.
template <class Request>
std::vector<std::string> step_problems(const RequestValues& given,
                                       std::span<const RequestStep<Request>> steps) {
  std::vector<std::string> problems;
  Request request;
  for (const RequestStep<Request> step : steps) {
    try {
      step(given, request);
    } catch (const UsageError& e) {
      problems.emplace_back(e.what());
    }
  }
  return problems;
}

// How many problems a refused request names: the first (the command's one line) or every one,
// one per line (a Python caller fixes all of its keywords at once).
enum class Problems { first, every };

// The request; throws the first step's problem, or every one (UsageError).
template <class Request>
Request resolve_steps(const RequestValues& given, std::span<const RequestStep<Request>> steps,
                      Problems problems = Problems::first) {
  if (problems == Problems::every)
    if (const std::vector<std::string> listed = step_problems(given, steps); listed.size() > 1) {
      std::string lines = listed.front();
      for (std::size_t i = 1; i < listed.size(); ++i) lines += "\n" + listed[i];
      throw UsageError(lines);
    }
  Request request;
  for (const RequestStep<Request> step : steps) step(given, request);
  return request;
}

}  // namespace tuner::app
