#pragma once
// Fluid–body coupling (issue 6, item 3; reference study section 2.3): a 6-DoF rigid body
// moved by the pressure and viscous loads of the two-phase flow, the mesh following it.
//
// Partitioned and sub-iterated inside the PIMPLE outer loop. At the start of outer
// corrector k of a step the body is updated from its start-of-step state with the latest
// estimate of the fluid load at the end of the step (k = 0: the load at the end of the
// previous step; k > 0: the load of the flow of corrector k − 1), relaxed by the body's
// acceleration relaxation (RigidBody.h, which is what keeps light bodies stable); the mesh
// motion places the points for that pose, the mesh moves (space-conserving fluxes from the
// swept volumes) and the body patches take the rigid-body velocity of their faces as
// movingWallVelocity. After the step the body's state is committed and the fluid load of
// the final flow becomes the first estimate of the next step.
//
// Use:
//   RigidBodyCoupling coupling(mesh, flow, body, motion, {.bodyPatches = {"sphere"}});
//   for (each step) coupling.advance(dt);  // instead of flow.advance(dt)
//
// `flow` must have been built on `mesh` (the same object), with movingWallVelocity for U
// on the body patches; `motion` on the same mesh at the body's reference position. All of
// them must outlive the coupling. A mesh-quality failure (MeshMotionQualityError, thrown
// before the mesh is moved) or a non-finite solution propagates out of advance(); the
// caller keeps its last written state.

#include <functional>
#include <string>
#include <vector>

#include "solver/algorithms/TwoPhasePimple.h"
#include "solver/forces/PatchForces.h"
#include "solver/meshMotion/MeshMotion.h"
#include "solver/rigidBody/RigidBody.h"

namespace keelson {

struct RigidBodyCouplingSettings {
    std::vector<std::string> bodyPatches;  // the body's wall patches
    ViscousTraction viscousTraction = ViscousTraction::Tangential;
};

class RigidBodyCoupling {
public:
    // Throws std::invalid_argument for an unknown body patch (listing the mesh's patches),
    // a body patch whose U condition is not movingWallVelocity, or a flow on another mesh.
    RigidBodyCoupling(PolyMesh& mesh, TwoPhasePimple& flow, RigidBody& body,
                      const MeshMotion& motion, RigidBodyCouplingSettings settings);

    // One time step of flow and body; returns the flow's diagnostics. Calling
    // flow.advance() directly (e.g. from a Simulation) works too: the body's step is then
    // accepted at the start of the next one, or by finishStep().
    StepDiagnostics advance(Scalar deltaT);
    void finishStep();

    // The load of the present flow on the body (earth axes, moment about the body's
    // present centre of rotation), pressure and viscous parts apart.
    PatchForces fluidLoad() const;
    // The load at the end of the last step (or at the start), as handed to the body next.
    const PatchForces& lastLoad() const { return lastLoad_; }

    // A further load on the body besides the fluid's on its patches, e.g. the reaction of a
    // propeller modelled as an actuator disk: earth axes, moment about the body's present
    // centre of rotation, evaluated with the fluid load (every outer corrector).
    using ExtraLoad = std::function<RigidBodyLoad(const RigidBody&)>;
    void addLoad(ExtraLoad load);
    // Fluid load plus the extra loads, as the body gets it.
    RigidBodyLoad totalLoad() const;
    // Quality of the mesh after its last move.
    const MeshMotionQuality& meshQuality() const { return meshQuality_; }
    int outerCorrectorsOfLastStep() const { return outerCorrectors_; }

    const RigidBody& body() const { return body_; }
    // The body's wall patches (indices into the mesh's patches).
    const LabelList& bodyPatches() const { return bodyPatches_; }

private:
    ScalarList moveBody(Scalar deltaT, int outerCorrector);
    void setWallVelocities();

    PolyMesh& mesh_;
    TwoPhasePimple& flow_;
    RigidBody& body_;
    const MeshMotion& motion_;
    RigidBodyCouplingSettings settings_;
    LabelList bodyPatches_;
    PatchForces lastLoad_;
    RigidBodyLoad lastTotal_;
    std::vector<ExtraLoad> extraLoads_;
    MeshMotionQuality meshQuality_;
    int outerCorrectors_ = 0;
};

}  // namespace keelson
