// States the two-phase solver must hold exactly (issue 3, verification): a stationary
// hydrostatic column stays at rest, and a uniform flow stays uniform.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solver/algorithms/TwoPhasePimple.h"
#include "tests/support/TwoPhaseConditions.h"
#include "tests/support/UnitSquareMesh.h"

using namespace keelson;
using keelson::test::setEmpty;

namespace {

double maxSpeed(const TwoPhasePimple& model)
{
    double m = 0;
    for (const Vec3& u : model.U().internal()) m = std::max(m, u.norm());
    return m;
}

}  // namespace

TEST(TwoPhaseEquilibrium, HydrostaticColumnStaysAtRest)
{
    // Closed 1 m square box, water below y = 0.5 (on a face row), air above; the p_rgh
    // formulation balances the buoyancy flux and the pressure flux face by face.
    PolyMesh mesh = test::unitSquareMesh(20);
    VolScalarField alpha("alpha", mesh, 0.0);
    VolVectorField U("U", mesh, Vec3::Zero());
    VolScalarField p("p_rgh", mesh, 0.0);
    for (Label c = 0; c < mesh.nCells(); ++c) alpha[c] = mesh.cellCentres()[c].y() < 0.5 ? 1 : 0;
    const Label sides = mesh.findPatch("sides");
    test::setWallAtRest(alpha, U, p, sides);
    setEmpty(alpha, U, p, mesh.findPatch("frontAndBack"));
    PimpleSettings settings;
    settings.pressureFinal.tolerance = 1e-12;
    settings.pressure.tolerance = 1e-12;
    TwoPhasePimple model(mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.07),
                         Vec3(0, -9.81, 0), settings, std::move(alpha), std::move(U), std::move(p));
    const double v0 = model.waterVolume();
    for (int step = 0; step < 100; ++step) model.advance(1e-3);
    // Spurious velocity bound 1e-6 m/s (a displacement below 1e-7 m over the 0.1 s run).
    // Measured 6.0e-8 m/s: the surface-tension curvature of the flat interface is not
    // exactly zero in the wall cells; gravity alone is balanced face by face.
    const double speed = maxSpeed(model);
    std::printf("max spurious speed after 100 steps: %.3e m/s\n", speed);
    EXPECT_LT(speed, 1e-6);
    EXPECT_NEAR(model.waterVolume(), v0, 1e-12 * v0);
}

TEST(TwoPhaseEquilibrium, HydrostaticInitialisationHoldsTheWaterAtRest)
{
    // The same column started from p_rgh = 0 everywhere: the initialisation must find the
    // hydrostatic p_rgh, piecewise constant with the jump g·h_surface (ρ_w − ρ_a) across the
    // interface; the level is that of the reference cell (the box is closed).
    PolyMesh mesh = test::unitSquareMesh(20);
    VolScalarField alpha("alpha", mesh, 0.0);
    VolVectorField U("U", mesh, Vec3::Zero());
    VolScalarField p("p_rgh", mesh, 0.0);
    for (Label c = 0; c < mesh.nCells(); ++c) alpha[c] = mesh.cellCentres()[c].y() < 0.5 ? 1 : 0;
    const Label sides = mesh.findPatch("sides");
    test::setWallAtRest(alpha, U, p, sides);
    setEmpty(alpha, U, p, mesh.findPatch("frontAndBack"));
    PimpleSettings settings;
    settings.pressureFinal.tolerance = settings.pressure.tolerance = 1e-12;
    // Closed box: p_rgh is fixed by the reference cell 0 (in the water) at the expected level.
    settings.pressureReferenceValue = 9.81 * 0.5 * 999;
    TwoPhasePimple model(mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.0),
                         Vec3(0, -9.81, 0), settings, std::move(alpha), std::move(U), std::move(p));
    model.solveHydrostaticPressure();
    double worst = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const double expected = mesh.cellCentres()[c].y() < 0.5 ? 9.81 * 0.5 * 999 : 0.0;
        worst = std::max(worst, std::abs(model.pRgh()[c] - expected));
    }
    for (int step = 0; step < 20; ++step) model.advance(1e-3);
    std::printf("hydrostatic initialisation: max |p_rgh - exact| %.3e Pa; max speed after 20 "
                "steps %.3e m/s\n",
                worst, maxSpeed(model));
    // Exact face by face (a flat interface on a face row); 1e-6 Pa allows the solver
    // tolerance over the 4.9 kPa range. Without it the first step accelerates the column.
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT(maxSpeed(model), 1e-9);
}

