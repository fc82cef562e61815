#pragma once
// Two immiscible incompressible fluids sharing one velocity field, distinguished by the
// volume fraction α of fluid 1 (water). Mixture properties, reference eq. (4):
//   ρ = α ρ₁ + (1 − α) ρ₂,   μ = α ρ₁ν₁ + (1 − α) ρ₂ν₂.
// α is clipped to [0, 1] when forming properties so that a small overshoot cannot give a
// negative density.

#include "solver/core/Types.h"

namespace keelson {

struct FluidProperties {
    Scalar density = 1000;             // [kg/m³]
    Scalar kinematicViscosity = 1e-6;  // [m²/s]
};

class TwoPhaseMixture {
public:
    TwoPhaseMixture(FluidProperties water, FluidProperties air, Scalar surfaceTension);

    const FluidProperties& fluid1() const { return fluid1_; }
    const FluidProperties& fluid2() const { return fluid2_; }
    Scalar surfaceTension() const { return sigma_; }  // [N/m]

    Scalar density(Scalar alpha) const;
    Scalar dynamicViscosity(Scalar alpha) const;
    ScalarList density(const ScalarList& alpha) const;
    ScalarList dynamicViscosity(const ScalarList& alpha) const;

private:
    FluidProperties fluid1_, fluid2_;
    Scalar sigma_;
};

}  // namespace keelson
