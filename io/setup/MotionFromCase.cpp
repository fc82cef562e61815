#include "io/setup/MotionFromCase.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "io/setup/CaseRun.h"
#include "solver/rigidBody/AngularDamperRestraint.h"
#include "solver/rigidBody/EulerAngles.h"
#include "solver/rigidBody/LinearDamperRestraint.h"
#include "solver/rigidBody/LinearSpringRestraint.h"

namespace keelson {

namespace {

using nlohmann::json;

Vec3 toVec3(const json& j)
{
    return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

[[noreturn]] void motionError(const std::filesystem::path& file, const std::string& pointer,
                              const std::string& reason)
{
    throw CaseSetupError(file.filename().string() + ": /motion" + pointer + ": " + reason);
}

// Global axes of surge, sway and heave: surge along x, heave against gravity, sway the
// third axis (y for ships with z up, z for 2D cases in x-y with gravity along y).
std::array<int, 3> shipAxes(const Vec3& gravity, const std::filesystem::path& file)
{
    Eigen::Index vertical = 0;
    gravity.cwiseAbs().maxCoeff(&vertical);
    if (gravity.norm() == 0 || vertical == 0) {
        motionError(file, "/freeDOFs",
                    "heave is the axis of gravity and surge is x, so gravity must be along y "
                    "or z (it is along x or zero)");
    }
    const int heave = static_cast<int>(vertical);
    return {0, heave == 2 ? 1 : 2, heave};
}

MotionConstraint constraintFromDOFs(const json& dofs, const Vec3& gravity,
                                    const std::filesystem::path& file)
{
    const std::array<int, 3> axis = shipAxes(gravity, file);
    std::array<bool, 3> translation{false, false, false}, rotation{false, false, false};
    for (const json& d : dofs) {
        const std::string name = d.get<std::string>();
        if (name == "surge") translation[axis[0]] = true;
        else if (name == "sway") translation[axis[1]] = true;
        else if (name == "heave") translation[axis[2]] = true;
        else if (name == "roll") rotation[axis[0]] = true;
        else if (name == "pitch") rotation[axis[1]] = true;
        else if (name == "yaw") rotation[axis[2]] = true;
    }
    return MotionConstraint(ConstraintFrame::earth, translation, ConstraintFrame::body, rotation);
}

MeshMotionSettings meshMotionSettings(const json& spec, const std::vector<std::string>& patches,
                                      const std::filesystem::path& file)
{
    MeshMotionSettings s;
    s.movingPatches = patches;
    const std::string mode = spec.value("mode", "laplacian");
    const std::string diffusivity = spec.value("diffusivity", "inverseDistance");
    const auto m = meshMotionModeFromString(mode);
    const auto d = motionDiffusivityFromString(diffusivity);
    if (!m) motionError(file, "/meshMotion/mode", "unknown mode '" + mode + "'");
    if (!d) motionError(file, "/meshMotion/diffusivity", "unknown diffusivity '" + diffusivity + "'");
    s.mode = *m;
    s.diffusivity = *d;
    s.slipPatches = spec.value("slipPatches", std::vector<std::string>{});
    s.minVolumeRatio = spec.value("minVolumeRatio", s.minVolumeRatio);
    if (s.mode == MeshMotionSettings::Mode::InnerRegion) {
        if (!spec.contains("innerDistance") || !spec.contains("outerDistance")) {
            motionError(file, "/meshMotion",
                        "mode innerRegion needs innerDistance and outerDistance [m]");
        }
    }
    s.innerDistance = spec.value("innerDistance", 0.0);
    s.outerDistance = spec.value("outerDistance", 0.0);
    if (spec.contains("innerRegionAxis")) {
        const auto axis = spec.at("innerRegionAxis").get<std::vector<Scalar>>();
        s.innerRegionAxis = Vec3(axis.at(0), axis.at(1), axis.at(2));
        if (s.innerRegionAxis.norm() == 0) {
            motionError(file, "/meshMotion/innerRegionAxis", "the axis must not be zero");
        }
    }
    return s;
}

}  // namespace

BodyFromCase bodyFromCase(const json& motion, const Vec3& gravity, const PolyMesh& mesh,
                          const std::filesystem::path& caseFile)
{
    BodyFromCase result;
    const auto patches = motion.at("patches").get<std::vector<std::string>>();
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const Label p = mesh.findPatch(patches[i]);
        if (p < 0) {
            std::string names;
            for (const Patch& patch : mesh.patches()) names += (names.empty() ? "" : ", ") + patch.name;
            motionError(caseFile, "/patches/" + std::to_string(i),
                        "the mesh has no patch named '" + patches[i] + "' (its patches: " + names +
                            ")");
        }
        if (mesh.patches()[p].type != PatchType::Wall) {
            motionError(caseFile, "/patches/" + std::to_string(i),
                        "patch '" + patches[i] + "' is of type " +
                            toString(mesh.patches()[p].type) + "; a body is made of wall patches");
        }
    }
    result.coupling.bodyPatches = patches;

