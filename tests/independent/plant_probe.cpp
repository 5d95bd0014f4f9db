// plant_probe PLANT [NAME=VALUE...]: the derivative of a bundled plant, for the independent
// Python models (independent_plants.py). Reads lines `u disturbance s0 s1 ...` from stdin and
// prints ds/dt for each, every number with 17 significant digits. The plant is built by its
// plugin's factory from the defaults with the given overrides, as the engine builds it.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cartpole.hpp"
#include "dc_motor.hpp"
#include "double_cartpole.hpp"

namespace {

std::unique_ptr<tuner::PlantFactory> factory(const std::string& name) {
  if (name == "cartpole") return std::make_unique<tuner::cartpole::CartpoleFactory>();
  if (name == "dc-motor") return std::make_unique<tuner::dc_motor::DcMotorFactory>();
  if (name == "double-cartpole")
    return std::make_unique<tuner::double_cartpole::DoubleCartpoleFactory>();
  return nullptr;
}

int run(int argc, char** argv) {
  if (argc < 2) throw std::runtime_error("usage: plant_probe PLANT [NAME=VALUE...]");
  const auto f = factory(argv[1]);
  if (!f) throw std::runtime_error(std::string("unknown plant '") + argv[1] + "'");
  const tuner::ParameterList params = f->parameters();
  std::vector<double> values = tuner::default_values(params);
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    const auto index = tuner::find_parameter(params, arg.substr(0, eq));
    if (eq == std::string::npos || !index) throw std::runtime_error("bad override '" + arg + "'");
    values[*index] = std::stod(arg.substr(eq + 1));
  }
  const auto plant = f->create(values);
  const std::size_t n = f->shape().states.size();
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    tuner::PlantInput input;
    tuner::State s(n);
    in >> input.u >> input.disturbance;
    for (double& v : s) in >> v;
    if (!in) throw std::runtime_error("bad line '" + line + "'");
    const tuner::State ds = plant->derivative(s, input);
    for (std::size_t i = 0; i < n; ++i) std::printf("%.17g%c", ds[i], i + 1 < n ? ' ' : '\n');
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plant_probe: %s\n", e.what());
    return 2;
  }
}
