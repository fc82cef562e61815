// A body force on the fluid (the actuator disk's route into the flow, issue 7) enters the
// momentum equation and, through H/A, the pressure equation.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solver/algorithms/TwoPhasePimple.h"
#include "solver/mesh/BlockMesher.h"
#include "tests/support/TwoPhaseConditions.h"

using namespace keelson;

namespace {

struct Channel {
    PolyMesh mesh;
    Label inlet, outlet, walls, frontAndBack;
};

Channel channel()
{
    BlockMeshDescription d;
    d.vertices = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0),
                  Vec3(0, 0, 0.1), Vec3(2, 0, 0.1), Vec3(2, 1, 0.1), Vec3(0, 1, 0.1)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {20, 10, 1}, {1, 1, 1}}};
    d.patches = {{"inlet", PatchType::Patch, {{0, 4, 7, 3}}},
                 {"outlet", PatchType::Patch, {{1, 2, 6, 5}}},
                 {"walls", PatchType::Wall, {{0, 1, 5, 4}, {3, 7, 6, 2}}}};
    d.defaultPatchName = "frontAndBack";
    Channel c{generateBlockMesh(d), 0, 0, 0, 0};
    c.inlet = c.mesh.findPatch("inlet");
    c.outlet = c.mesh.findPatch("outlet");
    c.walls = c.mesh.findPatch("walls");
    c.frontAndBack = c.mesh.findPatch("frontAndBack");
    return c;
}

}  // namespace

TEST(MomentumSource, ForceOfABandIsTakenByThePressureJump)
{
    // A uniform force density f along the flow in the band 0.8 m < x < 1.2 m of a slip
    // channel with uniform inflow (like a disk, away from the boundaries): continuity keeps
    // the flux uniform, so the momentum balance of any control volume across the band is
    // p_up − p_down = −f Δ (the force pushes the fluid downstream against a pressure rise).
    const Channel ch = channel();
    const PolyMesh& mesh = ch.mesh;
    const Vec3 u0(1, 0, 0);
    VolScalarField alpha("alpha", mesh, 1.0);
    VolVectorField U("U", mesh, u0);
    VolScalarField p("p_rgh", mesh, 0.0);
    alpha.setCondition(ch.inlet, std::make_unique<FixedValueCondition<Scalar>>(1.0));
    U.setCondition(ch.inlet, std::make_unique<FixedValueCondition<Vec3>>(u0));
    p.setCondition(ch.inlet, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    alpha.setCondition(ch.outlet, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(ch.outlet, std::make_unique<ZeroGradientCondition<Vec3>>());
    p.setCondition(ch.outlet, std::make_unique<FixedValueCondition<Scalar>>(0.0));
    alpha.setCondition(ch.walls, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(ch.walls, std::make_unique<SlipCondition>());
    p.setCondition(ch.walls, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    test::setEmpty(alpha, U, p, ch.frontAndBack);
    PimpleSettings settings;
    settings.nOuterCorrectors = 2;
    settings.pressure.tolerance = settings.pressureFinal.tolerance = 1e-12;
    TwoPhasePimple model(mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.0), Vec3::Zero(),
                         settings, std::move(alpha), std::move(U), std::move(p));
    const Scalar f = 50.0, bandStart = 0.8, bandEnd = 1.2;  // N/m³ along +x; m
    int evaluations = 0;
    model.setMomentumSource([&](const TwoPhasePimple& m) {
        ++evaluations;
        VectorList force(m.mesh().nCells(), Vec3::Zero());
        for (Label c = 0; c < m.mesh().nCells(); ++c) {
            const Scalar x = m.mesh().cellCentres()[c].x();
            if (x > bandStart && x < bandEnd) force[c].x() = f * m.mesh().cellVolumes()[c];
        }
        return force;
    });
    const int steps = 20;
    for (int step = 0; step < steps; ++step) model.advance(0.02);
    EXPECT_EQ(evaluations, steps * settings.nOuterCorrectors);  // once per outer corrector

    // The exact pressure: −f Δ upstream, rising linearly through the band to 0 downstream.
    auto exactPressure = [&](Scalar x) {
        return -f * std::clamp(bandEnd - x, 0.0, bandEnd - bandStart);
    };
    double fluxDeviation = 0, pressureDeviation = 0, velocityDeviation = 0;
    // The flux holds the faces up to the empty front and back, which have none.
    ASSERT_EQ(static_cast<Label>(model.phi().size()), mesh.nFacesWithValues());
    for (Label face = 0; face < mesh.nFacesWithValues(); ++face) {
        fluxDeviation = std::max(fluxDeviation,
                                 std::abs(model.phi()[face] - u0.dot(mesh.faceAreas()[face])));
    }
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Scalar exact = exactPressure(mesh.cellCentres()[c].x());
        pressureDeviation = std::max(pressureDeviation, std::abs(model.pRgh()[c] - exact));
        velocityDeviation = std::max(velocityDeviation, (model.U()[c] - u0).norm());
    }
    std::printf("band force: flux deviation %.3e m3/s, max |U - U0| %.3e m/s, "
                "max |p - p_exact| %.3e Pa (jump %.1f Pa)\n",
                fluxDeviation, velocityDeviation, pressureDeviation, f * (bandEnd - bandStart));
    // Exact in exact arithmetic: the force density enters on faces, where the pressure
    // gradient balances it face by face (f on faces inside the band, f/2 on its edges, which
    // is also what the linear profile gives between the cell centres). The bounds allow the
    // 1e-12 pressure tolerance (measured 1.6e-9 m/s, 1.5e-6 Pa); a cell-centred force instead leaves a velocity error of about
    // 0.25 f Δt/ρ at the band's edges (2.5e-4 m/s here) and 1 % of the jump downstream.
    EXPECT_LT(fluxDeviation, 1e-10);
    EXPECT_LT(velocityDeviation, 1e-8);
    EXPECT_LT(pressureDeviation, 1e-5);
}

TEST(MomentumSource, WrongSizeIsAClearError)
{
    const Channel ch = channel();
    VolScalarField alpha("alpha", ch.mesh, 1.0);
    VolVectorField U("U", ch.mesh, Vec3::Zero());
    VolScalarField p("p_rgh", ch.mesh, 0.0);
    for (Label patch : {ch.inlet, ch.outlet, ch.walls}) {
        alpha.setCondition(patch, std::make_unique<ZeroGradientCondition<Scalar>>());
        U.setCondition(patch, std::make_unique<FixedValueCondition<Vec3>>(Vec3::Zero()));
        p.setCondition(patch, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    }
    test::setEmpty(alpha, U, p, ch.frontAndBack);
    TwoPhasePimple model(ch.mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.0), Vec3::Zero(),
                         PimpleSettings{}, std::move(alpha), std::move(U), std::move(p));
    model.setMomentumSource([](const TwoPhasePimple&) { return VectorList(3, Vec3::Zero()); });
    try {
        model.advance(0.01);
        FAIL() << "a source of the wrong size was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("3 cell forces for 200 cells"), std::string::npos)
            << e.what();
    }
}
