// tuner simulate: the command line translated into a request store for the engine's episode.
#include <iostream>

#include "cli_binding.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "engine.hpp"

namespace tuner::app {

int run_simulate(std::vector<std::string> args) {
  CLI::App app{"Simulate one closed-loop episode of a controller with given gains.",
               "tuner simulate"};
  app.footer(
      "Examples:\n"
      "  tuner simulate                                  # LQR on the 1 m step, defaults\n"
      "  tuner simulate --controller state-feedback --gains=-10,-20,-90,-15 --scenario sine\n"
      "  tuner simulate --controller ismc --scenario disturbance --trajectory d.csv\n"
      "  tuner simulate --from-report tuner-report.json --scenario sine\n"
      "Gains follow the controller's parameter order (tuner plugins lists it); without --gains\n"
      "the controller's defaults are used. Negative values need no '=': --gains -1,2.\n"
      "The CSV's row k holds t_k = k*dt, the state at t_k and the voltage applied from t_k to\n"
      "t_(k+1); the last row is t = duration.");
  const CliBinding binding(app, simulate_options());
  if (!parse_command_line(app, std::move(args))) return 0;
  return simulate(binding.given(), nullptr, &std::cout, &std::cerr);
}

}  // namespace tuner::app
