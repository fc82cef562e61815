// The propulsion section of a case (issue 7 item 3): actuator disks read and checked with
// messages that name the file, the JSON pointer and the reason, the momentum source they
// install, open-water loading from the measured inflow, and disks that follow a body.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/setup/CaseRun.h"
#include "io/setup/PropulsionFromCase.h"
#include "solver/algorithms/TwoPhasePimple.h"
#include "solver/mesh/BlockMesher.h"
#include "solver/rigidBody/RigidBody.h"

using namespace keelson;
using nlohmann::json;

namespace {

const std::filesystem::path kCaseFile = "propeller.json";
constexpr Scalar kWater = 1000.0;

// A closed cube [-L, L]^3 of 16^3 cells, h = 0.02 m: 4 cells across R_P - R_H of the disks
// below, all faces one wall patch with the velocity fixed.
struct Flow {
    std::unique_ptr<PolyMesh> mesh;
    std::unique_ptr<TwoPhasePimple> model;
};

Flow uniformFlow(const Vec3& velocity)
{
    const Scalar L = 0.16;
    BlockMeshDescription d;
    d.vertices = {Vec3(-L, -L, -L), Vec3(L, -L, -L), Vec3(L, L, -L), Vec3(-L, L, -L),
                  Vec3(-L, -L, L),  Vec3(L, -L, L),  Vec3(L, L, L),  Vec3(-L, L, L)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {16, 16, 16}, {1, 1, 1}}};
    d.defaultPatchName = "walls";
    d.defaultPatchType = PatchType::Wall;
    Flow flow;
    flow.mesh = std::make_unique<PolyMesh>(generateBlockMesh(d));
    const PolyMesh& mesh = *flow.mesh;
    VolScalarField alpha("alpha", mesh, 1.0);
    VolVectorField U("U", mesh, velocity);
    VolScalarField p("p_rgh", mesh, 0.0);
    const Label walls = mesh.findPatch("walls");
    alpha.setCondition(walls, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(walls, std::make_unique<FixedValueCondition<Vec3>>(velocity));
    // A fixed pressure keeps the one pressure solve of the installation test well posed and
    // fast; the flow itself does not matter to these tests.
    p.setCondition(walls, std::make_unique<FixedValueCondition<Scalar>>(0.0));
    flow.model = std::make_unique<TwoPhasePimple>(
        mesh, TwoPhaseMixture({kWater, 1e-6}, {1, 1.48e-5}, 0.0), Vec3::Zero(), PimpleSettings{},
        std::move(alpha), std::move(U), std::move(p));
    return flow;
}

json prescribedDisk()
{
    return json::parse(R"({
        "name": "propeller", "centre": [0.01, -0.005, 0.0], "axis": [1, 0.5, 0.2],
        "rotation": "left", "hubRadius": 0.02, "tipRadius": 0.1, "thickness": 0.03,
        "operatingPoint": {"thrust": 12.5, "torque": 0.4}})");
}

// Linear open-water curves; J = U_a / (n D) = 0.3 at U_a = 0.6 m/s with n = 10, D = 0.2.
json openWaterDisk()
{
    return json::parse(R"({
        "name": "prop", "centre": [0, 0, 0], "axis": [1, 0, 0], "rotation": "right",
        "hubRadius": 0.02, "tipRadius": 0.1, "thickness": 0.03,
        "operatingPoint": {
            "openWaterTable": {"J": [0, 0.2, 0.4, 0.6], "KT": [0.3, 0.26, 0.2, 0.12],
                               "KQ": [0.04, 0.036, 0.03, 0.022]},
            "diameter": 0.2, "revolutionsPerSecond": 10,
            "inflow": {"upstreamDistance": 0.1, "length": 0.04}}})");
}

json propulsion(const json& disk) { return json{{"actuatorDisks", json::array({disk})}}; }

