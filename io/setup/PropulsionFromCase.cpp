#include "io/setup/PropulsionFromCase.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/setup/CaseRun.h"
#include "solver/algorithms/TwoPhasePimple.h"
#include "solver/mesh/PolyMesh.h"
#include "solver/rigidBody/RigidBody.h"
#include "solver/sources/ActuatorDiskDistribution.h"

namespace keelson {

namespace {

using nlohmann::json;

std::string number(Scalar value)
{
    std::ostringstream s;
    s << value;
    return s.str();
}

Vec3 toVec3(const json& j)
{
    return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

ScalarList toList(const json& j) { return j.get<ScalarList>(); }

OpenWaterTable tableFromCase(const json& table, const std::string& pointer,
                             const std::filesystem::path& file)
{
    const ScalarList J = toList(table.at("J"));
    for (const char* column : {"KT", "KQ"}) {
        if (table.at(column).size() != J.size()) {
            throwCaseSetupError(file, pointer + "/" + column,
                                "has " + std::to_string(table.at(column).size()) +
                                    " values but J has " + std::to_string(J.size()));
        }
    }
    if (J.size() < 2) {
        throwCaseSetupError(file, pointer + "/J", "at least two rows are needed to interpolate");
    }
    for (std::size_t k = 1; k < J.size(); ++k) {
        if (!(J[k] > J[k - 1])) {
            throwCaseSetupError(file, pointer + "/J/" + std::to_string(k),
                                "advance ratios must increase strictly: " + number(J[k]) +
                                    " follows " + number(J[k - 1]));
        }
    }
    try {
        return OpenWaterTable(J, toList(table.at("KT")), toList(table.at("KQ")),
                              table.value("extrapolate", false));
    } catch (const std::invalid_argument& e) {
        throwCaseSetupError(file, pointer, e.what());
    }
}

DiskSpecification diskFromCase(const json& disk, const std::string& pointer, Scalar waterDensity,
                               const std::filesystem::path& file)
{
    DiskSpecification spec;
    spec.name = disk.at("name").get<std::string>();
    spec.pointer = pointer;
    ActuatorDiskGeometry& g = spec.geometry;
    g.centre = toVec3(disk.at("centre"));
    g.axis = toVec3(disk.at("axis"));
    g.rotation = disk.at("rotation").get<std::string>() == "left" ? RotationSense::LeftHanded
                                                                  : RotationSense::RightHanded;
    g.hubRadius = disk.at("hubRadius").get<double>();
    g.tipRadius = disk.at("tipRadius").get<double>();
    g.thickness = disk.at("thickness").get<double>();
    spec.frame = disk.value("frame", "body") == "earth" ? DiskFrame::Earth : DiskFrame::Body;

    if (!(g.tipRadius > 0)) {
        throwCaseSetupError(file, pointer + "/tipRadius",
                            "the tip radius must be positive, got " + number(g.tipRadius) + " m");
    }
    if (!(g.hubRadius >= 0 && g.hubRadius < g.tipRadius)) {
        throwCaseSetupError(file, pointer + "/hubRadius",
                            "the hub radius " + number(g.hubRadius) +
                                " m must be at least 0 and below the tip radius " +
                                number(g.tipRadius) + " m");
    }
    if (!(g.thickness > 0)) {
        throwCaseSetupError(file, pointer + "/thickness",
                            "the thickness must be positive, got " + number(g.thickness) + " m");
    }
    if (!(g.axis.norm() > 0)) {
        throwCaseSetupError(file, pointer + "/axis", "the axis must not be the zero vector");
    }

    const std::string opPointer = pointer + "/operatingPoint";
    const json& op = disk.at("operatingPoint");
    try {
        if (op.contains("openWaterTable")) {
            spec.diameter = op.at("diameter").get<double>();
            spec.revolutionsPerSecond = op.at("revolutionsPerSecond").get<double>();
            if (!(spec.diameter > 0)) {
                throwCaseSetupError(
                    file, opPointer + "/diameter",
                    "the diameter must be positive, got " + number(spec.diameter) + " m");
            }
            if (!(spec.revolutionsPerSecond > 0)) {
                throwCaseSetupError(file, opPointer + "/revolutionsPerSecond",
                                    "the rate of revolution must be positive, got " +
                                        number(spec.revolutionsPerSecond) + " 1/s");
            }
            if (!op.contains("inflow")) {
                throwCaseSetupError(file, opPointer,
                                    "an open-water disk needs 'inflow', the place where its speed "
                                    "of advance is measured");
            }
            const json& inflow = op.at("inflow");
            InflowVolume volume{inflow.at("upstreamDistance").get<double>(),
                                inflow.at("length").get<double>()};
            if (!(volume.upstreamDistance >= 0)) {
                throwCaseSetupError(
                    file, opPointer + "/inflow/upstreamDistance",
                    "must be at least 0, got " + number(volume.upstreamDistance) + " m");
            }
            if (!(volume.length > 0)) {
                throwCaseSetupError(file, opPointer + "/inflow/length",
                                    "must be positive, got " + number(volume.length) + " m");
            }
            spec.inflow = volume;
            spec.loading = PropellerLoading::fromOpenWater(
                tableFromCase(op.at("openWaterTable"), opPointer + "/openWaterTable", file),
                spec.diameter, spec.revolutionsPerSecond, waterDensity);
        } else {
            spec.loading = PropellerLoading::prescribed(op.at("thrust").get<double>(),
                                                        op.at("torque").get<double>());
        }
    } catch (const std::invalid_argument& e) {
        throwCaseSetupError(file, opPointer, e.what());
    }
    return spec;
}

}  // namespace

std::vector<DiskSpecification> diskSpecificationsFromCase(const json& propulsion,
                                                          Scalar waterDensity,
                                                          const std::filesystem::path& caseFile)
{
    std::vector<DiskSpecification> disks;
    const json& list = propulsion.at("actuatorDisks");
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string pointer = "/propulsion/actuatorDisks/" + std::to_string(i);
        disks.push_back(diskFromCase(list[i], pointer, waterDensity, caseFile));
        for (std::size_t k = 0; k + 1 < disks.size(); ++k) {
            if (disks[k].name == disks.back().name) {
                throwCaseSetupError(
                    caseFile, pointer + "/name",
                    "the name '" + disks.back().name + "' is already used at " + disks[k].pointer);
            }
        }
    }
    return disks;
}

struct CasePropulsion::State {
    explicit State(DiskSpecification s) : spec(std::move(s)), disk(spec.geometry) {}

