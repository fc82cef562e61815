// The two-phase solver on a moving mesh (issue 6, item 4): with fluxes relative to the
// moving faces and each time level's own cell volumes, space conservation holds, so a
// uniform state stays uniform on a deforming mesh to round-off, and a two-phase field in a
// box that translates with its fluid is carried along unchanged (Galilean invariance).
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "solver/algorithms/TwoPhasePimple.h"
#include "tests/support/TwoPhaseConditions.h"
#include "tests/support/UnitSquareMesh.h"

using namespace keelson;
using keelson::test::setEmpty;

namespace {

const double pi = std::acos(-1.0);

// Interior points of the unit square displaced in-plane by a smooth field that vanishes
// on the boundary, with amplitude a(t) = 0.03 sin(2π t / 0.1): the cells stretch, shear and
// return, the walls stay put.
VectorList deformedPoints(const VectorList& reference, double time)
{
    const double a = 0.03 * std::sin(2 * pi * time / 0.1);
    VectorList points = reference;
    for (Vec3& p : points) {
        const double s = std::sin(pi * p.x()) * std::sin(pi * p.y());
        p.x() += a * s * std::cos(pi * p.y());
        p.y() += a * s * std::sin(2 * pi * p.x());
    }
    return points;
}

struct Deviation {
    double alpha = 0, velocity = 0;
};

// With `trialMoves` the mesh moves in every outer corrector, through trial positions
// short of the final one, as a body sub-iterated with the flow moves it.
void uniformStateOnDeformingMesh(const std::string& ddtScheme, bool trialMoves = false)
{
    PolyMesh mesh = test::unitSquareMesh(16);
    const VectorList reference = mesh.points();
    const double alpha0 = 0.3;  // inside (0, 1), so no bound is active
    VolScalarField alpha("alpha", mesh, alpha0);
    VolVectorField U("U", mesh, Vec3::Zero());
    VolScalarField p("p_rgh", mesh, 0.0);
    const Label sides = mesh.findPatch("sides");
    test::setWallAtRest(alpha, U, p, sides);
    setEmpty(alpha, U, p, mesh.findPatch("frontAndBack"));
    PimpleSettings settings;
    settings.ddtScheme = ddtScheme;
    settings.nOuterCorrectors = trialMoves ? 3 : 2;
    settings.moveMeshOuterCorrectors = trialMoves;
    settings.pressure.tolerance = settings.pressureFinal.tolerance = 1e-13;
    TwoPhasePimple model(mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.07),
                         Vec3(0, -9.81, 0), settings, std::move(alpha), std::move(U), std::move(p));
    double time = 0;
    model.setMeshMover([&](Scalar deltaT, int outer) {
        if (outer == 0) time += deltaT;
        const double lag = trialMoves ? 0.4 * (2 - outer) * deltaT : 0.0;
        return mesh.movePoints(deformedPoints(reference, time - lag));
    });
    const double totalVolume = mesh.totalVolume();
    Deviation worst;
    // Varying steps, so the backward scheme's variable-step coefficients are exercised.
    for (int step = 0; step < 30; ++step) {
        model.advance(step % 3 == 0 ? 2e-3 : 3e-3);
        for (Label c = 0; c < mesh.nCells(); ++c) {
            worst.alpha = std::max(worst.alpha, std::abs(model.alpha()[c] - alpha0));
            worst.velocity = std::max(worst.velocity, model.U()[c].norm());
        }
    }
    std::printf("%s on a deforming mesh%s: max |alpha - alpha0| %.3e, max |U| %.3e m/s\n",
                ddtScheme.c_str(), trialMoves ? " moved in every outer corrector" : "",
                worst.alpha, worst.velocity);
    // Exact in exact arithmetic (space conservation); the bounds allow round-off and the
    // 1e-13 pressure tolerance. Without the old-volume terms the deviation is of the
    // relative volume change, about 1e-2.
    EXPECT_LT(worst.alpha, 1e-12);
    EXPECT_LT(worst.velocity, 1e-9);
    EXPECT_NEAR(model.waterVolume(), alpha0 * totalVolume, 1e-12 * totalVolume);
}

}  // namespace

TEST(MovingMeshFlow, UniformStateStaysUniformOnADeformingMeshEuler)
{
    uniformStateOnDeformingMesh("Euler");
}

TEST(MovingMeshFlow, UniformStateStaysUniformOnADeformingMeshBackward)
{
    uniformStateOnDeformingMesh("backward");
}

TEST(MovingMeshFlow, UniformStateStaysUniformWhenTheMeshMovesInEveryOuterCorrector)
{
    uniformStateOnDeformingMesh("Euler", true);
    uniformStateOnDeformingMesh("backward", true);
}

TEST(MovingMeshFlow, TwoPhaseFieldTravelsWithATranslatingBox)
{
    // The whole box and its fluid move at Vm; relative to the mesh nothing flows, so α
    // keeps its sharp step cell by cell and U stays Vm (no gravity, no surface tension).
    PolyMesh mesh = test::unitSquareMesh(16);
    const VectorList reference = mesh.points();
    const Vec3 Vm(0.3, -0.2, 0);
    VolScalarField alpha("alpha", mesh, 0.0);
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vec3& x = mesh.cellCentres()[c];
        alpha[c] = x.x() + 0.5 * x.y() < 0.6 ? 1.0 : 0.0;
    }
    const ScalarList alphaStart = alpha.internal();
    VolVectorField U("U", mesh, Vm);
    VolScalarField p("p_rgh", mesh, 0.0);
    const Label sides = mesh.findPatch("sides");
    auto wall = std::make_unique<MovingWallVelocityCondition>();
    wall->wallVelocity().assign(mesh.patches()[sides].size, Vm);
    alpha.setCondition(sides, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(sides, std::move(wall));
    p.setCondition(sides, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    setEmpty(alpha, U, p, mesh.findPatch("frontAndBack"));
    PimpleSettings settings;
    settings.pressure.tolerance = settings.pressureFinal.tolerance = 1e-13;
    TwoPhasePimple model(mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.0), Vec3::Zero(),
                         settings, std::move(alpha), std::move(U), std::move(p));
    double time = 0;
    model.setMeshMover([&](Scalar deltaT, int) {
        time += deltaT;
        VectorList points = reference;
        for (Vec3& x : points) x += Vm * time;
        return mesh.movePoints(points);
    });
    double alphaChange = 0, velocityChange = 0, courant = 0;
    for (int step = 0; step < 20; ++step) {
        model.advance(0.01);
        courant = std::max(courant, model.courantNumber(0.01));
        for (Label c = 0; c < mesh.nCells(); ++c) {
            alphaChange = std::max(alphaChange, std::abs(model.alpha()[c] - alphaStart[c]));
            velocityChange = std::max(velocityChange, (model.U()[c] - Vm).norm());
        }
    }
    std::printf("translating box: max alpha change %.3e, max |U - Vm| %.3e m/s, Co %.3e\n",
                alphaChange, velocityChange, courant);
    // Round-off bounds: the relative flux is zero up to the difference of swept volumes and
    // Vm·S Δt (about 1e-17 m³ here), and the interface never moves relative to the cells.
    EXPECT_LT(alphaChange, 1e-10);
    EXPECT_LT(velocityChange, 1e-9);
    // The Courant number sees the flow relative to the mesh: none.
    EXPECT_LT(courant, 1e-10);
    EXPECT_NEAR(mesh.cellCentres()[0].x(), reference[0].x() + Vm.x() * time + 1.0 / 32, 1e-12);
}

