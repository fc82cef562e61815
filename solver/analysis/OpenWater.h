#pragma once
// Propeller open-water coefficients (reference eqs. 26-27) and non-dimensional hull forces
// of a captive (oblique towing) test (eq. 28):
//   J = U / (n D),  K_T = T / (rho n^2 D^4),  K_Q = Q / (rho n^2 D^5),
//   eta_0 = J K_T / (2 pi K_Q),
//   X' = X / (1/2 rho L_pp T_d U^2),  Y' = Y / (1/2 rho L_pp T_d U^2),
//   N' = N / (1/2 rho L_pp^2 T_d U^2).
// SI units: n in revolutions per second, D, L_pp and the draught T_d in metres.
// Every function throws std::invalid_argument for a non-positive density, rate, diameter,
// length, draught or speed (where it divides by it).

#include "solver/core/Types.h"

namespace keelson {

Scalar advanceRatio(Scalar advanceSpeed, Scalar revolutionsPerSecond, Scalar diameter);
Scalar thrustCoefficient(Scalar thrust, Scalar density, Scalar revolutionsPerSecond,
                         Scalar diameter);
Scalar torqueCoefficient(Scalar torque, Scalar density, Scalar revolutionsPerSecond,
                         Scalar diameter);
// Inverses of K_T and K_Q: T = rho n^2 D^4 K_T, Q = rho n^2 D^5 K_Q.
Scalar thrustFromCoefficient(Scalar kt, Scalar density, Scalar revolutionsPerSecond,
                             Scalar diameter);
Scalar torqueFromCoefficient(Scalar kq, Scalar density, Scalar revolutionsPerSecond,
                             Scalar diameter);
// eta_0 = J K_T / (2 pi K_Q); K_Q must be non-zero.
Scalar openWaterEfficiency(Scalar advanceRatio, Scalar kt, Scalar kq);

struct HullForceCoefficients {
    Scalar surge = 0;  // X'
    Scalar sway = 0;   // Y'
    Scalar yaw = 0;    // N'
};

// Eq. (28) from the surge and sway forces X, Y [N] and the yaw moment N [N m].
HullForceCoefficients hullForceCoefficients(Scalar surgeForce, Scalar swayForce,
                                            Scalar yawMoment, Scalar density,
                                            Scalar lengthBetweenPerpendiculars, Scalar draught,
                                            Scalar speed);

}  // namespace keelson
