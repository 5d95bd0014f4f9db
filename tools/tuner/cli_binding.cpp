#include "cli_binding.hpp"

namespace tuner::app {

namespace {

// What an option's value is, as --help shows it ("--seed INT=1"); TEXT for the others.
std::string value_type(const std::string& option) {
  static const std::map<std::string, std::string> types{{"iterations", "INT"},
                                                        {"population", "INT"},
                                                        {"max-evaluations", "INT"},
                                                        {"seed", "INT"},
                                                        {"threads", "INT"},
                                                        {"target-cost", "NUMBER"},
                                                        {"time-limit", "SECONDS"},
                                                        {"duration", "SECONDS"},
                                                        {"dt", "SECONDS"},
                                                        {"theta0", "RAD"},
                                                        {"report", "FILE"},
                                                        {"config", "FILE"},
                                                        {"checkpoint", "FILE"},
                                                        {"resume", "FILE"},
                                                        {"trajectory", "FILE"},
                                                        {"summary", "FILE"},
                                                        {"plugin-dir", "DIR"},
                                                        {"set", "KEY=VALUE"},
                                                        {"opt", "KEY=VALUE"},
                                                        {"fix", "NAME=VALUE"},
                                                        {"bounds", "NAME=LO:HI"},
                                                        {"cost", "EXPR"},
                                                        {"aggregate", "mean|max|cvar:F"},
                                                        {"scenario", "NAME|FILE"},
                                                        {"gains", "V1,V2,..."},
                                                        {"plant", "NAME"},
                                                        {"controller", "NAME"},
                                                        {"optimizer", "NAME"},
                                                        {"samples", "N|all"},
                                                        {"from-report", "FILE"},
                                                        {"vary", "NAME=LO:HI"},
                                                        {"vary-samples", "N"}};
  const auto it = types.find(option);
  return it == types.end() ? "TEXT" : it->second;
}

// A help text that starts with the type --help shows anyway ("FILE: the run's state") without it.
std::string without_type(const std::string& help, const std::string& option) {
  const std::string prefix = value_type(option) + ": ";
  return help.starts_with(prefix) ? help.substr(prefix.size()) : help;
}

}  // namespace

CliBinding::CliBinding(CLI::App& app, OptionList options) : options_(std::move(options)) {
  for (const RequestOption& o : options_) {
    Slot& slot = slots_[o.name];
    slot.kind = o.kind;
    const std::string flag = "--" + o.name;
    switch (o.kind) {
      case ValueKind::scalar:
        // The default is shown by --help, not used by CLI11: an option not given has no value
        // here, so a config file's value is not overridden by it.
        slot.option = app.add_option(flag, slot.value, without_type(o.help, o.name))
                          ->type_name(value_type(o.name));
        if (!o.default_text.empty()) slot.option->default_str(o.default_text);
        break;
      case ValueKind::list:
        slot.option =
            app.add_option(flag, slot.values, without_type(o.help, o.name) + " (repeatable)")
                ->type_name(value_type(o.name))
                ->expected(1)
                ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
        break;
      case ValueKind::flag:
        slot.option = app.add_flag(flag, slot.flag, o.help);
        break;
    }
  }
}

RequestValues CliBinding::given() const {
  RequestValues values(options_);
  for (const auto& [name, slot] : slots_) {
    if (slot.option->count() == 0) continue;
    switch (slot.kind) {
      case ValueKind::flag:
        values.set_flag(name, slot.flag);
        break;
      case ValueKind::list: {
        std::vector<Given> items;
        for (const auto& v : slot.values) items.push_back({v, "--" + name + " " + v});
        values.set_list(name, std::move(items));
        break;
      }
      case ValueKind::scalar:
        values.set_scalar(name, {slot.value, "--" + name});
        break;
    }
  }
  return values;
}

}  // namespace tuner::app
