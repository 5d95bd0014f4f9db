#pragma once
// The command line's side of an option table: declares each row as a CLI11 option (the --help
// text) and, once CLI11 has parsed, hands over the values given as a request store.
#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

#include "request_values.hpp"

namespace tuner::app {

class CliBinding {
 public:
  // Declares every option of `options` on `app`, in the table's order.
  CliBinding(CLI::App& app, OptionList options);
  CliBinding(const CliBinding&) = delete;
  CliBinding& operator=(const CliBinding&) = delete;

  // After CLI11 has parsed: the values the command line gave, each named by its option
  // ("--seed", "--set M=10").
  RequestValues given() const;

 private:
  struct Slot {
    ValueKind kind = ValueKind::scalar;
    std::string value;
    std::vector<std::string> values;
    bool flag = false;
    CLI::Option* option = nullptr;
  };
  OptionList options_;
  std::map<std::string, Slot> slots_;  // CLI11 writes into these: their addresses must not move
};

}  // namespace tuner::app
