#pragma once
// Local stability and stability margins of a closed loop: the plant's linearization at its
// operating point (linear_model.hpp) closed with a controller's (controller_linearization.hpp).
// The loop is broken at the plant input: L(s) = -K(s) P(s), with P(s) = (sI - A)^-1 B from the
// input to the state and K(s) = Cc (sI - Ac)^-1 Bc + Dc from the state to the input, so that the
// closed loop is stable when 1 + L has no zero in the closed right half-plane (for
// u = u0 - K (s - s_ref), L(s) = K (sI - A)^-1 B, the classical LQR loop).
//
// This header exposes Eigen (through linear_model.hpp): a target that includes it links Eigen.
#include <Eigen/Core>
#include <complex>
#include <string_view>

#include "tuner/control_export.hpp"
#include "tuner/controller_linearization.hpp"
#include "tuner/linear_model.hpp"

namespace tuner {

// The closed loop and its broken-loop form, each of size n + m.
struct LinearLoop {
  Eigen::MatrixXd A;     // the open loop's state matrix [[A, 0], [Bc, Ac]]
  Eigen::VectorXd B;     // its input [B; 0] (the plant input, where the loop is broken)
  Eigen::RowVectorXd C;  // L's output -[Dc, Cc]: L(s) = C (sI - A)^-1 B
  Eigen::MatrixXd closed() const { return A - B * C; }  // [[A + B Dc, B Cc], [Bc, Ac]]
};

// Throws UsageError naming `who` when the controller's matrices do not fit the plant's size.
TUNER_CONTROL_EXPORT LinearLoop close_loop(const LinearModel& plant,
                                           const ControllerLinearization& controller,
                                           std::string_view who);

// L(j omega).
TUNER_CONTROL_EXPORT std::complex<double> loop_response(const LinearLoop& loop, double omega);

// What the report calls them (docs/controllers.md, "Stability margins").
struct StabilityMargins {
  double spectral_abscissa = 0.0;  // 1/s: the largest real part of the closed loop's eigenvalues
  // The loop gain may be multiplied by any k with 10^(lower/20) < k < 10^(upper/20) and the loop
  // stays stable: upper >= 0 (+inf when no gain increase destabilizes), lower <= 0 (-inf when
  // no decrease down to 0 does).
  double gain_margin_upper_db = 0.0;
  double gain_margin_lower_db = 0.0;
  double phase_margin_deg = 0.0;  // the smallest phase lag or lead at |L| = 1 (+inf: no crossing)
  // The symmetric (balanced) disk margin alpha = 1 / max over omega of |S - 1/2|, with
  // S = 1 / (1 + L): the loop stays stable for every simultaneous gain and phase change in the
  // disk of gains (2 - alpha) / (2 + alpha) to (2 + alpha) / (2 - alpha).
  double disk_margin = 0.0;
  bool stable() const { return spectral_abscissa < 0.0; }
};

// Every margin of a closed loop. An unstable closed loop (spectral abscissa >= 0) needs no
// perturbation to be unstable: its margins are 0 (0 dB both ways, 0 degrees, disk 0). The
// frequency searches run over a logarithmic grid spanning the loop's eigenvalue magnitudes
// (four decades beyond each end, 400 points per decade), each crossing or peak refined by
// bisection or golden-section search to a relative 1e-12 in omega.
TUNER_CONTROL_EXPORT StabilityMargins stability_margins(const LinearLoop& loop);

}  // namespace tuner
