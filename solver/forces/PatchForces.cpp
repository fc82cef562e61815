#include "solver/forces/PatchForces.h"

#include "solver/forces/PatchSelection.h"

namespace keelson {

namespace {

void checkPressureInput(const PolyMesh& mesh, std::span<const Label> patches,
                        std::span<const Scalar> boundaryPressure, const std::string& what)
{
    checkPatchIndices(mesh, patches, what);
    checkListSize(boundaryPressure.size(), mesh.nBoundaryFacesWithValues(), what,
                  "the boundary pressure", "boundary face");
}

void checkViscousInput(const PolyMesh& mesh, std::span<const Label> patches,
                       std::span<const Scalar> boundaryViscosity,
                       std::span<const Vec3> cellVelocity, std::span<const Vec3> boundaryVelocity,
                       const std::string& what)
{
    checkPatchIndices(mesh, patches, what);
    checkListSize(boundaryViscosity.size(), mesh.nBoundaryFacesWithValues(), what,
                  "the boundary viscosity", "boundary face");
    checkListSize(cellVelocity.size(), mesh.nCells(), what, "the cell velocity", "cell");
    checkListSize(boundaryVelocity.size(), mesh.nBoundaryFacesWithValues(), what,
                  "the boundary velocity", "boundary face");
}

// Σ (p_f − p_ref) S_f over one patch; inputs already checked.
RigidBodyLoad patchPressureLoad(const PolyMesh& mesh, const Patch& patch,
                                std::span<const Scalar> boundaryPressure,
                                const Vec3& referencePoint, Scalar referencePressure)
{
    RigidBodyLoad load;
    const Label nInternal = mesh.nInternalFaces();
    for (Label f = patch.start; f < patch.start + patch.size; ++f) {
        const Vec3 dF = (boundaryPressure[f - nInternal] - referencePressure) * mesh.faceAreas()[f];
        load.force += dF;
        load.moment += (mesh.faceCentres()[f] - referencePoint).cross(dF);
    }
    return load;
}

// −μ_f [T (U_b − U_P) δ_f − ω × n] |S_f| over one patch (PatchForces.h); inputs checked.
RigidBodyLoad patchViscousLoad(const PolyMesh& mesh, const Patch& patch,
                               std::span<const Scalar> boundaryViscosity,
                               std::span<const Vec3> cellVelocity,
                               std::span<const Vec3> boundaryVelocity,
                               const ForceSettings& settings)
{
    RigidBodyLoad load;
    const Label nInternal = mesh.nInternalFaces();
    for (Label f = patch.start; f < patch.start + patch.size; ++f) {
        const Label b = f - nInternal;
        const Scalar magS = mesh.faceAreaMagnitudes()[f];
        const Vec3 dF =
            -boundaryViscosity[b] * magS *
            wallTractionGradient(mesh, f, cellVelocity[mesh.owner()[f]], boundaryVelocity[b],
                                 settings.bodyAngularVelocity, settings.viscousTraction);
        load.force += dF;
        load.moment += (mesh.faceCentres()[f] - settings.referencePoint).cross(dF);
    }
    return load;
}

}  // namespace

Vec3 wallTractionGradient(const PolyMesh& mesh, Label f, const Vec3& cellVelocity,
                          const Vec3& boundaryVelocity, const Vec3& angularVelocity,
                          ViscousTraction traction)
{
    const Vec3 n = mesh.faceAreas()[f] / mesh.faceAreaMagnitudes()[f];
    Vec3 normalGradient = (boundaryVelocity - cellVelocity) * mesh.deltaCoeffs()[f];
    if (traction == ViscousTraction::Tangential) normalGradient -= n.dot(normalGradient) * n;
    return normalGradient - angularVelocity.cross(n);
}

RigidBodyLoad pressureLoad(const PolyMesh& mesh, std::span<const Label> patches,
                           std::span<const Scalar> boundaryPressure, const Vec3& referencePoint,
                           Scalar referencePressure)
{
    checkPressureInput(mesh, patches, boundaryPressure, "pressureLoad");
    RigidBodyLoad load;
    for (Label p : patches) {
        load += patchPressureLoad(mesh, mesh.patches()[p], boundaryPressure, referencePoint,
                                  referencePressure);
    }
    return load;
}

RigidBodyLoad viscousLoad(const PolyMesh& mesh, std::span<const Label> patches,
                          std::span<const Scalar> boundaryViscosity,
                          std::span<const Vec3> cellVelocity,
                          std::span<const Vec3> boundaryVelocity, const ForceSettings& settings)
{
    checkViscousInput(mesh, patches, boundaryViscosity, cellVelocity, boundaryVelocity,
                      "viscousLoad");
    RigidBodyLoad load;
    for (Label p : patches) {
        load += patchViscousLoad(mesh, mesh.patches()[p], boundaryViscosity, cellVelocity,
                                 boundaryVelocity, settings);
    }
    return load;
}

std::vector<NamedPatchForces> computeForcesPerPatch(const PolyMesh& mesh,
                                                    std::span<const Label> patches,
                                                    const BoundaryFlow& flow,
                                                    const ForceSettings& settings)
{
    const std::string what = "computePatchForces";
    checkPressureInput(mesh, patches, flow.pressure, what);
    checkViscousInput(mesh, patches, flow.viscosity, flow.cellVelocity, flow.boundaryVelocity,
                      what);
    std::vector<NamedPatchForces> result;
    result.reserve(patches.size());
    for (Label p : patches) {
        const Patch& patch = mesh.patches()[p];
        PatchForces forces;
        forces.referencePoint = settings.referencePoint;
        forces.pressure = patchPressureLoad(mesh, patch, flow.pressure, settings.referencePoint,
                                            settings.referencePressure);
        forces.viscous = patchViscousLoad(mesh, patch, flow.viscosity, flow.cellVelocity,
                                          flow.boundaryVelocity, settings);
        result.push_back({patch.name, forces});
    }
    return result;
}

PatchForces computePatchForces(const PolyMesh& mesh, std::span<const Label> patches,
                               const BoundaryFlow& flow, const ForceSettings& settings)
{
    PatchForces total;
    total.referencePoint = settings.referencePoint;
    for (const NamedPatchForces& entry : computeForcesPerPatch(mesh, patches, flow, settings)) {
        total.pressure += entry.forces.pressure;
        total.viscous += entry.forces.viscous;
    }
    return total;
}

}  // namespace keelson
