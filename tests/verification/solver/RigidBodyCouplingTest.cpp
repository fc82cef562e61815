// Fluid–body coupling (issue 6, items 3–4): a 2D box moved by the loads of the two-phase
// flow, the mesh following it by the Laplacian of eq. (14). Closed-form answers: free fall
// through air, and a half-density box floating at rest at its half-submerged draft.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solver/coupling/RigidBodyCoupling.h"
#include "tests/support/BoxInTankMesh.h"
#include "tests/support/TwoPhaseConditions.h"

using namespace keelson;

namespace {

constexpr Scalar g = 9.81;
constexpr Scalar rhoWater = 1000, rhoAir = 1;

struct Tank {
    test::BoxInTank geometry;
    PolyMesh mesh;
    Tank() : mesh(test::boxInTankMesh(geometry)) {}
    Vec3 bodyCentre() const
    {
        return {0.5 * (geometry.bodyX[0] + geometry.bodyX[1]),
                0.5 * (geometry.bodyY[0] + geometry.bodyY[1]), 0.5 * geometry.thickness};
    }
    Scalar bodyVolume() const
    {
        return (geometry.bodyX[1] - geometry.bodyX[0]) * (geometry.bodyY[1] - geometry.bodyY[0]) *
               geometry.thickness;
    }
};

// Water below `waterline` at rest in hydrostatic balance (p_rgh piecewise constant with
// p_rgh = 0 at the open top, gravity −y); solved, not set, when the reference is used.
TwoPhasePimple makeFlow(const PolyMesh& mesh, Scalar waterline)
{
    VolScalarField alpha("alpha", mesh, 0.0);
    VolVectorField U("U", mesh, Vec3::Zero());
    VolScalarField p("p_rgh", mesh, 0.0);
    for (Label c = 0; c < mesh.nCells(); ++c) {
        if (mesh.cellCentres()[c].y() < waterline) {
            alpha[c] = 1;
            p[c] = g * waterline * (rhoWater - rhoAir);  // reference at y = 0
        }
    }
    const Label body = mesh.findPatch("body"), walls = mesh.findPatch("walls"),
                top = mesh.findPatch("atmosphere");
    alpha.setCondition(body, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(body, std::make_unique<MovingWallVelocityCondition>());
    p.setCondition(body, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    test::setWallAtRest(alpha, U, p, walls);
    alpha.setCondition(top, std::make_unique<InletOutletCondition<Scalar>>(0.0));
    U.setCondition(top, std::make_unique<PressureInletOutletVelocityCondition>());
    p.setCondition(top, std::make_unique<TotalPressureCondition>(0.0));
    test::setEmpty(alpha, U, p, mesh.findPatch("frontAndBack"));
    PimpleSettings settings;
    settings.nOuterCorrectors = 3;
    settings.moveMeshOuterCorrectors = true;
    settings.momentumPredictor = true;
    // p_rgh relative to the waterline, so the load on the body must add ρ g·x_ref back.
    if (waterline > 0) settings.hydrostaticReference = Vec3(0, waterline, 0);
    return TwoPhasePimple(mesh, TwoPhaseMixture({rhoWater, 1e-6}, {rhoAir, 1.48e-5}, 0.0),
                          Vec3(0, -g, 0), settings, std::move(alpha), std::move(U), std::move(p));
}

// A box of density `density`, free to heave only.
RigidBody makeBody(const Tank& tank, Scalar density)
{
    const Scalar mass = density * tank.bodyVolume();
    const Tensor3 inertia = 1e-3 * mass * Tensor3::Identity();
    RigidBodyProperties properties(mass, tank.bodyCentre(), Vec3::Zero(), inertia,
                                   RigidBodyProperties::InertiaReference::centreOfGravity);
    const MotionConstraint heaveOnly(ConstraintFrame::earth, {false, true, false},
                                     ConstraintFrame::earth, {false, false, false});
    RigidBodyState start;
    start.position = tank.bodyCentre();
    RigidBody body(RigidBodyDynamics(properties, heaveOnly, Vec3(0, -g, 0)), start);
    body.setAccelerationRelaxation(0.5);
    return body;
}

MeshMotionSettings laplacianMotion()
{
    MeshMotionSettings s;
    s.mode = MeshMotionSettings::Mode::Laplacian;
    s.diffusivity = MeshMotionSettings::Diffusivity::InverseDistance;
    s.movingPatches = {"body"};
    return s;
}

}  // namespace

TEST(RigidBodyCoupling, FreeFallThroughAirMatchesTheClosedForm)
{
    Tank tank;
    TwoPhasePimple flow = makeFlow(tank.mesh, -1.0);  // air only
    const Scalar density = 500;
    RigidBody body = makeBody(tank, density);
    const MeshMotion motion(tank.mesh, laplacianMotion());
    RigidBodyCoupling coupling(tank.mesh, flow, body, motion, {.bodyPatches = {"body"}});
    const Scalar y0 = body.state().position.y(), dt = 0.005;
    const int steps = 30;
    for (int step = 0; step < steps; ++step) coupling.advance(dt);
    const Scalar t = steps * dt;
    const Scalar drop = y0 - body.state().position.y();
    // Buoyancy of the air reduces gravity by ρ_air/ρ_body; drag and the added mass of air
    // are smaller still (analytic-checks.md: of order ρ_a/ρ_s relative).
    const Scalar expected = 0.5 * g * (1 - rhoAir / density) * t * t;
    std::printf("free fall: drop %.6f m after %.3f s, closed form %.6f m (%.3f %%), body "
                "patch y %.4f..%.4f, %s\n",
                drop, t, expected, 100 * (drop - expected) / expected,
                tank.mesh.faceCentres()[tank.mesh.patches()[0].start].y(),
                body.state().position.y(), coupling.meshQuality().summary().c_str());
    // The tolerance for the free-fall phase: 0.5 %.
    EXPECT_NEAR(drop, expected, 0.005 * expected);
    // The body patch moved with the body: its faces' mean height follows the centre.
    const Patch& bodyPatch = tank.mesh.patches()[tank.mesh.findPatch("body")];
    Scalar meanY = 0;
    for (Label f = bodyPatch.start; f < bodyPatch.start + bodyPatch.size; ++f) {
        meanY += tank.mesh.faceCentres()[f].y() / bodyPatch.size;
    }
    EXPECT_NEAR(meanY, body.state().position.y(), 1e-12);
}

TEST(RigidBodyCoupling, HalfDensityBoxFloatsAtRestAtItsHalfDraft)
{
    Tank tank;
    const Vec3 centre = tank.bodyCentre();
    TwoPhasePimple flow = makeFlow(tank.mesh, centre.y());  // waterline at mid-height
    flow.solveHydrostaticPressure();  // p_rgh for the reference point at the waterline
    // Equilibrium: the body displaces half its volume of water and half of air.
    RigidBody body = makeBody(tank, 0.5 * (rhoWater + rhoAir));
    const MeshMotion motion(tank.mesh, laplacianMotion());
    RigidBodyCoupling coupling(tank.mesh, flow, body, motion, {.bodyPatches = {"body"}});
    const Scalar weight = body.properties().mass() * g;
    std::printf("start: vertical fluid load %.6f N, weight %.6f N\n",
                coupling.lastLoad().force().y(), weight);
    EXPECT_NEAR(coupling.lastLoad().force().y(), weight, 1e-3 * weight);
    Scalar worst = 0;
    for (int step = 0; step < 40; ++step) {
        coupling.advance(0.005);
        worst = std::max(worst, std::abs(body.state().position.y() - centre.y()));
    }
    const Scalar halfHeight = 0.5 * (tank.geometry.bodyY[1] - tank.geometry.bodyY[0]);
    std::printf("floating at rest: max heave excursion %.3e m over 0.2 s (%.3f %% of the "
                "half height), max |U| %.3e m/s\n",
                worst, 100 * worst / halfHeight, [&] {
                    Scalar m = 0;
                    for (const Vec3& u : flow.U().internal()) m = std::max(m, u.norm());
                    return m;
                }());
    // The bound for the floating sphere released at equilibrium: 1 % of R (here
    // the half height).
    EXPECT_LT(worst, 0.01 * halfHeight);
}

TEST(RigidBodyCoupling, AnExtraLoadActsOnTheBody)
{
    // The falling box of the first test held up by an extra load equal to its weight less
    // the air's buoyancy: it must stay where it is (the route a propeller's thrust takes).
    Tank tank;
    TwoPhasePimple flow = makeFlow(tank.mesh, -1.0);
    const Scalar density = 500;
    RigidBody body = makeBody(tank, density);
    const MeshMotion motion(tank.mesh, laplacianMotion());
    RigidBodyCoupling coupling(tank.mesh, flow, body, motion, {.bodyPatches = {"body"}});
    const Scalar support = body.properties().mass() * g * (1 - rhoAir / density);
    int calls = 0;
    coupling.addLoad([&](const RigidBody&) {
        ++calls;
        return RigidBodyLoad{Vec3(0, support, 0), Vec3::Zero()};
    });
    const Scalar y0 = body.state().position.y();
    for (int step = 0; step < 30; ++step) coupling.advance(0.005);
    const Scalar drift = std::abs(body.state().position.y() - y0);
    std::printf("held by an extra load: drift %.3e m in 0.15 s (free fall 0.110 m), %d "
                "evaluations\n",
                drift, calls);
    // Against the 0.11 m of free fall: 0.1 % leaves room for the air's drag and the
    // discrete buoyancy, both of order ρ_air/ρ_body of the weight.
    EXPECT_LT(drift, 1e-3 * 0.110142);
    EXPECT_GE(calls, 30 * 3);  // with the fluid load, every outer corrector
}
