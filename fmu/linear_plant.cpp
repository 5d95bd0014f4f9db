#include "linear_plant.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "shape_card.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::fmu {

namespace {

struct LinearSystem {
  std::size_t n = 0;
  std::vector<double> a, b;  // row major n x n; n (the first input's column)
  std::optional<double> dt;  // discrete-time step (s)
  PlantShape shape;
  ParameterList parameters;  // the card's (shape_card.hpp)
  std::string where;
};

// j[key] as rows x cols finite numbers, row major; UsageError naming the key otherwise.
std::vector<double> read_matrix(const nlohmann::json& j, const char* key, std::size_t rows,
                                std::optional<std::size_t> cols, const std::string& where,
                                std::size_t* cols_found = nullptr) {
  const auto it = j.find(key);
  if (it == j.end()) throw UsageError(where + ": " + key + " is missing");
  const auto bad = [&](const std::string& why) {
    return UsageError(where + ": " + key + " " + why);
  };
  if (!it->is_array() || it->size() != rows)
    throw bad("must have " + std::to_string(rows) + " rows (it has " +
              (it->is_array() ? std::to_string(it->size()) : std::string("none")) + ")");
  std::vector<double> out;
  std::optional<std::size_t> width = cols;
  for (std::size_t r = 0; r < rows; ++r) {
    const nlohmann::json& row = (*it)[r];
    if (!row.is_array()) throw bad("row " + std::to_string(r) + " is not a list of numbers");
    if (!width) width = row.size();
    if (row.size() != *width)
      throw bad("row " + std::to_string(r) + " has " + std::to_string(row.size()) +
                " columns, expected " + std::to_string(*width));
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (!row[c].is_number() || !std::isfinite(row[c].get<double>()))
        throw bad("[" + std::to_string(r) + "][" + std::to_string(c) + "] = " + row[c].dump() +
                  " is not a finite number");
      out.push_back(row[c].get<double>());
    }
  }
  if (cols_found) *cols_found = width.value_or(0);
  return out;
}

// Names (and units) of a list of quantities: ["x", ...] or [{"name": "x", "unit": "m"}, ...];
// q0, q1, ... when the key is absent.
std::vector<Quantity> read_names(const nlohmann::json& j, const char* key, std::size_t count,
                                 const char* prefix, const std::string& where) {
  std::vector<Quantity> out;
  const auto it = j.find(key);
  if (it == j.end()) {
    for (std::size_t i = 0; i < count; ++i) out.push_back({prefix + std::to_string(i), "", ""});
    return out;
  }
  if (!it->is_array() || it->size() != count)
    throw UsageError(where + ": " + key + " must list " + std::to_string(count) + " names");
  for (const auto& q : *it) {
    if (q.is_string()) {
      out.push_back({q.get<std::string>(), "", ""});
    } else if (q.is_object() && q.contains("name") && q["name"].is_string()) {
      out.push_back(
          {q["name"].get<std::string>(), q.value("unit", ""), q.value("description", "")});
    } else {
      throw UsageError(where + ": " + key +
                       " has an entry that is neither a name nor {\"name\": ...}");
    }
  }
  return out;
}

