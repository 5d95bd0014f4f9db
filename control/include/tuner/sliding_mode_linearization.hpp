#pragma once
// The integral sliding-mode law (sliding_mode.hpp) linearized at the plant's operating point,
// inside its boundary layer (|s_q| < phi, where sat(s_q / phi) = s_q / phi): the form the engine
// closes the loop with for the stability margins (controller_linearization.hpp).
//
// Inside the layer Va = sum_q equivalent_q(s) + c_q (s0_q(s) + z_q), c_q = w k_q / (b_q phi) with
// b_q at the operating point (s_q = 0 there, so b's slope does not enter), w the weight on the
// switching term (1 for ISMC; MISMC's Adaline with its weights frozen at their initial [1, 0]).
// The two integral terms reach Va only through one combination, zeta = sum_q c_q z_q, so the
// linearization has order 1 with that one state (the other combination is a neutral mode that
// neither moves Va nor is moved by it, left out), or order 0 when no loop switches (every c_q 0):
//     d zeta/dt = sum_q c_q z_q_dot(s),    dVa = zeta + sum_q d(equivalent_q + c_q s0_q)/ds ds.
#include "tuner/control_export.hpp"
#include "tuner/controller_linearization.hpp"
#include "tuner/plant.hpp"
#include "tuner/sliding_mode.hpp"

namespace tuner {

// The slopes in the state are central differences (step 1e-6 max(1, |s_i|)) of the law itself.
// Throws RunError if a loop's b_q at the operating point is ~0 (as the law would).
TUNER_CONTROL_EXPORT ControllerLinearization sliding_mode_linearization(
    const IntegralSlidingModeOptions& options, const Plant& model, double switching_weight = 1.0);

}  // namespace tuner
