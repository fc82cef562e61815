#pragma once
// Pressure and viscous forces and moments of the fluid ON a body, summed over a set of
// boundary patches (the body's wall patches), for the 6-DoF coupling and the monitors.
//
// Sign convention: the load is the force the fluid exerts on the body, in earth axes,
// in N, and its moment about `referencePoint` (the body's centre of rotation), in N m.
// A boundary face's area vector S_f points out of its owner cell, i.e. out of the fluid
// and into the body, and n = S_f / |S_f|.
//
// Pressure (static pressure p, not p_rgh), per face:
//   dF_p = (p_f − p_ref) S_f
// The reference pressure does not change the force on a closed body (Σ S_f = 0 over a
// closed surface) but does on an open patch set (a hull cut at the deck, one face of a
// box), where only the gauge pressure p − p_ref is physical.
//
// Viscous, per face, the one-sided wall-normal gradient from the owner centre P:
//   (∂U/∂n)_f = (U_b − U_P) δ_f,   δ_f = 1 / (d·n) = mesh.deltaCoeffs()[f]
//   dF_v = −μ_f [ T (∂U/∂n)_f − ω × n ] |S_f|
// with μ_f the effective dynamic viscosity on the face (laminar μ plus the wall-function
// eddy viscosity ρ ν_t,w where there is one) and T the projection below.
//   Why this form: on an impermeable wall that moves rigidly with velocity V + ω × x, the
//   velocity gradient is G = W + b nᵀ (W the spin tensor of ω, because the tangential
//   derivatives are those of the rigid motion), continuity gives b·n = 0, and the
//   viscous traction μ(G + Gᵀ)·n of the full stress (OpenFOAM's forces uses dev(τ)·S)
//   reduces exactly to μ b = μ (∂U/∂n − ω × n). The ω × n term matters for moments:
//   without it a body rotating in fluid that co-rotates rigidly (zero stress) would feel
//   a spurious viscous moment 2μVω, and the torque on a rotating sphere would come out
//   2/3 of Stokes' 8πμR³ω.
//   T = I − n nᵀ (ViscousTraction::Tangential, default): the normal part of the
//   discrete gradient, which continuity makes zero on the wall, is dropped; on a coarse
//   grid it is an O(d) truncation error that would show up as a spurious normal force.
//   T = I (ViscousTraction::NormalGradient): the whole one-sided gradient, for patches
//   that are not impermeable walls.
//   Limits: on a non-orthogonal boundary cell (d not along n) the one-sided difference
//   measures the derivative along d/(d·n) rather than n; the error is of the size of
//   the non-orthogonal correction vector k = n − d/(d·n) times the cell gradient. For
//   a velocity that varies only normal to a planar wall it is exact on any mesh.
//
// Moments of both parts: dM = (x_f − x_ref) × dF, with x_f the face centre.
//
// On a 2D mesh (one cell thick, empty front and back) the loads are those on the
// mesh's thickness, as in OpenFOAM.
//
// Inputs are plain lists laid out as the solver holds them: one value per boundary face
// indexed by face − nInternalFaces (VolField::boundaryValues()), one per cell
// (VolField::internal()). Example with TwoPhasePimple `flow`:
//   const LabelList hull = findPatches(mesh, {"hull"});
//   const ScalarList alphaB = flow.alpha().boundaryValues();
//   const ScalarList pB = boundaryStaticPressure(mesh, flow.pRgh().boundaryValues(),
//                             flow.mixture().density(alphaB), flow.gravity());
//   const ScalarList muB = flow.mixture().dynamicViscosity(alphaB);
//   BoundaryFlow b{pB, muB, flow.U().internal(), flow.U().boundaryValues()};
//   ForceSettings s;
//   s.referencePoint = body.state().position;                   // x1, earth axes
//   s.bodyAngularVelocity = body.state().earthAngularVelocity(); // ω, earth axes
//   PatchForces f = computePatchForces(mesh, hull, b, s);
//   RigidBodyLoad load = f.total();

#include <span>
#include <string>
#include <vector>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"
#include "solver/rigidBody/RigidBodyLoad.h"

namespace keelson {

enum class ViscousTraction {
    Tangential,     // T = I − n nᵀ: impermeable walls (the body)
    NormalGradient  // T = I: the full one-sided normal gradient
};

struct ForceSettings {
    Vec3 referencePoint = Vec3::Zero();       // moments about this point [m]
    Scalar referencePressure = 0;             // p_ref [Pa]
    Vec3 bodyAngularVelocity = Vec3::Zero();  // ω of the walls, earth axes [rad/s]
    ViscousTraction viscousTraction = ViscousTraction::Tangential;
};

// The flow on the boundary, as views of the caller's lists (nothing is copied): the
// lists must outlive the BoundaryFlow, so build it from named lists, not temporaries.
struct BoundaryFlow {
    std::span<const Scalar> pressure;        // static p_f per boundary face [Pa]
    std::span<const Scalar> viscosity;       // effective μ_f per boundary face [Pa s]
    std::span<const Vec3> cellVelocity;      // U_P per cell [m/s]
    std::span<const Vec3> boundaryVelocity;  // U_b per boundary face [m/s]
};

// Force [N] and moment [N m] of the fluid on the body, by origin.
struct PatchForces {
    Vec3 referencePoint = Vec3::Zero();
    RigidBodyLoad pressure;
    RigidBodyLoad viscous;

    RigidBodyLoad total() const { return pressure + viscous; }
    Vec3 force() const { return pressure.force + viscous.force; }
    Vec3 moment() const { return pressure.moment + viscous.moment; }
};

struct NamedPatchForces {
    std::string patch;
    PatchForces forces;
};

// On boundary face f, the velocity gradient the viscous traction acts on,
// T (U_b − U_P) δ_f − ω × n (above): the fluid's traction on the wall is −μ_f times it
// [Pa], its load that times |S_f|.
Vec3 wallTractionGradient(const PolyMesh& mesh, Label f, const Vec3& cellVelocity,
                          const Vec3& boundaryVelocity, const Vec3& angularVelocity,
                          ViscousTraction traction);

// Pressure part only, Σ (p_f − p_ref) S_f and its moment about referencePoint.
RigidBodyLoad pressureLoad(const PolyMesh& mesh, std::span<const Label> patches,
                           std::span<const Scalar> boundaryPressure, const Vec3& referencePoint,
                           Scalar referencePressure = 0);

// Viscous part only (settings.referencePressure is not used).
RigidBodyLoad viscousLoad(const PolyMesh& mesh, std::span<const Label> patches,
                          std::span<const Scalar> boundaryViscosity,
                          std::span<const Vec3> cellVelocity,
                          std::span<const Vec3> boundaryVelocity, const ForceSettings& settings);

// Both parts, summed over the patches.
PatchForces computePatchForces(const PolyMesh& mesh, std::span<const Label> patches,
                               const BoundaryFlow& flow, const ForceSettings& settings);

// One entry per patch, in the order given; the entries sum to computePatchForces.
std::vector<NamedPatchForces> computeForcesPerPatch(const PolyMesh& mesh,
                                                    std::span<const Label> patches,
                                                    const BoundaryFlow& flow,
                                                    const ForceSettings& settings);

// All functions throw std::invalid_argument for a patch index out of range or listed
// twice and for a list whose length is not nBoundaryFaces (or nCells), naming the list,
// its length and the expected length; patches are found by name with findPatches
// (PatchSelection.h).

}  // namespace keelson
