// Floating sphere (issue 6, validation): a sphere of radius R = 0.1 m and density
// 500 kg/m³, free to heave, released 0.2 R above its floating position. It must settle at
// the half-submerged draft (centre on the waterline) within 1 % of R, and its heave period
// must lie in the range ../shared/validation/analytic-checks.md gives for the half-
// submerged sphere: T_n = 2π √((2/3) R (1 + a)/g), a = A33/M between 0.5 (high-frequency
// limit, 0.635 s) and 0.83 (low-frequency limit, 0.700 s).
//
// A quarter of the tank (two symmetry planes through the vertical axis), the cube-sphere
// O-grid of BodyInTankMesh, the mesh following the sphere by the Laplacian with the tank
// walls and symmetry planes sliding. Long: label validation. Run it with
//   OMP_NUM_THREADS=1 BUILD/tests/validation_solver_FloatingSphereTest
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "solver/coupling/RigidBodyCoupling.h"
#include "solver/mesh/BodyInTankMesh.h"

using namespace keelson;

namespace {

constexpr Scalar g = 9.81, rhoWater = 1000, rhoAir = 1, radius = 0.1, density = 500;

PolyMesh quarterTank(Scalar releaseHeight)
{
    SphereInTankSettings s;
    s.radius = radius;
    s.centre = Vec3(0, 0, releaseHeight);
    s.cubeHalfWidth = 0.16;
    s.tankMin = Vec3(-0.6, -0.6, -0.5);
    s.tankMax = Vec3(0.6, 0.6, 0.35);
    s.nTangential = 12;
    s.nRadial = 8;
    s.radialExpansion = 3;
    s.domain = SphereInTankSettings::Domain::Quarter;
    s.walls[TankWall::XMax] = {"walls", PatchType::Wall, 10, 3.0};
    s.walls[TankWall::YMax] = {"walls", PatchType::Wall, 10, 3.0};
    s.walls[TankWall::ZMin] = {"walls", PatchType::Wall, 8, 3.0};
    s.walls[TankWall::ZMax] = {"atmosphere", PatchType::Patch, 5, 2.0};
    return generateSphereInTankMesh(s);
}

TwoPhasePimple makeFlow(const PolyMesh& mesh)
{
    VolScalarField alpha("alpha", mesh, 0.0);
    VolVectorField U("U", mesh, Vec3::Zero());
    VolScalarField p("p_rgh", mesh, 0.0);
    for (Label c = 0; c < mesh.nCells(); ++c) alpha[c] = mesh.cellCentres()[c].z() < 0 ? 1 : 0;
    for (std::size_t i = 0; i < mesh.patches().size(); ++i) {
        const Patch& patch = mesh.patches()[i];
        const Label pi = static_cast<Label>(i);
        if (patch.name == "atmosphere") {
            alpha.setCondition(pi, std::make_unique<InletOutletCondition<Scalar>>(0.0));
            U.setCondition(pi, std::make_unique<PressureInletOutletVelocityCondition>());
            p.setCondition(pi, std::make_unique<TotalPressureCondition>(0.0));
            continue;
        }
        alpha.setCondition(pi, std::make_unique<ZeroGradientCondition<Scalar>>());
        p.setCondition(pi, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
        if (patch.name == "body") {
            U.setCondition(pi, std::make_unique<MovingWallVelocityCondition>());
        } else if (patch.type == PatchType::Symmetry) {
            U.setCondition(pi, std::make_unique<SlipCondition>("symmetry"));
        } else {
            U.setCondition(pi, std::make_unique<FixedValueCondition<Vec3>>(Vec3::Zero()));
        }
    }
    PimpleSettings settings;
    settings.nOuterCorrectors = 3;
    settings.nCorrectors = 2;
    settings.momentumPredictor = true;
    settings.moveMeshOuterCorrectors = true;
    settings.hydrostaticReference = Vec3::Zero();  // on the initial waterline
    TwoPhasePimple flow(mesh, TwoPhaseMixture({rhoWater, 1e-6}, {rhoAir, 1.48e-5}, 0.07),
                        Vec3(0, 0, -g), settings, std::move(alpha), std::move(U), std::move(p));
    flow.solveHydrostaticPressure();
    return flow;
}

// Height of the free surface at (x, y): where α falls through 0.5 going up the column of
// cells nearest to that vertical line (linear between cell centres).
Scalar waterlineAt(const PolyMesh& mesh, const ScalarList& alpha, Scalar x, Scalar y)
{
    Scalar nearest = 1e300;
    for (const Vec3& p : mesh.cellCentres()) nearest = std::min(nearest, std::hypot(p.x() - x, p.y() - y));
    // The column's cells share x and y up to the mesh motion (sub-millimetre this far out).
    std::vector<std::pair<Scalar, Scalar>> column;  // (z, α)
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vec3& p = mesh.cellCentres()[c];
        if (std::hypot(p.x() - x, p.y() - y) < nearest + 1e-3) column.emplace_back(p.z(), alpha[c]);
    }
    std::sort(column.begin(), column.end());
    for (std::size_t i = 1; i < column.size(); ++i) {
        const auto [z0, a0] = column[i - 1];
        const auto [z1, a1] = column[i];
        if (a0 >= 0.5 && a1 < 0.5) return z0 + (z1 - z0) * (a0 - 0.5) / (a0 - a1);
    }
    return std::nan("");
}

// One run: the sphere released with its centre at `release` (0 = on the waterline, its
// floating position) for `endTime`; the centre's height per step and the end state.
struct SphereRun {
    std::vector<Scalar> times, heights;
    Scalar waterline = 0;       // at the far corner at the end [m]
    Scalar waterChange = 0;     // relative change of the water volume
    std::size_t steps = 0;
    double wallSeconds = 0;
};

SphereRun runSphere(Scalar release, Scalar endTime)
{
    PolyMesh mesh = quarterTank(release);
    TwoPhasePimple flow = makeFlow(mesh);
    // A quarter of the sphere: a quarter of its mass (the loads are on the quarter body).
    const Scalar volume = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
    const Scalar mass = 0.25 * density * volume;
    const Vec3 centre(0, 0, release);
    RigidBodyProperties properties(mass, centre, Vec3::Zero(),
                                   0.4 * mass * radius * radius * Tensor3::Identity(),
                                   RigidBodyProperties::InertiaReference::centreOfGravity);
    const MotionConstraint heaveOnly(ConstraintFrame::earth, {false, false, true},
                                     ConstraintFrame::earth, {false, false, false});
    RigidBodyState start;
    start.position = centre;
    RigidBody body(RigidBodyDynamics(properties, heaveOnly, Vec3(0, 0, -g)), start);
    // Added mass of the half-submerged sphere is 0.5–0.83 of its mass: relaxation
    // 1/(1 + m_a/m) ≈ 0.55 is the optimum of RigidBody.h's analysis.
    body.setAccelerationRelaxation(0.55);
    MeshMotionSettings motionSettings;
    motionSettings.movingPatches = {"body"};
    motionSettings.slipPatches = {"walls", "symmetryX", "symmetryY"};
    const MeshMotion motion(mesh, motionSettings);
    RigidBodyCoupling coupling(mesh, flow, body, motion, {.bodyPatches = {"body"}});
    std::printf("quarter tank: %d cells; start load %.4f N, weight %.4f N\n", mesh.nCells(),
                coupling.lastLoad().force().z(), mass * g);
    const Scalar water0 = flow.waterVolume();

    const auto wall0 = std::chrono::steady_clock::now();
    const Scalar dtMax = 4e-3, maxCo = 0.5;
    SphereRun run;
    std::vector<Scalar>& times = run.times;
    std::vector<Scalar>& heights = run.heights;
    Scalar time = 0, dt = 1e-3;
    while (time < endTime - 1e-12) {
        dt = std::min({dt, endTime - time});
        coupling.advance(dt);
        time += dt;
        times.push_back(time);
        heights.push_back(body.state().position.z());
        const Scalar co = flow.courantNumber(dt);
        dt = std::min({dtMax, dt * std::min(1.2, maxCo / std::max(co, 1e-12))});
        if (times.size() % 50 == 0) {
            std::printf("t %.3f s  z %.5f m  w %.4f m/s  dt %.2e s  Co %.2f\n", time,
                        heights.back(), body.state().earthVelocity().z(), dt, co);
        }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    run.wallSeconds = wall;
    run.steps = times.size();
    run.waterline = waterlineAt(mesh, flow.alpha().internal(), 0.58, 0.58);
    run.waterChange = flow.waterVolume() / water0 - 1;
    return run;
}

}  // namespace

TEST(FloatingSphere, ReleasedAboveItsDraftItSettlesHalfSubmergedWithTheHeavePeriodOfTheTheory)
{
    const Scalar endTime = 3.0;
    const SphereRun run = runSphere(0.2 * radius, endTime);
    const std::vector<Scalar>& times = run.times;
    const std::vector<Scalar>& heights = run.heights;

    // The settled position: the mean over the last 0.7 s (about one period), against the
    // waterline measured at the far corner of the tank at the end.
    Scalar sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (times[i] > endTime - 0.7) {
            sum += heights[i];
            ++n;
        }
    }
    const Scalar settled = sum / n;
    const Scalar waterline = run.waterline;
    std::printf("water volume change %.2e relative\n", run.waterChange);
    // Heave period: the mean spacing of the downward crossings of the settled level before
    // the waves the sphere radiates come back from the tank walls (0.6 m away; at the
    // heave frequency, about 10 rad/s, deep-water waves run at g/ω ≈ 1 m/s, so the first
    // return is after about 1.2 s).
    const Scalar reflectionTime = 1.2;
    std::vector<Scalar> crossings;
    for (std::size_t i = 1; i < times.size() && times[i] < reflectionTime; ++i) {
        const Scalar a = heights[i - 1] - settled, b = heights[i] - settled;
        if (a > 0 && b <= 0) {
            crossings.push_back(times[i - 1] + (times[i] - times[i - 1]) * a / (a - b));
            std::printf("downward crossing at %.4f s\n", crossings.back());
        }
    }
    const Scalar period = crossings.size() >= 2
                              ? (crossings.back() - crossings.front()) / (crossings.size() - 1)
                              : 0;
    std::printf("floating sphere: settled centre %.5f m, waterline %.5f m, draft error %.3f %% of R; "
                "heave period %.4f s from %zu crossings (theory 0.635-0.700 s); %zu steps, "
                "%.0f s wall\n",
                settled, waterline, 100 * (settled - waterline) / radius, period,
                crossings.size(), run.steps, run.wallSeconds);
    EXPECT_NEAR(settled, waterline, 0.01 * radius);  // the 1 % of R
    EXPECT_GE(period, 0.635);
    EXPECT_LE(period, 0.700);
}

TEST(FloatingSphere, ReleasedAtItsDraftItStaysThere)
{
    const SphereRun run = runSphere(0.0, 2.0);
    Scalar worst = 0;
    for (Scalar z : run.heights) worst = std::max(worst, std::abs(z));
    std::printf("floating sphere released at its draft: largest excursion %.3e m (%.3f %% of R) "
                "in 2 s; waterline at the end %.5f m; %zu steps, %.0f s wall\n",
                worst, 100 * worst / radius, run.waterline, run.steps, run.wallSeconds);
    // The bound: within 1 % of R for 2 s (the faceted sphere's volume is 0.7 % short
    // of the exact one, which shifts the discrete equilibrium by about 0.4 % of R).
    EXPECT_LT(worst, 0.01 * radius);
}