    DiskSpecification spec;
    ActuatorDisk disk;
    ActuatorDiskDistribution distribution;
    bool distributed = false;
    PropellerLoad load;
    Scalar advanceSpeed = 0;
};

CasePropulsion::CasePropulsion(std::vector<DiskSpecification> disks, const TwoPhasePimple& model,
                               const RigidBody* body, std::filesystem::path caseFile)
    : body_(body), caseFile_(std::move(caseFile))
{
    for (DiskSpecification& spec : disks) {
        disks_.push_back(std::make_unique<State>(std::move(spec)));
        update(model, *disks_.back(), true);
    }
}

CasePropulsion::~CasePropulsion() = default;

void CasePropulsion::update(const TwoPhasePimple& model, State& state, bool setup)
{
    const PolyMesh& mesh = model.mesh();
    const bool followsBody = body_ && state.spec.frame == DiskFrame::Body;
    bool moved = false;
    if (followsBody) {
        const Tensor3 R = body_->rotation();
        const Vec3 t = body_->translation();
        moved = R != state.disk.bodyRotation() || t != state.disk.bodyTranslation();
        if (moved) state.disk.setBodyPose(R, t);
    }
    // The distribution depends on the cell geometry and the pose only (it is linear in T
    // and Q), so a fixed mesh and a fixed disk need it once.
    if (!state.distributed || moved || model.meshMoving()) {
        state.distribution = state.disk.computeDistribution(mesh);
        state.distributed = true;
        if (setup && state.distribution.cells.empty()) {
            const Vec3 c = state.disk.centre();
            throwCaseSetupError(caseFile_, state.spec.pointer + "/centre",
                                "the disk touches no cell of the mesh (centre (" + number(c.x()) +
                                    ", " + number(c.y()) + ", " + number(c.z()) + ") m)");
        }
    }
    if (!state.spec.inflow) {
        state.load = state.spec.loading.load(0);
        return;
    }

    // Volume-weighted mean velocity relative to the disk over the inflow cylinder.
    const InflowVolume& inflow = *state.spec.inflow;
    const Vec3 a = state.disk.axis();
    const Vec3 centre = state.disk.centre() + inflow.upstreamDistance * a;
    const Scalar radius = state.spec.geometry.tipRadius;
    const auto& C = mesh.cellCentres();
    const auto& V = mesh.cellVolumes();
    Vec3 momentum = Vec3::Zero();
    Scalar volume = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vec3 d = C[c] - centre;
        const Scalar s = d.dot(a);
        if (std::abs(s) > 0.5 * inflow.length || (d - s * a).norm() > radius) continue;
        momentum += V[c] * model.U()[c];
        volume += V[c];
    }
    const std::string inflowPointer = state.spec.pointer + "/operatingPoint/inflow";
    if (!(volume > 0)) {
        std::ostringstream s;
        s << "no cell centre lies in the inflow volume (a cylinder of radius " << radius
          << " m and length " << inflow.length << " m centred at (" << centre.x() << ", "
          << centre.y() << ", " << centre.z()
          << ") m); make it longer or move it into the mesh";
        if (setup) throwCaseSetupError(caseFile_, inflowPointer, s.str());
        throw std::runtime_error(caseFile_.filename().string() + ": " + inflowPointer + ": " +
                                 s.str());
    }
    const Vec3 diskVelocity =
        followsBody ? body_->referencePointVelocity(state.spec.geometry.centre) : Vec3::Zero();
    state.advanceSpeed = state.disk.advanceSpeed(momentum / volume - diskVelocity);