LinearSystem read_linear_system(const std::filesystem::path& file) {
  LinearSystem m;
  m.where = "linear model '" + file.string() + "'";
  const nlohmann::json j = read_json_file(file, "linear model");
  refuse_unknown_keys(j,
                      {"A", "B", "C", "D", "dt", "states", "inputs", "outputs", "input_limit",
                       "terminal_windows", "operating_point", "step", "default_step", "description"},
                      m.where);
  const auto a = j.find("A");
  if (a == j.end() || !a->is_array() || a->empty())
    throw UsageError(m.where + ": A is missing or has no rows");
  m.n = a->size();
  if (m.n > kMaxStateDim)
    throw UsageError(m.where + ": A has " + std::to_string(m.n) + " states, more than " +
                     std::to_string(kMaxStateDim));
  m.a = read_matrix(j, "A", m.n, m.n, m.where);
  std::size_t inputs = 0;
  const std::vector<double> b = read_matrix(j, "B", m.n, std::nullopt, m.where, &inputs);
  if (inputs == 0) throw UsageError(m.where + ": B has no columns: the model has no input");
  if (inputs > 1)
    throw UsageError(m.where + ": B has " + std::to_string(inputs) +
                     " columns; the engine drives one input");
  m.b = b;
  std::size_t outputs = 0;
  std::vector<double> c;
  if (j.contains("C")) {
    const auto& rows = j["C"];
    if (!rows.is_array() || rows.empty()) throw UsageError(m.where + ": C has no rows");
    outputs = rows.size();
    c = read_matrix(j, "C", outputs, m.n, m.where);
  }
  if (j.contains("D")) {
    const std::vector<double> d =
        read_matrix(j, "D", std::max<std::size_t>(outputs, 1), 1, m.where);
    if (std::any_of(d.begin(), d.end(), [](double v) { return v != 0.0; }))
      throw UsageError(m.where +
                       ": D is not zero; the engine tracks a state, so the tracked "
                       "output cannot feed the input through");
  }
  if (j.contains("dt")) {
    m.dt = finite_number(j, "dt", m.where);
    if (!(*m.dt > 0.0))
      throw UsageError(m.where + ": dt = " + format_number(*m.dt) + " must be positive");
  }
  std::vector<Quantity> states = read_names(j, "states", m.n, "x", m.where);
  const std::vector<Quantity> input = read_names(j, "inputs", 1, "u", m.where);
  // The tracked output: C's first row, which must pick one state (a unit row).
  std::size_t tracked = 0;
  if (outputs > 0) {
    std::size_t ones = 0;
    for (std::size_t i = 0; i < m.n; ++i) {
      if (c[i] == 1.0) {
        tracked = i;
        ++ones;
      } else if (c[i] != 0.0) {
        ones = 2;
      }
    }
    if (ones != 1)
      throw UsageError(m.where +
                       ": C's first row (the tracked output) is not a single state "
                       "(one 1, the rest 0)");
  }
  MappedShape mapped = map_card_to_shape(std::move(states), input.front(), tracked,
                                         read_shape_card(j, m.where), m.where);
  m.shape = std::move(mapped.shape);
  m.parameters = std::move(mapped.parameters);
  return m;
}

class LinearPlant final : public Plant {
 public:
  LinearPlant(std::shared_ptr<const LinearSystem> m, double input_limit)
      : m_(std::move(m)), input_limit_(input_limit) {}
  const PlantShape& shape() const override { return m_->shape; }
  State derivative(const State& s, const PlantInput& in) const override {
    if (m_->dt)
      throw UsageError(m_->where + ": is a discrete-time model (dt = " + format_number(*m_->dt) +
                       " s), which has no derivative");
    return apply(s, in.u);
  }
  State step(const State& s, const PlantInput& in, double dt) const override {
    if (!m_->dt) return Plant::step(s, in, dt);
    if (std::abs(dt - *m_->dt) > 1e-12 * *m_->dt)
      throw UsageError(m_->where + ": is a discrete-time model with dt = " +
                       format_number(*m_->dt) + " s; run it with --dt " + format_number(*m_->dt));
    return apply(s, in.u);
  }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double commanded) const override {
    return input_limit_ > 0.0 ? std::clamp(commanded, -input_limit_, input_limit_) : commanded;
  }
  bool linearization(const State&, double, std::span<double> A,
                     std::span<double> B) const override {
    if (m_->dt) return false;  // derivative() says why
    std::copy(m_->a.begin(), m_->a.end(), A.begin());
    std::copy(m_->b.begin(), m_->b.end(), B.begin());
    return true;
  }

 private:
  // A s + B u.
  State apply(const State& s, double u) const {
    const std::size_t n = m_->n;
    State out(n);
    for (std::size_t i = 0; i < n; ++i) {
      double v = m_->b[i] * u;
      for (std::size_t k = 0; k < n; ++k) v += m_->a[i * n + k] * s[k];
      out[i] = v;
    }
    return out;
  }
  std::shared_ptr<const LinearSystem> m_;
  double input_limit_;
};

class LinearFactory final : public PlantFactory {
 public:
  explicit LinearFactory(std::shared_ptr<const LinearSystem> m) : m_(std::move(m)) {}
  ParameterList parameters() const override { return m_->parameters; }
  PlantShape shape() const override { return m_->shape; }
  std::unique_ptr<Plant> create(std::span<const double> values) const override {
    check_values(m_->parameters, values, m_->where);
    return std::make_unique<LinearPlant>(m_, values[0]);  // input_limit, the card's first
  }

 private:
  std::shared_ptr<const LinearSystem> m_;
};

}  // namespace

std::shared_ptr<const PlantFactory> linear_plant_factory(const std::filesystem::path& file) {
  return std::make_shared<LinearFactory>(
      std::make_shared<const LinearSystem>(read_linear_system(file)));
}

}  // namespace tuner::fmu
