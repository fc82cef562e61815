#pragma once
// A check of the initial water for cases that start it at rest (initialConditions.
// hydrostaticPressure): water at rest must lie level. An alpha region smaller than the
// tank leaves part of it dry below the water's top, and that water runs out sideways like
// a dam break instead of holding still; a body dropped into it falls through an emptying
// tank. The run still starts (it may be intended), with a warning that says how much.

#include <optional>
#include <string>

#include "solver/core/Types.h"

namespace keelson {

class PolyMesh;

struct InitialWaterLevel {
    Scalar top = 0;          // highest top of a wet cell (α ≥ 0.5), along −g [m]
    Scalar dryFraction = 0;  // Σ(1 − α)V / ΣV over the cells lying wholly below `top`
};

InitialWaterLevel initialWaterLevel(const PolyMesh& mesh, const ScalarList& alpha,
                                    const Vec3& gravity);

// The warning for a dry fraction above 1 %, or nothing.
std::optional<std::string> unlevelInitialWaterWarning(const PolyMesh& mesh,
                                                      const ScalarList& alpha,
                                                      const Vec3& gravity);

}  // namespace keelson
