#pragma once
// The constant factors of twsb's equations (twsb_equations.hpp), made once per plant so that a
// derivative has one division (TwsbPlant's constructor, in its names).
namespace tuner::twsb {

struct TwsbCoefficients {
  double back_emf_rate = 0.0;                  // Ke/r (V s/m)
  double wheel_force_gain = 0.0;               // torque_gain/r (N/V)
  double torque_gain = 0.0;                    // 2 Km/R (N m/V)
  double m_lg = 0.0;                           // m Lg (kg m)
  double gravity_torque = 0.0;                 // m g Lg (N m)
  double a11 = 0.0, a22 = 0.0, a11_a22 = 0.0;  // the mass matrix's diagonal and its product
  double Z = 0.0;                              // height of the disturbance force above the axle (m)
};

}  // namespace tuner::twsb
