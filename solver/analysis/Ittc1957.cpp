#include "solver/analysis/Ittc1957.h"

#include <cmath>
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

}  // namespace

Scalar froudeNumber(Scalar speed, Scalar length, Scalar gravity)
{
    requirePositive(length, "the length", "froudeNumber");
    requirePositive(gravity, "g", "froudeNumber");
    return speed / std::sqrt(gravity * length);
}

Scalar reynoldsNumber(Scalar speed, Scalar length, Scalar kinematicViscosity)
{
    requirePositive(length, "the length", "reynoldsNumber");
    requirePositive(kinematicViscosity, "the kinematic viscosity", "reynoldsNumber");
    return speed * length / kinematicViscosity;
}

Scalar resistanceCoefficient(Scalar resistance, Scalar density, Scalar speed,
                             Scalar wettedSurface)
{
    requirePositive(density, "the density", "resistanceCoefficient");
    requirePositive(speed, "the speed", "resistanceCoefficient");
    requirePositive(wettedSurface, "the wetted surface S_w0", "resistanceCoefficient");
    return resistance / (0.5 * density * speed * speed * wettedSurface);  // eq. (25)
}

Scalar ittc1957FrictionCoefficient(Scalar reynolds)
{
    if (!std::isfinite(reynolds) || !(reynolds > 100.0)) {
        std::ostringstream s;
        s << "ittc1957FrictionCoefficient: the Reynolds number must exceed 100 (the line "
          << "0.075 / (log10 Re - 2)^2 is singular at Re = 100), got " << reynolds;
        throw std::invalid_argument(s.str());
    }
    const Scalar x = std::log10(reynolds) - 2.0;
    return 0.075 / (x * x);
}

Scalar pressureResistanceCoefficient(Scalar totalCoefficient, Scalar frictionCoefficient)
{
    return totalCoefficient - frictionCoefficient;
}

}  // namespace keelson