    const OpenWaterTable& table = *state.spec.loading.table();
    const Scalar J =
        state.advanceSpeed / (state.spec.revolutionsPerSecond * state.spec.diameter);  // (26)
    if (!table.extrapolationAllowed() &&
        (J < table.minAdvanceRatio() || J > table.maxAdvanceRatio())) {
        std::ostringstream s;
        s << "J = " << J << " (U_a = " << state.advanceSpeed << " m/s"
          << (setup ? " in the initial flow" : "") << ") is outside the table's range ["
          << table.minAdvanceRatio() << ", " << table.maxAdvanceRatio()
          << "]; extend the table or set \"extrapolate\": true";
        const std::string pointer = state.spec.pointer + "/operatingPoint/openWaterTable";
        if (setup) throwCaseSetupError(caseFile_, pointer, s.str());
        throw std::runtime_error(caseFile_.filename().string() + ": " + pointer + ": " + s.str());
    }
    state.load = state.spec.loading.load(state.advanceSpeed);
}

void CasePropulsion::install(TwoPhasePimple& model)
{
    model.setMomentumSource([this](const TwoPhasePimple& m) { return forces(m); });
}

VectorList CasePropulsion::forces(const TwoPhasePimple& model)
{
    VectorList total(model.mesh().nCells(), Vec3::Zero());
    for (const auto& state : disks_) {
        update(model, *state, false);
        state->distribution.addForces(state->load.thrust, state->load.torque, total);
    }
    return total;
}

std::size_t CasePropulsion::size() const { return disks_.size(); }
const ActuatorDisk& CasePropulsion::disk(std::size_t i) const { return disks_.at(i)->disk; }
const DiskSpecification& CasePropulsion::specification(std::size_t i) const
{
    return disks_.at(i)->spec;
}
const PropellerLoad& CasePropulsion::load(std::size_t i) const { return disks_.at(i)->load; }
Scalar CasePropulsion::advanceSpeed(std::size_t i) const { return disks_.at(i)->advanceSpeed; }
std::size_t CasePropulsion::cellsTouched(std::size_t i) const
{
    return disks_.at(i)->distribution.cells.size();
}
Scalar CasePropulsion::capturedThrustFraction(std::size_t i) const
{
    return disks_.at(i)->distribution.capturedThrustFraction;
}
Scalar CasePropulsion::capturedTorqueFraction(std::size_t i) const
{
    return disks_.at(i)->distribution.capturedTorqueFraction;
}

std::vector<std::string> CasePropulsion::describe() const
{
    std::vector<std::string> lines;
    for (const auto& state : disks_) {
        const DiskSpecification& spec = state->spec;
        std::ostringstream s;
        s << std::setprecision(4) << "actuator disk " << spec.name << ": ";
        if (spec.inflow) {
            const OpenWaterTable& table = *spec.loading.table();
            s << "open-water table J " << table.minAdvanceRatio() << " to "
              << table.maxAdvanceRatio() << " (" << table.advanceRatios().size() << " rows"
              << (table.extrapolationAllowed() ? ", extrapolated" : "") << "), D "
              << spec.diameter << " m, n " << spec.revolutionsPerSecond << " 1/s; initial U_a "
              << state->advanceSpeed + 0.0 << " m/s, J " << *state->load.advanceRatio + 0.0 << ": ";
        } else {
            s << "prescribed ";
        }
        s << "T " << state->load.thrust << " N, Q " << state->load.torque << " N m; "
          << state->distribution.cells.size() << " cells, "
          << 100 * state->distribution.capturedThrustFraction << " % of T and "
          << 100 * state->distribution.capturedTorqueFraction << " % of Q inside the mesh; "
          << (spec.frame == DiskFrame::Earth ? "earth frame"
              : body_                        ? "moves with the body"
                                             : "body frame (no moving body)");
        lines.push_back(s.str());
    }
    return lines;
}

std::vector<std::pair<std::string, Scalar>> CasePropulsion::monitorValues() const
{
    std::vector<std::pair<std::string, Scalar>> values;
    for (const auto& state : disks_) {
        const std::string prefix = "disk:" + state->spec.name;
        if (state->spec.inflow) {
            values.emplace_back(prefix + ".J [-]", state->load.advanceRatio.value_or(0));
            values.emplace_back(prefix + ".Ua [m/s]", state->advanceSpeed);
        }
        values.emplace_back(prefix + ".T [N]", state->load.thrust);
        values.emplace_back(prefix + ".Q [N m]", state->load.torque);
    }
    return values;
}

}  // namespace keelson