std::string setupMessage(const json& disk)
{
    try {
        diskSpecificationsFromCase(propulsion(disk), kWater, kCaseFile);
    } catch (const CaseSetupError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string propulsionMessage(const json& disk, const TwoPhasePimple& model)
{
    try {
        CasePropulsion(diskSpecificationsFromCase(propulsion(disk), kWater, kCaseFile), model,
                       nullptr, kCaseFile);
    } catch (const CaseSetupError& e) {
        return e.what();
    }
    return "(no error)";
}

Vec3 totalForce(const VectorList& forces)
{
    Vec3 sum = Vec3::Zero();
    for (const Vec3& f : forces) sum += f;
    return sum;
}

}  // namespace

TEST(PropulsionFromCase, DiskFromJsonEqualsTheDiskBuiltDirectly)
{
    const std::vector<DiskSpecification> disks =
        diskSpecificationsFromCase(propulsion(prescribedDisk()), kWater, kCaseFile);
    ASSERT_EQ(disks.size(), 1u);
    const DiskSpecification& spec = disks[0];
    EXPECT_EQ(spec.name, "propeller");
    EXPECT_EQ(spec.pointer, "/propulsion/actuatorDisks/0");
    EXPECT_EQ(spec.frame, DiskFrame::Body);  // the schema's default
    EXPECT_TRUE(spec.loading.isPrescribed());
    EXPECT_FALSE(spec.inflow);

    const ActuatorDiskGeometry direct{.centre = Vec3(0.01, -0.005, 0.0),
                                      .axis = Vec3(1, 0.5, 0.2),
                                      .rotation = RotationSense::LeftHanded,
                                      .hubRadius = 0.02,
                                      .tipRadius = 0.1,
                                      .thickness = 0.03};
    EXPECT_EQ(spec.geometry.centre, direct.centre);
    EXPECT_EQ(spec.geometry.axis, direct.axis);
    EXPECT_EQ(spec.geometry.rotation, direct.rotation);
    EXPECT_EQ(spec.geometry.hubRadius, direct.hubRadius);
    EXPECT_EQ(spec.geometry.tipRadius, direct.tipRadius);
    EXPECT_EQ(spec.geometry.thickness, direct.thickness);

    // The same arithmetic on the same mesh: the cell forces agree bit for bit.
    Flow flow = uniformFlow(Vec3::Zero());
    CasePropulsion propulsionSet(disks, *flow.model, nullptr, kCaseFile);
    const VectorList fromCase = propulsionSet.forces(*flow.model);
    const VectorList fromDisk = ActuatorDisk(direct).distribute(*flow.mesh, 12.5, 0.4);
    ASSERT_EQ(fromCase.size(), fromDisk.size());
    for (std::size_t c = 0; c < fromCase.size(); ++c) ASSERT_EQ(fromCase[c], fromDisk[c]) << c;
    EXPECT_EQ(propulsionSet.load(0).thrust, 12.5);
    EXPECT_EQ(propulsionSet.load(0).torque, 0.4);
}

TEST(PropulsionFromCase, GeometryErrorsNameFileJsonPointerAndReason)
{
    json disk = prescribedDisk();
    disk["hubRadius"] = 0.1;
    EXPECT_EQ(setupMessage(disk),
              "propeller.json: /propulsion/actuatorDisks/0/hubRadius: the hub radius 0.1 m must "
              "be at least 0 and below the tip radius 0.1 m");
    disk = prescribedDisk();
    disk["thickness"] = 0;
    EXPECT_EQ(setupMessage(disk),
              "propeller.json: /propulsion/actuatorDisks/0/thickness: the thickness must be "
              "positive, got 0 m");
    disk = prescribedDisk();
    disk["axis"] = {0, 0, 0};
    EXPECT_EQ(setupMessage(disk),
              "propeller.json: /propulsion/actuatorDisks/0/axis: the axis must not be the zero "
              "vector");
    disk = prescribedDisk();
    disk["tipRadius"] = -0.1;
    EXPECT_EQ(setupMessage(disk),
              "propeller.json: /propulsion/actuatorDisks/0/tipRadius: the tip radius must be "
              "positive, got -0.1 m");

    json twice = propulsion(prescribedDisk());
    twice["actuatorDisks"].push_back(prescribedDisk());
    try {
        diskSpecificationsFromCase(twice, kWater, kCaseFile);
        FAIL() << "two disks of one name were accepted";
    } catch (const CaseSetupError& e) {
        EXPECT_STREQ(e.what(),
                     "propeller.json: /propulsion/actuatorDisks/1/name: the name 'propeller' is "
                     "already used at /propulsion/actuatorDisks/0");
    }
}

TEST(PropulsionFromCase, OpenWaterTableErrors)
{
    json disk = openWaterDisk();
    disk["operatingPoint"]["openWaterTable"]["J"] = {0, 0.2, 0.2, 0.6};
    EXPECT_EQ(setupMessage(disk),
              "propeller.json: /propulsion/actuatorDisks/0/operatingPoint/openWaterTable/J/2: "
              "advance ratios must increase strictly: 0.2 follows 0.2");
    disk = openWaterDisk();
    disk["operatingPoint"]["openWaterTable"]["KQ"] = {0.04, 0.036, 0.03};
    EXPECT_EQ(setupMessage(disk),
              "propeller.json: /propulsion/actuatorDisks/0/operatingPoint/openWaterTable/KQ: "
              "has 3 values but J has 4");
    disk = openWaterDisk();
    disk["operatingPoint"].erase("inflow");
    EXPECT_EQ(setupMessage(disk),
              "propeller.json: /propulsion/actuatorDisks/0/operatingPoint: an open-water disk "
              "needs 'inflow', the place where its speed of advance is measured");
    disk = openWaterDisk();
    disk["operatingPoint"]["inflow"]["length"] = 0;
    EXPECT_EQ(setupMessage(disk),
              "propeller.json: /propulsion/actuatorDisks/0/operatingPoint/inflow/length: must be "
              "positive, got 0 m");
}

TEST(PropulsionFromCase, SchemaHasTheNewKeysAndTheirDefaults)
{
    const std::filesystem::path allSections =
        std::filesystem::path(KEELSON_TEST_DATA_DIR) / "cases" / "allSections.json";
    json document = loadCase(allSections);
    const json& disks = document["propulsion"]["actuatorDisks"];
    EXPECT_EQ(disks[0]["frame"], "body");
    EXPECT_EQ(disks[0]["operatingPoint"]["openWaterTable"]["extrapolate"], false);
    EXPECT_EQ(disks[0]["operatingPoint"]["inflow"]["upstreamDistance"], 0.25);

    document["propulsion"]["actuatorDisks"][0]["operatingPoint"].erase("inflow");
    std::vector<CaseProblem> problems = validateCase(document, "kcs.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].message(),
              "kcs.json: /propulsion/actuatorDisks/0/operatingPoint: missing required key "
              "'inflow'");
    document = loadCase(allSections);
    document["propulsion"]["actuatorDisks"][0]["frame"] = "ship";
    problems = validateCase(document, "kcs.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, CaseErrorKind::InvalidValue);
    EXPECT_EQ(problems[0].jsonPointer, "/propulsion/actuatorDisks/0/frame");
}

TEST(PropulsionFromCase, InstalledSourceIntegratesToThrustAlongMinusAxis)
{
    Flow flow = uniformFlow(Vec3::Zero());
    json second = prescribedDisk();
    second["name"] = "thruster";
    second["centre"] = {-0.05, 0.04, 0.03};
    second["axis"] = {0, 0, 1};
    second["tipRadius"] = 0.06;
    second["operatingPoint"] = {{"thrust", 3.0}, {"torque", 0.05}};
    json section = propulsion(prescribedDisk());
    section["actuatorDisks"].push_back(second);
    CasePropulsion disks(diskSpecificationsFromCase(section, kWater, kCaseFile), *flow.model,
                         nullptr, kCaseFile);
    disks.install(*flow.model);
    flow.model->advance(1e-3);
    const VectorList& applied = flow.model->momentumSourceForces();
    ASSERT_EQ(static_cast<Label>(applied.size()), flow.mesh->nCells());

    // All disks summed: the model receives the sum of the two distributions.
    VectorList expected(applied.size(), Vec3::Zero());
    for (std::size_t i = 0; i < disks.size(); ++i) {
        const VectorList one = disks.disk(i).distribute(*flow.mesh, disks.load(i).thrust,
                                                        disks.load(i).torque);
        for (std::size_t c = 0; c < one.size(); ++c) expected[c] += one[c];
    }
    Scalar largest = 0, deviation = 0;
    for (std::size_t c = 0; c < applied.size(); ++c) {
        largest = std::max(largest, expected[c].norm());
        deviation = std::max(deviation, (applied[c] - expected[c]).norm());
    }
    EXPECT_LE(deviation, 1e-14 * largest);  // the same sums, in another order

    // One disk alone: the cells receive -T along the axis, and the torque about the axis in
    // the sense of rotation (left-handed: along -axis), with the cell centres as lever arms.
    CasePropulsion single(diskSpecificationsFromCase(propulsion(prescribedDisk()), kWater,
                                                     kCaseFile),
                          *flow.model, nullptr, kCaseFile);
    const VectorList forces = single.forces(*flow.model);
    const Vec3 axis = Vec3(1, 0.5, 0.2).normalized();
    const Vec3 centre(0.01, -0.005, 0.0);
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    for (Label c = 0; c < flow.mesh->nCells(); ++c) {
        force += forces[c];
        moment += (flow.mesh->cellCentres()[c] - centre).cross(forces[c]);
    }
    const Scalar T = 12.5, Q = 0.4;
    std::printf("disk on 16^3 cells: %zu cells touched, captured T %.8f, Q %.8f; "
                "|F + T a|/T %.2e, torque about the axis %.6f N m (Q %.3f)\n",
                single.cellsTouched(0), single.capturedThrustFraction(0),
                single.capturedTorqueFraction(0), (force + T * axis).norm() / T,
                -moment.dot(axis), Q);
    // The disk lies inside the cube: the whole quadrature, 1 to below 1e-5.
    EXPECT_NEAR(single.capturedThrustFraction(0), 1.0, 1e-5);
    // The quadrature returns T to below 1e-5 relative (ActuatorDiskDistribution.h); the
    // in-plane parts of the swirl cancel to the same order.
    EXPECT_LT((force + T * axis).norm(), 1e-5 * T);
    // Cell-centre lever arms: 8e-4 relative with 4 cells across R_P - R_H on an aligned
    // disk (ActuatorDiskDistribution.h); 1.4e-4 measured for this oblique one.
    EXPECT_NEAR(-moment.dot(axis), Q, 8e-4 * Q);
}

TEST(PropulsionFromCase, OpenWaterLoadFromTheMeasuredInflow)
{
    // The ship advances along +x into water that comes at 0.6 m/s: U_a = 0.6 m/s, J = 0.3,
    // K_T = 0.23, K_Q = 0.033 (halfway between the rows at 0.2 and 0.4).
    Flow flow = uniformFlow(Vec3(-0.6, 0, 0));
    CasePropulsion disks(diskSpecificationsFromCase(propulsion(openWaterDisk()), kWater,
                                                    kCaseFile),
                         *flow.model, nullptr, kCaseFile);
    const Scalar n = 10, D = 0.2;
    const Scalar T = kWater * n * n * std::pow(D, 4) * 0.23;
    const Scalar Q = kWater * n * n * std::pow(D, 5) * 0.033;
    EXPECT_NEAR(disks.advanceSpeed(0), 0.6, 1e-14);
    EXPECT_NEAR(*disks.load(0).advanceRatio, 0.3, 1e-14);
    EXPECT_NEAR(disks.load(0).thrust, T, 1e-12 * T);
    EXPECT_NEAR(disks.load(0).torque, Q, 1e-12 * Q);

    const auto values = disks.monitorValues();
    ASSERT_EQ(values.size(), 4u);
    EXPECT_EQ(values[0].first, "disk:prop.J [-]");
    EXPECT_EQ(values[1].first, "disk:prop.Ua [m/s]");
    EXPECT_EQ(values[2].first, "disk:prop.T [N]");
    EXPECT_EQ(values[3].first, "disk:prop.Q [N m]");
    EXPECT_NEAR(values[0].second, 0.3, 1e-14);
    EXPECT_NEAR(values[2].second, T, 1e-12 * T);

    const std::vector<std::string> log = disks.describe();
    ASSERT_EQ(log.size(), 1u);
    EXPECT_EQ(log[0],
              "actuator disk prop: open-water table J 0 to 0.6 (4 rows), D 0.2 m, n 10 1/s; "
              "initial U_a 0.6 m/s, J 0.3: T 36.8 N, Q 1.056 N m; " +
                  std::to_string(disks.cellsTouched(0)) +
                  " cells, 100 % of T and 100 % of Q inside the mesh; body frame (no moving "
                  "body)");

    // A prescribed disk reports T and Q only.
    CasePropulsion prescribed(diskSpecificationsFromCase(propulsion(prescribedDisk()), kWater,
                                                         kCaseFile),
                              *flow.model, nullptr, kCaseFile);
    const auto fixed = prescribed.monitorValues();
    ASSERT_EQ(fixed.size(), 2u);
    EXPECT_EQ(fixed[0], (std::pair<std::string, Scalar>("disk:propeller.T [N]", 12.5)));
    EXPECT_EQ(fixed[1], (std::pair<std::string, Scalar>("disk:propeller.Q [N m]", 0.4)));
}

TEST(PropulsionFromCase, OpenWaterErrorsAtSetupAndDuringTheRun)
{
    Flow flow = uniformFlow(Vec3(-0.6, 0, 0));
    json disk = openWaterDisk();
    disk["operatingPoint"]["inflow"]["upstreamDistance"] = 0.5;
    EXPECT_EQ(propulsionMessage(disk, *flow.model),
              "propeller.json: /propulsion/actuatorDisks/0/operatingPoint/inflow: no cell centre "
              "lies in the inflow volume (a cylinder of radius 0.1 m and length 0.04 m centred "
              "at (0.5, 0, 0) m); make it longer or move it into the mesh");
    disk = openWaterDisk();
    disk["centre"] = {1, 0, 0};
    EXPECT_EQ(propulsionMessage(disk, *flow.model),
              "propeller.json: /propulsion/actuatorDisks/0/centre: the disk touches no cell of "
              "the mesh (centre (1, 0, 0) m)");

    // 1.4 m/s: J = 0.7 beyond the last row.
    Flow fast = uniformFlow(Vec3(-1.4, 0, 0));
    EXPECT_EQ(propulsionMessage(openWaterDisk(), *fast.model),
              "propeller.json: /propulsion/actuatorDisks/0/operatingPoint/openWaterTable: J = 0.7 "
              "(U_a = 1.4 m/s in the initial flow) is outside the table's range [0, 0.6]; extend "
              "the table or set \"extrapolate\": true");
    disk = openWaterDisk();
    disk["operatingPoint"]["openWaterTable"]["extrapolate"] = true;
    CasePropulsion extrapolated(diskSpecificationsFromCase(propulsion(disk), kWater, kCaseFile),
                                *fast.model, nullptr, kCaseFile);
    // The last segment extended: K_T(0.7) = 0.12 - 0.4 (0.1) = 0.08.
    EXPECT_NEAR(extrapolated.load(0).thrust, kWater * 100 * std::pow(0.2, 4) * 0.08, 1e-10);

    // Set up in range, then the flow speeds up beyond the table.
    CasePropulsion inRange(diskSpecificationsFromCase(propulsion(openWaterDisk()), kWater,
                                                      kCaseFile),
                           *flow.model, nullptr, kCaseFile);
    try {
        inRange.forces(*fast.model);
        FAIL() << "a J beyond the table was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(),
                     "propeller.json: /propulsion/actuatorDisks/0/operatingPoint/openWaterTable: "
                     "J = 0.7 (U_a = 1.4 m/s) is outside the table's range [0, 0.6]; extend the "
                     "table or set \"extrapolate\": true");
    }
}

TEST(PropulsionFromCase, BodyFrameDiskFollowsThePoseAndAdvancesWithTheBody)
{
    // A body whose reference centre of rotation is (0.02, 0, 0), displaced and turned by 25
    // degrees about an oblique axis, moving at v1 = (0.6, 0.3, 0) m/s in body axes through
    // water at rest.
    const RigidBodyProperties properties(5.0, Vec3(0.02, 0, 0), Vec3::Zero(),
                                         RigidBodyProperties::inertiaTensor(1, 1, 1, 0, 0, 0),
                                         RigidBodyProperties::InertiaReference::centreOfGravity);
    RigidBodyState state;
    state.position = Vec3(0.03, -0.01, 0.015);
    state.orientation =
        UnitQuaternion::fromAxisAngle(Vec3(0.2, 0.3, 1).normalized(), 25 * std::numbers::pi / 180);
    state.linearVelocity = Vec3(0.6, 0.3, 0);
    const RigidBody body(RigidBodyDynamics(properties, MotionConstraint::allFree(), Vec3::Zero()),
                         state);
    const Tensor3 R = body.rotation();

    Flow flow = uniformFlow(Vec3::Zero());
    json earth = prescribedDisk();
    earth["name"] = "fixed";
    earth["frame"] = "earth";
    json section = propulsion(openWaterDisk());
    section["actuatorDisks"].push_back(earth);
    CasePropulsion disks(diskSpecificationsFromCase(section, kWater, kCaseFile), *flow.model,
                         &body, kCaseFile);

    // The body disk sits where the body carries its reference centre, turned with it.
    EXPECT_LT((disks.disk(0).centre() - body.transformReferencePoint(Vec3::Zero())).norm(),
              1e-15);
    EXPECT_LT((disks.disk(0).axis() - R * Vec3::UnitX()).norm(), 1e-15);
    // Water at rest seen from the disk comes at -R v1: U_a = v1 . a_body = 0.6 m/s.
    EXPECT_NEAR(disks.advanceSpeed(0), 0.6, 1e-14);
    // The earth disk stays.
    EXPECT_EQ(disks.disk(1).centre(), Vec3(0.01, -0.005, 0.0));

    // The total force of the body disk turns with the body: -T R a_ref.
    const VectorList bodyForces =
        disks.disk(0).distribute(*flow.mesh, disks.load(0).thrust, disks.load(0).torque);
    const Scalar T = disks.load(0).thrust;
    EXPECT_LT((totalForce(bodyForces) + T * (R * Vec3::UnitX())).norm(), 1e-5 * T);
    // Both together: the installed sum.
    const Vec3 fixedForce = -12.5 * Vec3(1, 0.5, 0.2).normalized();
    EXPECT_LT((totalForce(disks.forces(*flow.model)) - totalForce(bodyForces) - fixedForce).norm(),
              1e-5 * (T + 12.5));
    EXPECT_EQ(disks.describe()[0].substr(disks.describe()[0].size() - 19), "moves with the body");
}