TEST(TwoPhaseEquilibrium, UniformFlowStaysUniform)
{
    // Water everywhere moving at 1 m/s in x through a channel with slip walls; no gravity.
    BlockMeshDescription d;
    d.vertices = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0),
                  Vec3(0, 0, 0.1), Vec3(2, 0, 0.1), Vec3(2, 1, 0.1), Vec3(0, 1, 0.1)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {20, 10, 1}, {2, 1, 1}}};
    d.patches = {{"inlet", PatchType::Patch, {{0, 4, 7, 3}}},
                 {"outlet", PatchType::Patch, {{1, 2, 6, 5}}},
                 {"walls", PatchType::Wall, {{0, 1, 5, 4}, {3, 7, 6, 2}}}};
    d.defaultPatchName = "frontAndBack";
    PolyMesh mesh = generateBlockMesh(d);
    const Vec3 u0(1, 0, 0);
    VolScalarField alpha("alpha", mesh, 1.0);
    VolVectorField U("U", mesh, u0);
    VolScalarField p("p_rgh", mesh, 0.0);
    const Label inlet = mesh.findPatch("inlet"), outlet = mesh.findPatch("outlet"),
                walls = mesh.findPatch("walls");
    alpha.setCondition(inlet, std::make_unique<FixedValueCondition<Scalar>>(1.0));
    U.setCondition(inlet, std::make_unique<FixedValueCondition<Vec3>>(u0));
    p.setCondition(inlet, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    alpha.setCondition(outlet, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(outlet, std::make_unique<ZeroGradientCondition<Vec3>>());
    p.setCondition(outlet, std::make_unique<FixedValueCondition<Scalar>>(0.0));
    alpha.setCondition(walls, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(walls, std::make_unique<SlipCondition>());
    p.setCondition(walls, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    setEmpty(alpha, U, p, mesh.findPatch("frontAndBack"));
    PimpleSettings settings;
    settings.momentumPredictor = true;
    TwoPhasePimple model(mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.0), Vec3::Zero(),
                         settings, std::move(alpha), std::move(U), std::move(p));
    for (int step = 0; step < 20; ++step) model.advance(0.01);
    double deviation = 0, pressure = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        deviation = std::max(deviation, (model.U()[c] - u0).norm());
        pressure = std::max(pressure, std::abs(model.pRgh()[c]));
    }
    std::printf("uniform flow: max |U - U0| %.3e m/s, max |p_rgh| %.3e Pa\n", deviation, pressure);
    // Exact in exact arithmetic; 1e-10 m/s allows round-off and solver tolerances.
    EXPECT_LT(deviation, 1e-10);
}

TEST(TwoPhaseEquilibrium, NoFluxCrossesASymmetryPlaneWithAZeroGradientPressure)
{
    // Water enters on the left at 1 m/s and leaves through the top; the right side is a
    // symmetry plane with p_rgh zeroGradient (as the case file's "symmetry" sets it). The
    // flow turns against that plane, which must let nothing through.
    BlockMeshDescription d;
    d.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
                  Vec3(0, 0, 0.1), Vec3(1, 0, 0.1), Vec3(1, 1, 0.1), Vec3(0, 1, 0.1)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {12, 12, 1}, {1, 1, 1}}};
    d.patches = {{"inlet", PatchType::Patch, {{0, 4, 7, 3}}},
                 {"top", PatchType::Patch, {{3, 7, 6, 2}}},
                 {"symmetryPlane", PatchType::Symmetry, {{1, 2, 6, 5}}},
                 {"bottom", PatchType::Wall, {{0, 1, 5, 4}}}};
    d.defaultPatchName = "frontAndBack";
    PolyMesh box = generateBlockMesh(d);
    VolScalarField a("alpha", box, 1.0);
    VolVectorField u("U", box, Vec3::Zero());
    VolScalarField pr("p_rgh", box, 0.0);
    const Label inlet = box.findPatch("inlet"), top = box.findPatch("top"),
                sym = box.findPatch("symmetryPlane"), bottom = box.findPatch("bottom");
    for (Label patch : {inlet, top, sym, bottom}) {
        a.setCondition(patch, std::make_unique<ZeroGradientCondition<Scalar>>());
    }
    u.setCondition(inlet, std::make_unique<FixedValueCondition<Vec3>>(Vec3(1, 0, 0)));
    pr.setCondition(inlet, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    u.setCondition(top, std::make_unique<ZeroGradientCondition<Vec3>>());
    pr.setCondition(top, std::make_unique<FixedValueCondition<Scalar>>(0.0));
    u.setCondition(sym, std::make_unique<SlipCondition>("symmetry"));
    pr.setCondition(sym, std::make_unique<ZeroGradientCondition<Scalar>>());
    u.setCondition(bottom, std::make_unique<SlipCondition>("slip"));
    pr.setCondition(bottom, std::make_unique<ZeroGradientCondition<Scalar>>());
    setEmpty(a, u, pr, box.findPatch("frontAndBack"));
    PimpleSettings settings;
    settings.momentumPredictor = true;
    TwoPhasePimple model(box, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.0), Vec3::Zero(),
                         settings, std::move(a), std::move(u), std::move(pr));
    for (int step = 0; step < 10; ++step) model.advance(0.01);
    double leak = 0, throughTop = 0;
    for (Label patch : {sym, bottom}) {
        const Patch& pp = box.patches()[patch];
        for (Label f = pp.start; f < pp.start + pp.size; ++f) leak += std::abs(model.phi()[f]);
    }
    const Patch& pt = box.patches()[top];
    for (Label f = pt.start; f < pt.start + pt.size; ++f) throughTop += model.phi()[f];
    std::printf("flux through the symmetry and slip planes %.3e m3/s; out of the top %.6f m3/s "
                "(in: 0.1)\n",
                leak, throughTop);
    EXPECT_LT(leak, 1e-14);                      // exactly none, up to round-off
    EXPECT_NEAR(throughTop, 0.1, 1e-9);          // all of it leaves through the top
}
