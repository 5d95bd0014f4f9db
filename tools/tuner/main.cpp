// The tuner command: dispatch to a sub-command; map errors to exit statuses.
//   0 success, 2 bad input (usage), 3 run-time failure, 130/143 interrupted by SIGINT/SIGTERM.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <ctime>
#include <iostream>

#include "commands.hpp"
#include "live_temporaries.hpp"
#include "mpi_run.hpp"
#include "tuner/error.hpp"

namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
timespec g_first_signal{};

double seconds_since(const timespec& then) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  return static_cast<double>(now.tv_sec - then.tv_sec) +
         1e-9 * static_cast<double>(now.tv_nsec - then.tv_nsec);
}

extern "C" void on_signal(int signal) {
  if (g_signal != 0) {
    // The same signal again within a second is the same request delivered twice: at a time
    // limit Slurm's step daemon and srun each send SIGTERM, some 0.1 s apart. Any other second
    // signal stops at once, touching nothing but its temporaries.
    if (signal == g_signal && seconds_since(g_first_signal) < 1.0) return;
    tuner::app::unlink_live_temporaries();
    _exit(128 + signal);
  }
  clock_gettime(CLOCK_MONOTONIC, &g_first_signal);
  g_signal = signal;
  g_stop.store(true);
}

// The command's exit status; its error, if any, printed as one line.
int run_command(std::vector<std::string> args) {
  std::string command = "tune";
  if (!args.empty() && (args[0] == "tune" || args[0] == "simulate" || args[0] == "plugins" ||
                        args[0] == "campaign")) {
    command = args[0];
    args.erase(args.begin());
  } else if (!args.empty() && !args[0].starts_with("-")) {
    std::cerr << "tuner: unknown command '" << args[0]
              << "' (commands: tune, simulate, plugins, campaign; see tuner --help)\n";
    return 2;
  }
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  try {
    if (command == "simulate") return tuner::app::run_simulate(args);
    if (command == "plugins") return tuner::app::run_plugins(args);
    const int status = command == "campaign" ? tuner::app::run_campaign(args, &g_stop)
                                             : tuner::app::run_tune(args, &g_stop);
    return status == 130 && g_signal == SIGTERM ? 143 : status;
  } catch (const tuner::UsageError& e) {
    std::cerr << "tuner: " << e.what() << '\n';
    return 2;
  } catch (const tuner::RunError& e) {
    std::cerr << "tuner: " << e.what() << '\n';
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "tuner: " << e.what() << '\n';
    return 3;
  }
}

}  // namespace

int main(int argc, char** argv) {
  return tuner::app::end_launched_job(run_command({argv + 1, argv + argc}));
}
