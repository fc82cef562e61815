#include "solver/analysis/OpenWater.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace keelson {

namespace {

void requirePositive(Scalar value, const char* name, const char* where)
{
    if (!std::isfinite(value) || !(value > 0)) {
        std::ostringstream s;
        s << where << ": " << name << " must be positive and finite, got " << value;
        throw std::invalid_argument(s.str());
    }
}

void requirePropeller(Scalar density, Scalar n, Scalar diameter, const char* where)
{
    requirePositive(density, "the density", where);
    requirePositive(n, "the rate of revolution n [1/s]", where);
    requirePositive(diameter, "the diameter D", where);
}

}  // namespace

Scalar advanceRatio(Scalar advanceSpeed, Scalar revolutionsPerSecond, Scalar diameter)
{
    requirePositive(revolutionsPerSecond, "the rate of revolution n [1/s]", "advanceRatio");
    requirePositive(diameter, "the diameter D", "advanceRatio");
    return advanceSpeed / (revolutionsPerSecond * diameter);  // eq. (26)
}

Scalar thrustCoefficient(Scalar thrust, Scalar density, Scalar n, Scalar diameter)
{
    requirePropeller(density, n, diameter, "thrustCoefficient");
    return thrust / (density * n * n * std::pow(diameter, 4));  // eq. (27)
}

Scalar torqueCoefficient(Scalar torque, Scalar density, Scalar n, Scalar diameter)
{
    requirePropeller(density, n, diameter, "torqueCoefficient");
    return torque / (density * n * n * std::pow(diameter, 5));  // eq. (27)
}

Scalar thrustFromCoefficient(Scalar kt, Scalar density, Scalar n, Scalar diameter)
{
    requirePropeller(density, n, diameter, "thrustFromCoefficient");
    return kt * density * n * n * std::pow(diameter, 4);
}

Scalar torqueFromCoefficient(Scalar kq, Scalar density, Scalar n, Scalar diameter)
{
    requirePropeller(density, n, diameter, "torqueFromCoefficient");
    return kq * density * n * n * std::pow(diameter, 5);
}

Scalar openWaterEfficiency(Scalar j, Scalar kt, Scalar kq)
{
    if (kq == 0 || !std::isfinite(kq)) {
        std::ostringstream s;
        s << "openWaterEfficiency: K_Q must be non-zero and finite, got " << kq;
        throw std::invalid_argument(s.str());
    }
    return j * kt / (2.0 * std::numbers::pi * kq);
}

HullForceCoefficients hullForceCoefficients(Scalar surgeForce, Scalar swayForce,
                                            Scalar yawMoment, Scalar density, Scalar length,
                                            Scalar draught, Scalar speed)
{
    const char* where = "hullForceCoefficients";
    requirePositive(density, "the density", where);
    requirePositive(length, "L_pp", where);
    requirePositive(draught, "the draught T_d", where);
    requirePositive(speed, "the speed U", where);
    // Eq. (28).
    const Scalar forceScale = 0.5 * density * length * draught * speed * speed;
    HullForceCoefficients c;
    c.surge = surgeForce / forceScale;
    c.sway = swayForce / forceScale;
    c.yaw = yawMoment / (forceScale * length);
    return c;
}

}  // namespace keelson
