#pragma once
// The moving body of a case (its "motion" section): the 6-DoF rigid body with its mass
// properties, free degrees of freedom, integrator, relaxation and restraints, and how the
// mesh follows it. Errors name the case file, the JSON path and the reason.

#include <filesystem>
#include <memory>

#include <nlohmann/json_fwd.hpp>

#include "solver/coupling/RigidBodyCoupling.h"
#include "solver/meshMotion/MeshMotionSettings.h"
#include "solver/rigidBody/RigidBody.h"

namespace keelson {

struct BodyFromCase {
    std::unique_ptr<RigidBody> body;
    MeshMotionSettings meshMotion;
    RigidBodyCouplingSettings coupling;
};

// `motion` is the case's /motion object (validated against the schema), `gravity` the
// case's, which tells which axis is vertical for the names of the degrees of freedom.
// Throws CaseSetupError.
BodyFromCase bodyFromCase(const nlohmann::json& motion, const Vec3& gravity,
                          const PolyMesh& mesh, const std::filesystem::path& caseFile);

// The monitors of a moving body: motion:x [m] ... motion:r [rad/s] (position of the centre
// of rotation, Euler angles, quaternion, body-axes velocities) and the fluid load on it,
// force:Fx [N] ... moment:Mz [N m] (earth axes, moment about the centre of rotation).
std::vector<std::pair<std::string, Scalar>> bodyMonitorValues(const RigidBodyCoupling& coupling);

}  // namespace keelson
