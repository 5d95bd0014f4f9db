#pragma once
// Iteration schedules. Iteration t runs 1..T; the paper's progress is sp = t / T (Eq. 42).
#include <cstddef>

#include "tuner/swarm/export.hpp"

namespace tuner::swarm {

// sp = t / T (Eq. 42).
TUNER_SWARM_EXPORT double progress(std::size_t t, std::size_t total);

// exp(-sp^2): the factor shared by Eqs. 43-45 and MCS's inertia.
TUNER_SWARM_EXPORT double exp_decay(double sp);

// w(t) = (w_max - w_min) exp(-sp^2) + w_min (Eq. 43): w_max at sp = 0, 0.368 of the way at sp = 1.
TUNER_SWARM_EXPORT double exponential_inertia(double w_max, double w_min, double sp);

// Shi & Eberhart's linearly falling inertia: w_max at sp = 0, w_min at sp = 1.
TUNER_SWARM_EXPORT double linear_inertia(double w_max, double w_min, double sp);

// c1 = c2 = 2 - exp(-sp^2) (Eq. 44).
TUNER_SWARM_EXPORT double mpso_acceleration(double sp);

// r1 = r2 = exp(-sp^2) (Eq. 45).
TUNER_SWARM_EXPORT double mpso_attraction(double sp);

}  // namespace tuner::swarm
