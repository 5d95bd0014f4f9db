#pragma once
// One table per options struct: each option's name, member, range, unit and text, written once.
// Its ParameterList (what `tuner plugins` shows and the engine checks --opt against), the struct
// from a value vector and the value vector from a struct are all read from it, so they cannot
// drift apart; the default is the member's initializer, read from a default-made struct.
//
//     struct XxxOptions {
//       double a = 0.5;
//       double b = 1;  // an integer 0..3
//       static const OptionTable<XxxOptions>& table();
//     };
//     const OptionTable<XxxOptions>& XxxOptions::table() {
//       static const OptionTable<XxxOptions> t{
//           {{"a", &XxxOptions::a, 0.0, 1.0, "", "what a is"},
//            {"b", &XxxOptions::b, 0.0, 3.0, "", "what b is", OptionKind::integer}}};
//       return t;
//     }
//
// The optimizers' options use it (swarm::build_options); any struct of double members can:
// - a plant's physical parameters (twsb: {"M", &TwsbParameters::M, 1e-9, 1e4, "kg", "..."}): the
//   factory's parameters() returns table().parameters() and create() builds the struct with
//   table().from_checked_values(values, "twsb"), the range being what the plant accepts;
// - a controller's weights or gains (lqr: q_x, q_theta, r): the range is then the default search
//   box, which --bounds may widen, so create() uses from_values() and checks only what the
//   controller itself needs (a positive weight), not the table's range.
// A rule between two members is an OptionOrder; a rule the table cannot say stays in the plugin.
#include <cstddef>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/parameter.hpp"

namespace tuner {

// The one message for a value outside its range, used by every range check in the engine:
// "<name> = <value> is outside its range [<lower>, <upper>] <unit>".
inline std::string out_of_range_message(const ParameterSpec& spec, double value) {
  return spec.name + " = " + format_number(value) + " is outside its range [" +
         format_number(spec.lower) + ", " + format_number(spec.upper) + "]" +
         (spec.unit.empty() ? "" : " " + spec.unit);
}

enum class OptionKind { real, integer };

template <class Options>
struct OptionField {
  const char* name;
  double Options::*member;
  double lower;
  double upper;
  const char* unit;  // "" for dimensionless
  const char* text;  // one line
  OptionKind kind = OptionKind::real;
  ParameterScale scale = ParameterScale::linear;
};

// `low` must not exceed `high` (an inertia weight falling from w_max to w_min).
template <class Options>
struct OptionOrder {
  double Options::*low;
  double Options::*high;
};

template <class Options>
class OptionTable {
 public:
  explicit OptionTable(std::vector<OptionField<Options>> fields,
                       std::vector<OptionOrder<Options>> orders = {})
      : fields_(std::move(fields)), orders_(std::move(orders)) {}

  std::size_t size() const { return fields_.size(); }

  ParameterList parameters() const {
    if constexpr (std::is_empty_v<Options>) return {};  // a struct with no option at all
    const Options defaults{};
    ParameterList specs;
    specs.reserve(fields_.size());
    for (const OptionField<Options>& f : fields_)
      specs.push_back({f.name, defaults.*f.member, f.lower, f.upper, f.unit, f.text, f.scale});
    return specs;
  }

  // values in table order; their count must be size() (check_values says so otherwise).
  Options from_values(std::span<const double> values) const {
    Options options{};
    for (std::size_t i = 0; i < fields_.size() && i < values.size(); ++i)
      options.*fields_[i].member = values[i];
    return options;
  }

  std::vector<double> values(const Options& options) const {
    std::vector<double> out;
    out.reserve(fields_.size());
    for (const OptionField<Options>& f : fields_) out.push_back(options.*f.member);
    return out;
  }

  // True if every value is finite, in its range, whole where it must be, and every order holds;
  // otherwise false with `error` (if given) set to one line naming the option.
  bool is_valid(const Options& options, std::string* error = nullptr) const {
    const std::string why = problem(options);
    if (!why.empty() && error) *error = why;
    return why.empty();
  }

  // Throws UsageError "<where>: <what is wrong>" unless is_valid().
  void validate(const Options& options, const std::string& where) const {
    const std::string why = problem(options);
    if (!why.empty()) throw UsageError(where + ": " + why);
  }

  // The checked struct of a value vector: its count and finiteness (check_values), then
  // validate().
  Options from_checked_values(std::span<const double> values, const std::string& where) const {
    check_values(parameters(), values, where);
    Options options = from_values(values);
    validate(options, where);
    return options;
  }

 private:
  std::string problem(const Options& options) const {
    if constexpr (std::is_empty_v<Options>) return {};
    const Options defaults{};
    for (const OptionField<Options>& f : fields_) {
      const double v = options.*f.member;
      const ParameterSpec spec{f.name, defaults.*f.member, f.lower, f.upper, f.unit, f.text};
      if (!(v >= f.lower && v <= f.upper)) return out_of_range_message(spec, v);
      if (f.kind == OptionKind::integer && v != static_cast<double>(static_cast<long long>(v)))
        return std::string(f.name) + " = " + format_number(v) + " must be an integer";
    }
    for (const OptionOrder<Options>& o : orders_)
      if (options.*o.low > options.*o.high)
        return std::string(name_of(o.low)) + " must not exceed " + name_of(o.high) + " (" +
               format_number(options.*o.low) + " > " + format_number(options.*o.high) + ")";
    return {};
  }

  const char* name_of(double Options::*member) const {
    for (const OptionField<Options>& f : fields_)
      if (f.member == member) return f.name;
    return "?";
  }

  std::vector<OptionField<Options>> fields_;
  std::vector<OptionOrder<Options>> orders_;
};

}  // namespace tuner
