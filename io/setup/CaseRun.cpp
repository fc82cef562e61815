#include "io/setup/CaseRun.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/results/ResultsLayout.h"
#include "io/results/ResultsWriter.h"
#include "io/setup/DampingFromCase.h"
#include "io/setup/InitialAlpha.h"
#include "io/setup/InitialWaterCheck.h"
#include "io/setup/MeshFromCase.h"
#include "io/setup/MonitorPlacement.h"
#include "io/setup/MonitorWriter.h"
#include "io/setup/MotionFromCase.h"
#include "io/setup/PropulsionFromCase.h"
#include "solver/mesh/MeshCheck.h"
#include "solver/meshMotion/BodyPose.h"
#include "solver/rigidBody/EulerAngles.h"

namespace keelson {

namespace {

using nlohmann::json;

Vec3 toVec3(const json& j) { return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()); }

template <class T>
void applyCommon(VolField<T>& field, Label patch, const std::string& type, const json& spec,
                 const std::filesystem::path& file, const std::string& pointer, T zero)
{
    if (type == "empty") {
        field.setCondition(patch, std::make_unique<EmptyCondition<T>>());
    } else if (type == "wedge") {
        field.setCondition(patch, std::make_unique<WedgeCondition<T>>());
    } else if (type == "zeroGradient") {
        field.setCondition(patch, std::make_unique<ZeroGradientCondition<T>>());
    } else {
        (void)spec;
        (void)zero;
        throwCaseSetupError(
            file, pointer,
            "boundary condition type '" + type + "' is not available for " + field.name());
    }
}

Scalar scalarValue(const json& spec, const char* key, Scalar fallback)
{
    return spec.contains(key) ? spec.at(key).get<double>() : fallback;
}

Vec3 vectorValue(const json& spec, const char* key, const Vec3& fallback)
{
    return spec.contains(key) ? toVec3(spec.at(key)) : fallback;
}

void setVelocityCondition(VolVectorField& U, Label patch, const json& spec,
                          const std::filesystem::path& file, const std::string& pointer,
                          PatchType patchType)
{
    const std::string type = spec.at("type").get<std::string>();
    if (type == "noSlip") {
        U.setCondition(patch, std::make_unique<FixedValueCondition<Vec3>>(Vec3::Zero()));
    } else if (type == "fixedValue") {
        U.setCondition(patch, std::make_unique<FixedValueCondition<Vec3>>(
                                  vectorValue(spec, "value", Vec3::Zero())));
    } else if (type == "slip" || type == "symmetry") {
        U.setCondition(patch, std::make_unique<SlipCondition>(type));
    } else if (type == "movingWallVelocity") {
        U.setCondition(patch, std::make_unique<MovingWallVelocityCondition>());
    } else if (type == "inletOutlet") {
        U.setCondition(patch, std::make_unique<InletOutletCondition<Vec3>>(
                                  vectorValue(spec, "inletValue", Vec3::Zero())));
    } else if (type == "pressureInletOutletVelocity") {
        U.setCondition(patch, std::make_unique<PressureInletOutletVelocityCondition>());
    } else {
        applyCommon(U, patch, type, spec, file, pointer, Vec3(Vec3::Zero()));
    }
    if ((type == "empty") != (patchType == PatchType::Empty)) {
        throwCaseSetupError(
            file, pointer,
            "condition '" + type + "' does not match the patch type '" + toString(patchType) + "'");
    }
}

void setPressureCondition(VolScalarField& p, Label patch, const json& spec,
                          const std::filesystem::path& file, const std::string& pointer)
{
    const std::string type = spec.at("type").get<std::string>();
    if (type == "fixedFluxPressure") {
        p.setCondition(patch, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    } else if (type == "totalPressure") {
        p.setCondition(patch, std::make_unique<TotalPressureCondition>(scalarValue(spec, "p0", 0)));
    } else if (type == "fixedValue") {
        p.setCondition(patch, std::make_unique<FixedValueCondition<Scalar>>(scalarValue(spec, "value", 0)));
    } else if (type == "symmetry") {
        p.setCondition(patch, std::make_unique<ZeroGradientCondition<Scalar>>());
    } else {
        applyCommon(p, patch, type, spec, file, pointer, 0.0);
    }
}

void setAlphaCondition(VolScalarField& alpha, Label patch, const json& spec,
                       const std::filesystem::path& file, const std::string& pointer)
{
    const std::string type = spec.at("type").get<std::string>();
    if (type == "fixedValue") {
        alpha.setCondition(patch, std::make_unique<FixedValueCondition<Scalar>>(scalarValue(spec, "value", 0)));
    } else if (type == "inletOutlet") {
        alpha.setCondition(patch, std::make_unique<InletOutletCondition<Scalar>>(
                                      scalarValue(spec, "inletValue", 0)));
    } else if (type == "symmetry") {
        alpha.setCondition(patch, std::make_unique<ZeroGradientCondition<Scalar>>());
    } else {
        applyCommon(alpha, patch, type, spec, file, pointer, 0.0);
    }
}

LinearSolverSettings linearSettings(const json& j, bool final, const std::string& method)
{
    LinearSolverSettings s;
    s.method = j.value("solver", method);
    s.tolerance = final ? j.value("finalTolerance", j.value("tolerance", 1e-7))
                        : j.value("tolerance", 1e-7);
    s.relTol = final ? j.value("finalRelTol", 0.0) : j.value("relTol", 0.0);
    s.maxIterations = j.value("maxIterations", 1000);
    // Multigrid by default: about a tenth of DIC's iterations on the 36,288-cell dam break
    // and half its run time (AggregationMultigrid.h); the schema's default says the same.
    s.preconditioner = j.value("preconditioner", "GAMG");
    return s;
}

PimpleSettings pimpleSettings(const json& solver)
{
    PimpleSettings s;
    s.nOuterCorrectors = solver.value("nOuterCorrectors", 1);
    s.nCorrectors = solver.value("nCorrectors", 3);
    s.nNonOrthogonalCorrectors = solver.value("nNonOrthogonalCorrectors", 0);
    s.momentumPredictor = solver.value("momentumPredictor", false);
    const json schemes = solver.value("schemes", json::object());
    s.ddtScheme = schemes.value("ddt", "Euler");
    s.momentumScheme = convectionSchemeFromString(schemes.value("divU", "linearUpwind"));
    s.gradientScheme = gradientSchemeFromString(schemes.value("gradient", "linear"));
    s.laplacianCorrected = schemes.value("laplacian", "corrected") == "corrected";
    const json pressure = solver.value("pressure", json::object());
    s.pressure = linearSettings(pressure, false, "PCG");
    s.pressureFinal = linearSettings(pressure, true, "PCG");
    const json velocity = solver.value("velocity", json::object());
    s.velocity = linearSettings(velocity, false, "symGaussSeidel");
    const json alpha = solver.value("alpha", json::object());
    s.alpha.nAlphaCorr = alpha.value("nAlphaCorr", 2);
    s.alpha.nAlphaSubCycles = alpha.value("nAlphaSubCycles", 1);
    s.alpha.cAlpha = alpha.value("cAlpha", 1.0);
    s.alpha.nLimiterIter = alpha.value("nLimiterIter", 3);
    s.alpha.semiImplicit = alpha.value("mulesCorrector", false);
    s.alpha.predictorSolver.tolerance = alpha.value("tolerance", 1e-10);
    s.alpha.scheme = convectionSchemeFromString(schemes.value("divAlpha", "vanLeer"));
    return s;
}

TimeControls timeControls(const json& solver)
{
    TimeControls t;
    t.startTime = solver.value("startTime", 0.0);
    t.endTime = solver.value("endTime", 1.0);
    t.deltaT = solver.value("deltaT", 1e-3);
    t.adjustTimeStep = solver.value("adjustTimeStep", true);
    t.maxCo = solver.value("maxCo", 1.0);
    t.maxAlphaCo = solver.value("maxAlphaCo", 1.0);
    t.maxDeltaT = solver.value("maxDeltaT", 1.0);
    if (solver.contains("divergence")) {
        t.divergenceCourant = solver["divergence"].value("maxCourant", t.divergenceCourant);
    }
    return t;
}

// A body that starts away from where it was meshed (/motion/initialDisplacement,
// /motion/initialRotation) takes the mesh to its start pose before any field is set, by
// the same mesh motion that follows it during the run.
void moveMeshToStartPose(PolyMesh& mesh, const MeshMotion& motion, const RigidBody& body,
                         const std::filesystem::path& caseFile,
                         const std::function<void(const std::string&)>& log)
{
    const BodyPose pose = bodyPoseOf(body);
    const Vec3 shift = pose.centre - pose.referenceCentre;
    if (shift.isZero(0) && pose.rotation.isIdentity(0)) return;
    MeshMotionResult moved;
    try {
        moved = motion.pointsFor(pose);
    } catch (const std::exception& e) {
        const char* key =
            shift.isZero(0) ? "/motion/initialRotation" : "/motion/initialDisplacement";
        throwCaseSetupError(
            caseFile, key,
            std::string("the mesh cannot follow the body to its start pose: ") + e.what());
    }
    mesh.movePoints(moved.points, std::move(moved.faces));
    const EulerAngles angles = body.state().eulerAngles();
    const Scalar degree = std::acos(-1.0) / 180.0;
    std::ostringstream line;
    line << "motion: the body starts displaced by (" << shift.x() << ", " << shift.y() << ", "
         << shift.z() << ") m and turned by (" << angles.roll / degree << ", "
         << angles.pitch / degree << ", " << angles.yaw / degree
         << ") deg (roll, pitch, yaw) from where it was meshed; the mesh is moved there ("
         << moved.quality.summary() << ")";
    log(line.str());
}

}  // namespace

void throwCaseSetupError(const std::filesystem::path& caseFile, const std::string& pointer,
                         const std::string& reason)
{
    throw CaseSetupError(caseFile.filename().string() + ": " + pointer + ": " + reason);
}

CaseRun::CaseRun(const nlohmann::json& doc, const std::filesystem::path& caseFile,
                 CaseRunOptions options)
    : options_(std::move(options))
{
    auto log = [this](const std::string& line) {
        if (options_.log) options_.log(line);
    };
    name_ = doc.value("name", caseFile.stem().string());

    // The case format already describes the k-omega SST model (its coefficients, wall
    // treatment, k and omega conditions), but the solver has no turbulence model yet: a
    // case that asks for one is refused rather than run as laminar flow without a word.
    const std::string turbulence = doc.value("/turbulence/model"_json_pointer, "laminar");
    if (turbulence != "laminar") {
        throwCaseSetupError(
            caseFile, "/turbulence/model",
            "the '" + turbulence +
                "' turbulence model is not in this version's solver, which computes "
                "laminar flow only; set it to 'laminar' to run the case without one");
    }

    // Threads: the results are the same for any count (solver/core/ParallelLoops.h).
    const int threads = options_.threads > 0 ? options_.threads
                                             : doc.value("/solver/threads"_json_pointer, 0);
    omp_set_num_threads(threads > 0 ? threads : omp_get_num_procs());

    mesh_ = std::make_unique<PolyMesh>(meshFromCase(doc.at("mesh"), caseFile));
    std::ostringstream summary;
    summary << "mesh: " << mesh_->nCells() << " cells, " << mesh_->nFaces() << " faces, "
            << mesh_->patches().size() << " patches, volume " << mesh_->totalVolume() << " m^3";
    log(summary.str());
    // A broken mesh (open or inverted cells, wrong orientation) is refused before any
    // field is built; warnings (high non-orthogonality, skewness) are logged.
    const MeshCheckReport check = checkMesh(*mesh_);
    if (!check.ok()) {
        throw CaseSetupError(caseFile.filename().string() + ": /mesh: the mesh is broken:\n" +
                             check.summary());
    }
    if (check.hasWarnings()) log(check.summary());

    // The moving body first: if it starts away from its meshed pose, the mesh goes there
    // before the initial conditions are evaluated on it.
    const json& fluids = doc.at("fluids");
    const Vec3 gravity = toVec3(fluids.value("gravity", json::array({0, 0, -9.81})));
    std::optional<BodyFromCase> body;
    if (doc.contains("motion")) {
        body = bodyFromCase(doc.at("motion"), gravity, *mesh_, caseFile);
        body_ = std::move(body->body);
        try {
            meshMotion_ = std::make_unique<MeshMotion>(*mesh_, body->meshMotion);
        } catch (const std::invalid_argument& e) {
            throwCaseSetupError(caseFile, "/motion/meshMotion", e.what());
        }
        moveMeshToStartPose(*mesh_, *meshMotion_, *body_, caseFile, log);
    }

    // Fields and boundary conditions, patch by patch, with each patch named in the case.
    const json& ic = doc.at("initialConditions");
    VolScalarField alpha("alpha", *mesh_, 0.0);
    VolVectorField U("U", *mesh_, toVec3(ic.value("U", json::array({0, 0, 0}))));
    VolScalarField pRgh("p_rgh", *mesh_, ic.value("p_rgh", 0.0));
    try {
        fillInitialAlpha(alpha, ic.value("alpha", json::object()));
    } catch (const std::invalid_argument& e) {
        throwCaseSetupError(caseFile, "/initialConditions/alpha", e.what());
    }

    const json& bcs = doc.at("boundaryConditions");
    for (auto it = bcs.begin(); it != bcs.end(); ++it) {
        if (mesh_->findPatch(it.key()) < 0) {
            std::string names;
            for (const Patch& p : mesh_->patches()) names += (names.empty() ? "" : ", ") + p.name;
            throwCaseSetupError(
                caseFile, "/boundaryConditions/" + it.key(),
                "the mesh has no patch named '" + it.key() + "' (its patches: " + names + ")");
        }
    }
    for (std::size_t i = 0; i < mesh_->patches().size(); ++i) {
        const Patch& patch = mesh_->patches()[i];
        const Label pi = static_cast<Label>(i);
        const std::string pointer = "/boundaryConditions/" + patch.name;
        if (!bcs.contains(patch.name)) {
            throwCaseSetupError(
                caseFile, "/boundaryConditions",
                "patch '" + patch.name + "' of the mesh has no boundary conditions");
        }
        const json& spec = bcs.at(patch.name);
        for (const char* field : {"U", "p_rgh", "alpha"}) {
            if (!spec.contains(field)) {
                throwCaseSetupError(caseFile, pointer,
                                    std::string("missing the condition for field '") + field + "'");
            }
        }
        setVelocityCondition(U, pi, spec["U"], caseFile, pointer + "/U", patch.type);
        setPressureCondition(pRgh, pi, spec["p_rgh"], caseFile, pointer + "/p_rgh");
        setAlphaCondition(alpha, pi, spec["alpha"], caseFile, pointer + "/alpha");
    }

    const FluidProperties water{fluids.at("water").value("density", 1000.0),
                                fluids.at("water").value("kinematicViscosity", 1e-6)};
    const FluidProperties air{fluids.at("air").value("density", 1.0),
                              fluids.at("air").value("kinematicViscosity", 1.48e-5)};
    const json solver = doc.value("solver", json::object());
    PimpleSettings settings = pimpleSettings(solver);
    settings.hydrostaticReference =
        toVec3(fluids.value("hydrostaticReference", json::array({0, 0, 0})));
    model_ = std::make_unique<TwoPhasePimple>(
        *mesh_, TwoPhaseMixture(water, air, fluids.value("surfaceTension", 0.07)), gravity,
        std::move(settings), std::move(alpha), std::move(U), std::move(pRgh));
    if (ic.value("hydrostaticPressure", false)) {
        if (auto warning = unlevelInitialWaterWarning(*mesh_, model_->alpha().internal(), gravity)) {
            log(*warning);
        }
        model_->solveHydrostaticPressure();
        log("initial pressure: hydrostatic for the initial water");
    }
    if (body) {
        try {
            coupling_ = std::make_unique<RigidBodyCoupling>(*mesh_, *model_, *body_,
                                                            *meshMotion_, body->coupling);
        } catch (const std::invalid_argument& e) {
            throwCaseSetupError(caseFile, "/motion/patches", e.what());
        }
        // The body is sub-iterated with the flow: it moves in every outer corrector.
        model_->settings().moveMeshOuterCorrectors = true;
        log("motion: " + body_->dynamics().constraint().describe() + ", mass " +
            std::to_string(body_->properties().mass()) + " kg, mesh " +
            toString(body->meshMotion.mode));
    }
    if (doc.contains("waveDamping")) {
        const json& zones = doc.at("waveDamping");
        model_->setDampingZones(dampingZonesFromCase(zones, caseFile));
        for (std::size_t i = 0; i < zones.size(); ++i) {
            log(describeDampingZone(model_->dampingZones()[i],
                                    zones[i].value("name", std::to_string(i))));
        }
    }
    if (doc.contains("propulsion")) {
        propulsion_ = std::make_unique<CasePropulsion>(
            diskSpecificationsFromCase(doc.at("propulsion"), water.density, caseFile), *model_,
            coupling_ ? &coupling_->body() : nullptr, caseFile);
        propulsion_->install(*model_);
        for (const std::string& line : propulsion_->describe()) log(line);
        if (coupling_) {
            // The propellers on the body push it: the reaction of their body force.
            coupling_->addLoad([this](const RigidBody& body) {
                RigidBodyLoad load;
                for (std::size_t i = 0; i < propulsion_->size(); ++i) {
                    if (propulsion_->specification(i).frame != DiskFrame::Body) continue;
                    const PropellerReaction r = propulsion_->disk(i).reactionOnBody(
                        propulsion_->load(i).thrust, propulsion_->load(i).torque,
                        body.state().position);
                    load += RigidBodyLoad{r.force, r.moment};
                }
                return load;
            });
            log("propulsion: the body-frame disks' thrust and torque act on the body");
        }
    }
    simulation_ = std::make_unique<Simulation>(*model_, timeControls(solver));

    // A monitor outside the mesh is refused here, so that `check` reports it too.
    checkMonitorsInsideMesh(doc.value("monitors", json::object()), *mesh_, caseFile);

    // Outputs.
    const json output = doc.value("output", json::object());
    if (!options_.createOutputs) return;
    resultsDirectory_ = options_.resultsDirectory.empty()
                            ? resolveCasePath(caseFile, output.value("directory", "results"))
                            : options_.resultsDirectory;
    std::filesystem::create_directories(resultsDirectory_);
    saveCase(doc, resultsDirectory_ / (name_ + ".json"));
    outputFields_ = output.value("fields", std::vector<std::string>{"U", "p", "p_rgh", "alpha"});

    std::vector<ProbeMonitor> probes;
    std::vector<LineMonitor> lines;
    const json monitors = doc.value("monitors", json::object());
    for (const json& p : monitors.value("probes", json::array())) {
        const Label cell = nearestCell(*mesh_, toVec3(p.at("location")));
        for (const json& f : p.value("fields", json::array({"p"}))) {
            probes.push_back({p.at("name").get<std::string>(), f.get<std::string>(), cell});
        }
    }
    auto addLines = [&](const char* key, LineMonitor::Kind kind) {
        for (const json& l : monitors.value(key, json::array())) {
            LineMonitor line;
            line.name = l.at("name").get<std::string>();
            line.kind = kind;
            const Vec3 a = toVec3(l.at("start")), b = toVec3(l.at("end"));
            const int n = std::max(2, l.value("points", 100));
            line.length = (b - a).norm();
            VectorList points(static_cast<std::size_t>(n));
            for (int i = 0; i < n; ++i) points[i] = a + (b - a) * (double(i) / (n - 1));
            line.cells = nearestCells(*mesh_, points);
            lines.push_back(std::move(line));
        }
    };
    addLines("gauges", LineMonitor::Kind::Height);
    addLines("fronts", LineMonitor::Kind::Front);
    std::vector<std::string> residuals = {"p_rgh"};
    if (model_->settings().momentumPredictor) residuals.insert(residuals.begin(), "U");
    MonitorWriter::ExtraColumns extraColumns;
    if (coupling_ || propulsion_) {
        extraColumns = [this] {
            std::vector<std::pair<std::string, Scalar>> values;
            if (coupling_) values = bodyMonitorValues(*coupling_);
            if (propulsion_) {
                for (auto& value : propulsion_->monitorValues()) values.push_back(std::move(value));
            }
            return values;
        };
    }
    monitors_ = std::make_unique<MonitorWriter>(
        results::monitorsFile(resultsDirectory_), std::move(probes), std::move(lines), residuals,
        monitors.value("waterVolume", true), std::move(extraColumns));
    simulation_->addCallback("monitors", Schedule::everyStep(),
                             [this](const Simulation&, const StepReport& r) {
                                 monitors_->write(*model_, r);
                             });
    if (options_.writeFields) {
        fields_ = std::make_unique<results::ResultsWriter>(resultsDirectory_, name_, gravity);
        simulation_->addInitialCallback("fields", [this](const Simulation&, const StepReport&) {
            writeFields();
        });
        simulation_->addCallback("fields",
                                 Schedule::everySeconds(output.value("writeInterval", 0.05)),
                                 [this](const Simulation&, const StepReport&) { writeFields(); });
    }
}

CaseRun::~CaseRun() = default;

std::filesystem::path CaseRun::monitorsFile() const
{
    return results::monitorsFile(resultsDirectory_);
}

std::filesystem::path CaseRun::fieldsCollection() const
{
    return results::cellCollectionFile(resultsDirectory_, name_);
}

std::filesystem::path CaseRun::logFile() const { return resultsDirectory_ / "log.txt"; }

void CaseRun::writeFields()
{
    if (!fields_) return;
    const TwoPhasePimple& m = *model_;
    const auto wanted = [this](const char* name) {
        return std::find(outputFields_.begin(), outputFields_.end(), name) != outputFields_.end();
    };
    // Empty patches' values are filled from their cells for the file (VolField.h).
    ScalarList alphaBoundary, pRghBoundary;
    VectorList uBoundary;
    results::FieldSet cells, boundary;
    if (wanted("alpha")) {
        alphaBoundary = m.alpha().boundaryValuesForOutput();
        cells.scalars.push_back({"alpha", &m.alpha().internal()});
        boundary.scalars.push_back({"alpha", &alphaBoundary});
    }
    if (wanted("p_rgh")) {
        pRghBoundary = m.pRgh().boundaryValuesForOutput();
        cells.scalars.push_back({"p_rgh", &m.pRgh().internal()});
        boundary.scalars.push_back({"p_rgh", &pRghBoundary});
    }
    if (wanted("p")) cells.scalars.push_back({"p", &m.p()});
    if (wanted("U")) {
        uBoundary = m.U().boundaryValuesForOutput();
        cells.vectors.push_back({"U", &m.U().internal()});
        boundary.vectors.push_back({"U", &uBoundary});
    }
    // On the walls, the shear the flow puts on them and the y+ of their first cells.
    const bool walls = std::any_of(mesh_->patches().begin(), mesh_->patches().end(),
                                   [](const Patch& p) { return p.type == PatchType::Wall; });
    WallShear shear;
    if (walls) {
        shear = wallShearNow();
        boundary.vectors.push_back({"wallShearStress", &shear.stress});
        boundary.scalars.push_back({"yPlus", &shear.yPlus});
        logWallYPlus(shear);
    }
    fields_->write(simulation_->time(), *mesh_, cells, boundary);
}

WallShear CaseRun::wallShearNow() const
{
    const TwoPhasePimple& m = *model_;
    const ScalarList alphaB = m.alpha().boundaryValues();
    const ScalarList muB = m.mixture().dynamicViscosity(alphaB);
    const ScalarList rhoB = m.mixture().density(alphaB);
    if (coupling_) {
        return computeWallShear(*mesh_, muB, rhoB, m.U().internal(), m.U().boundaryValues(),
                                coupling_->bodyPatches(),
                                coupling_->body().state().earthAngularVelocity());
    }
    return computeWallShear(*mesh_, muB, rhoB, m.U().internal(), m.U().boundaryValues());
}

void CaseRun::logWallYPlus(const WallShear& shear) const
{
    if (!options_.log) return;
    std::ostringstream line;
    line << "y+ at t = " << simulation_->time() << " s (largest):";
    line.precision(3);
    const Label nInternal = mesh_->nInternalFaces();
    const char* separator = " ";
    for (const Patch& patch : mesh_->patches()) {
        if (patch.type != PatchType::Wall || patch.size == 0) continue;
        const auto first = shear.yPlus.begin() + (patch.start - nInternal);
        line << separator << patch.name << " " << *std::max_element(first, first + patch.size);
        separator = ", ";
    }
    options_.log(line.str());
}

}  // namespace keelson