    const Scalar mass = motion.at("mass").get<double>();
    const Vec3 centreOfMass = toVec3(motion.at("centreOfMass"));
    const Vec3 centreOfRotation =
        motion.contains("centreOfRotation") ? toVec3(motion.at("centreOfRotation")) : centreOfMass;
    Tensor3 inertia;
    if (motion.contains("inertia")) {
        const json& I = motion.at("inertia");
        inertia = RigidBodyProperties::inertiaTensor(
            I.at("Ixx").get<double>(), I.at("Iyy").get<double>(), I.at("Izz").get<double>(),
            I.value("Ixy", 0.0), I.value("Iyz", 0.0), I.value("Ixz", 0.0));
    } else {
        inertia = RigidBodyProperties::inertiaFromRadiiOfGyration(
            mass, toVec3(motion.at("radiiOfGyration")));
    }
    const Vec3 cogOffset = centreOfMass - centreOfRotation;  // body axes = global as meshed
    std::unique_ptr<RigidBodyProperties> properties;
    try {
        properties = std::make_unique<RigidBodyProperties>(
            mass, centreOfRotation, cogOffset, inertia,
            RigidBodyProperties::InertiaReference::centreOfGravity);
    } catch (const std::invalid_argument& e) {
        motionError(caseFile, motion.contains("inertia") ? "/inertia" : "/radiiOfGyration",
                    e.what());
    }

    std::vector<std::shared_ptr<const RigidBodyRestraint>> restraints;
    const json list = motion.value("restraints", json::array());
    for (std::size_t i = 0; i < list.size(); ++i) {
        const json& r = list[i];
        const std::string type = r.at("type").get<std::string>();
        try {
            if (type == "linearSpring") {
                LinearSpringSettings s;
                s.anchor = toVec3(r.at("anchor"));
                s.attachment = toVec3(r.at("attachment")) - centreOfRotation;
                s.stiffness = r.at("stiffness").get<double>();
                s.restLength = r.at("restLength").get<double>();
                s.damping = r.value("damping", 0.0);
                restraints.push_back(std::make_shared<LinearSpringRestraint>(s));
            } else if (type == "linearDamper") {
                restraints.push_back(
                    std::make_shared<LinearDamperRestraint>(r.at("damping").get<double>()));
            } else {
                restraints.push_back(
                    std::make_shared<AngularDamperRestraint>(r.at("damping").get<double>()));
            }
        } catch (const std::invalid_argument& e) {
            motionError(caseFile, "/restraints/" + std::to_string(i), e.what());
        }
    }

    // The start pose: displaced and rotated from the meshed geometry if the case says so
    // (CaseRun moves the mesh there before the initial conditions are set).
    RigidBodyState start;
    start.position =
        centreOfRotation + toVec3(motion.value("initialDisplacement", json::array({0, 0, 0})));
    const Vec3 rotationDeg = toVec3(motion.value("initialRotation", json::array({0, 0, 0})));
    const Scalar degree = std::acos(-1.0) / 180.0;
    start.orientation = quaternionFromEulerAngles(
        {rotationDeg.x() * degree, rotationDeg.y() * degree, rotationDeg.z() * degree});
    const Vec3 omega = toVec3(motion.value("initialAngularVelocity", json::array({0, 0, 0})));
    const Vec3 vG = toVec3(motion.value("initialVelocity", json::array({0, 0, 0})));
    // The state's velocities are in body axes; the case gives them in global axes.
    const Tensor3 toBody = start.rotationMatrix().transpose();
    start.angularVelocity = toBody * omega;
    start.linearVelocity = toBody * vG - start.angularVelocity.cross(cogOffset);  // of O
    const MotionConstraint constraint = constraintFromDOFs(motion.at("freeDOFs"), gravity, caseFile);
    try {
        result.body = std::make_unique<RigidBody>(
            RigidBodyDynamics(*properties, constraint, gravity, restraints), start,
            motion.value("integrator", "crankNicolson"));
        result.body->setAccelerationRelaxation(motion.value("accelerationRelaxation", 1.0));
    } catch (const std::invalid_argument& e) {
        motionError(caseFile, "", std::string(e.what()) + " (free: " + constraint.describe() + ")");
    }
    result.meshMotion =
        meshMotionSettings(motion.value("meshMotion", json::object()), patches, caseFile);
    return result;
}

std::vector<std::pair<std::string, Scalar>> bodyMonitorValues(const RigidBodyCoupling& coupling)
{
    std::vector<std::pair<std::string, Scalar>> values;
    for (const auto& [name, value] : coupling.body().monitorValues()) {
        // The body's own load columns are the estimate it was last handed; the monitors
        // show the load of the flow as it stands.
        if (name.ends_with(" [N]") || name.ends_with(" [N m]")) continue;
        values.emplace_back("motion:" + name, value);
    }
    const PatchForces load = coupling.fluidLoad();
    const Vec3 f = load.force(), m = load.moment();
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) values.emplace_back(std::string("force:F") + axes[i] + " [N]", f[i]);
    for (int i = 0; i < 3; ++i) {
        values.emplace_back(std::string("moment:M") + axes[i] + " [N m]", m[i]);
    }
    return values;
}

}  // namespace keelson
