#include "solver/twoPhase/TwoPhaseMixture.h"

#include <algorithm>
#include <stdexcept>

#include "solver/mesh/CellFaceGather.h"

namespace keelson {

TwoPhaseMixture::TwoPhaseMixture(FluidProperties water, FluidProperties air, Scalar surfaceTension)
    : fluid1_(water), fluid2_(air), sigma_(surfaceTension)
{
    for (const FluidProperties* f : {&fluid1_, &fluid2_}) {
        if (!(f->density > 0)) throw std::invalid_argument("fluid density must be positive");
        if (!(f->kinematicViscosity >= 0)) {
            throw std::invalid_argument("fluid viscosity must not be negative");
        }
    }
    if (!(sigma_ >= 0)) throw std::invalid_argument("surface tension must not be negative");
}

Scalar TwoPhaseMixture::density(Scalar alpha) const
{
    const Scalar a = std::clamp(alpha, 0.0, 1.0);
    return a * fluid1_.density + (1 - a) * fluid2_.density;
}

Scalar TwoPhaseMixture::dynamicViscosity(Scalar alpha) const
{
    const Scalar a = std::clamp(alpha, 0.0, 1.0);
    return a * fluid1_.density * fluid1_.kinematicViscosity +
           (1 - a) * fluid2_.density * fluid2_.kinematicViscosity;
}

ScalarList TwoPhaseMixture::density(const ScalarList& alpha) const
{
    ScalarList r(alpha.size());
    const auto n = static_cast<Label>(alpha.size());
    parallelFor(n, [&](Label i) { r[i] = density(alpha[i]); });
    return r;
}

ScalarList TwoPhaseMixture::dynamicViscosity(const ScalarList& alpha) const
{
    ScalarList r(alpha.size());
    const auto n = static_cast<Label>(alpha.size());
    parallelFor(n, [&](Label i) { r[i] = dynamicViscosity(alpha[i]); });
    return r;
}

}  // namespace keelson
