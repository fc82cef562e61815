#include "solver/forces/WallShear.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/core/ParallelLoops.h"
#include "solver/forces/PatchForces.h"

namespace keelson {

namespace {

void checkLength(std::size_t size, std::size_t expected, const char* what)
{
    if (size != expected) {
        throw std::invalid_argument("computeWallShear: " + std::string(what) + " has " +
                                    std::to_string(size) + " values, expected " +
                                    std::to_string(expected));
    }
}

}  // namespace

WallShear computeWallShear(const PolyMesh& mesh, std::span<const Scalar> viscosity,
                           std::span<const Scalar> density, std::span<const Vec3> cellVelocity,
                           std::span<const Vec3> boundaryVelocity,
                           std::span<const Label> rotatingPatches, const Vec3& angularVelocity)
{
    // Inputs on the faces that hold values, the result on every boundary face (the empty
    // patches that end the face list get zero), as the results' boundary file wants it.
    const auto nWithValues =
        static_cast<std::size_t>(mesh.nFacesWithValues() - mesh.nInternalFaces());
    const auto nBoundary = static_cast<std::size_t>(mesh.nFaces() - mesh.nInternalFaces());
    checkLength(viscosity.size(), nWithValues, "the viscosity");
    checkLength(density.size(), nWithValues, "the density");
    checkLength(boundaryVelocity.size(), nWithValues, "the boundary velocity");
    checkLength(cellVelocity.size(), static_cast<std::size_t>(mesh.nCells()), "the cell velocity");

    WallShear shear{VectorList(nBoundary, Vec3::Zero()), ScalarList(nBoundary, 0.0)};
    const Label nInternal = mesh.nInternalFaces();
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (patch.type != PatchType::Wall) continue;
        const bool rotating = std::find(rotatingPatches.begin(), rotatingPatches.end(),
                                        static_cast<Label>(p)) != rotatingPatches.end();
        const Vec3 omega = rotating ? angularVelocity : Vec3::Zero();
        parallelFor(patch.size, [&](Label i) {
            const Label f = patch.start + i;
            const auto b = static_cast<std::size_t>(f - nInternal);
            const Vec3 tau =
                -viscosity[b] * wallTractionGradient(mesh, f, cellVelocity[mesh.owner()[f]],
                                                     boundaryVelocity[b], omega,
                                                     ViscousTraction::Tangential);
            shear.stress[b] = tau;
            const Scalar delta = mesh.deltaCoeffs()[f];
            if (delta > 0 && viscosity[b] > 0) {
                shear.yPlus[b] = std::sqrt(tau.norm() * density[b]) / (viscosity[b] * delta);
            }
        });
    }
    return shear;
}

}  // namespace keelson
