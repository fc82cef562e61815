#include "solver/coupling/RigidBodyCoupling.h"

#include <stdexcept>
#include <utility>

#include "solver/forces/BoundaryPressure.h"
#include "solver/forces/PatchSelection.h"
#include "solver/meshMotion/BodyPose.h"

namespace keelson {

RigidBodyCoupling::RigidBodyCoupling(PolyMesh& mesh, TwoPhasePimple& flow, RigidBody& body,
                                     const MeshMotion& motion,
                                     RigidBodyCouplingSettings settings)
    : mesh_(mesh), flow_(flow), body_(body), motion_(motion), settings_(std::move(settings))
{
    if (&flow_.mesh() != &mesh_) {
        throw std::invalid_argument("coupling: the flow solver was built on another mesh");
    }
    if (settings_.bodyPatches.empty()) {
        throw std::invalid_argument("coupling: no body patches given");
    }
    bodyPatches_ = findPatches(mesh_, settings_.bodyPatches);
    for (Label patch : bodyPatches_) {
        const std::string type = flow_.U().condition(patch)->type();
        if (type != "movingWallVelocity") {
            throw std::invalid_argument("coupling: body patch '" + mesh_.patches()[patch].name +
                                        "' has U condition '" + type +
                                        "'; a moving body needs movingWallVelocity");
        }
    }
    setWallVelocities();
    lastLoad_ = fluidLoad();
    lastTotal_ = lastLoad_.total();
    body_.setExternalLoad(lastTotal_);
    flow_.setMeshMover(
        [this](Scalar deltaT, int outerCorrector) { return moveBody(deltaT, outerCorrector); });
}

void RigidBodyCoupling::addLoad(ExtraLoad load)
{
    if (body_.stepInProgress()) {
        throw std::logic_error("coupling: loads are added before the run, not during a step");
    }
    extraLoads_.push_back(std::move(load));
    lastTotal_ = totalLoad();
    body_.setExternalLoad(lastTotal_);
}

RigidBodyLoad RigidBodyCoupling::totalLoad() const
{
    RigidBodyLoad total = fluidLoad().total();
    for (const ExtraLoad& extra : extraLoads_) total += extra(body_);
    return total;
}

PatchForces RigidBodyCoupling::fluidLoad() const
{
    const ScalarList alphaB = flow_.alpha().boundaryValues();
    const ScalarList rhoB = flow_.mixture().density(alphaB);
    // p_rgh is relative to the flow's hydrostatic reference point: p = p_rgh + ρ g·(x − x_ref).
    ScalarList pRghB = flow_.pRgh().boundaryValues();
    const Scalar ghRef = flow_.gravity().dot(flow_.settings().hydrostaticReference);
    for (std::size_t i = 0; i < pRghB.size(); ++i) pRghB[i] -= rhoB[i] * ghRef;
    const ScalarList pB = boundaryStaticPressure(mesh_, pRghB, rhoB, flow_.gravity());
    const ScalarList muB = flow_.mixture().dynamicViscosity(alphaB);
    const BoundaryFlow boundary{pB, muB, flow_.U().internal(), flow_.U().boundaryValues()};
    ForceSettings forceSettings;
    forceSettings.referencePoint = body_.state().position;
    forceSettings.bodyAngularVelocity = body_.state().earthAngularVelocity();
    forceSettings.viscousTraction = settings_.viscousTraction;
    return computePatchForces(mesh_, bodyPatches_, boundary, forceSettings);
}

void RigidBodyCoupling::setWallVelocities()
{
    const RigidBodyState& state = body_.state();
    for (Label patch : bodyPatches_) {
        const Patch& p = mesh_.patches()[patch];
        VectorList velocities(p.size);
        for (Label i = 0; i < p.size; ++i) {
            const Vec3& x = mesh_.faceCentres()[p.start + i];
            velocities[i] = state.pointVelocity(state.pointToBody(x));
        }
        flow_.setWallVelocity(patch, velocities);
    }
}

ScalarList RigidBodyCoupling::moveBody(Scalar deltaT, int outerCorrector)
{
    // A step taken by flow.advance() alone is accepted when the next one starts.
    if (outerCorrector == 0) finishStep();
    // The latest estimate of the load at the end of the step (see the header).
    const RigidBodyLoad load = outerCorrector == 0 ? lastTotal_ : totalLoad();
    body_.update(load, deltaT);
    MeshMotionResult moved = motion_.pointsFor(bodyPoseOf(body_));
    meshQuality_ = moved.quality;
    ScalarList swept = mesh_.movePoints(moved.points, std::move(moved.faces));
    setWallVelocities();
    outerCorrectors_ = outerCorrector + 1;
    return swept;
}

StepDiagnostics RigidBodyCoupling::advance(Scalar deltaT)
{
    StepDiagnostics diagnostics = flow_.advance(deltaT);
    finishStep();
    return diagnostics;
}

void RigidBodyCoupling::finishStep()
{
    if (!body_.stepInProgress()) return;
    body_.commit();
    lastLoad_ = fluidLoad();
    lastTotal_ = totalLoad();
}

}  // namespace keelson
