// The two-phase solver on axisymmetric wedge meshes (issue 3, wedge patches and
// conditions): the wedge condition is the rotation of an axisymmetric field onto the
// sides; a hydrostatic column stays at rest; a uniform axial flow stays uniform; laminar
// Hagen–Poiseuille flow, whose 1/r terms come only from the wedge's geometry, converges to
// u(r) = G (R² − r²) / (4 μ) at second order.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/algorithms/TwoPhasePimple.h"
#include "solver/mesh/AxisymmetricWedge.h"
#include "solver/mesh/BlockMesher.h"
#include "tests/support/TwoPhaseConditions.h"

using namespace keelson;

namespace {

constexpr Scalar pi = std::numbers::pi;

// A cylinder of radius R and height H about the z axis as a 5-degree wedge: nr x nz
// meridian cells, patches "side" (r = R), "bottom", "top", "front", "back".
PolyMesh cylinderWedge(Scalar R, Scalar H, Label nr, Label nz, PatchType sideType = PatchType::Wall,
                       Scalar angleDegrees = 5.0)
{
    BlockMeshDescription d;
    d.vertices = {Vec3(0, 0, 0),   Vec3(R, 0, 0),   Vec3(R, H, 0),   Vec3(0, H, 0),
                  Vec3(0, 0, 0.1), Vec3(R, 0, 0.1), Vec3(R, H, 0.1), Vec3(0, H, 0.1)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {nr, nz, 1}, {1, 1, 1}}};
    d.patches = {{"axis", PatchType::Symmetry, {{0, 4, 7, 3}}},
                 {"side", sideType, {{1, 2, 6, 5}}},
                 {"bottom", PatchType::Patch, {{0, 1, 5, 4}}},
                 {"top", PatchType::Patch, {{3, 7, 6, 2}}}};
    d.defaultPatchName = "frontAndBack";
    WedgeSettings wedge;
    wedge.angleDegrees = angleDegrees;
    return revolveToWedge(generateBlockMesh(d), wedge);
}

void setWedge(const PolyMesh& mesh, VolScalarField& alpha, VolVectorField& U,
              VolScalarField& pRgh)
{
    for (const char* name : {"front", "back"}) {
        const Label patch = mesh.findPatch(name);
        alpha.setCondition(patch, std::make_unique<WedgeCondition<Scalar>>());
        U.setCondition(patch, std::make_unique<WedgeCondition<Vec3>>());
        pRgh.setCondition(patch, std::make_unique<WedgeCondition<Scalar>>());
    }
}

Scalar maxSpeed(const TwoPhasePimple& model)
{
    Scalar m = 0;
    for (const Vec3& u : model.U().internal()) m = std::max(m, u.norm());
    return m;
}

}  // namespace

TEST(AxisymmetricFlow, WedgeConditionRotatesAnAxisymmetricFieldOntoTheSides)
{
    // U = u_r e_r + u_θ e_θ + u_z e_z with the same components at every angle: on the side
    // θ = ±β it is u_r e_r(±β) + u_θ e_θ(±β) + u_z e_z, swirl included; scalars are copied.
    const PolyMesh mesh = cylinderWedge(0.3, 0.2, 3, 2);
    const Scalar beta = 2.5 * pi / 180;
    VolVectorField U("U", mesh, Vec3::Zero());
    VolScalarField k("k", mesh, 0.0);
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Scalar r = mesh.cellCentres()[c].x();
        U[c] = Vec3(0.3 * r, 2.0 * r, 1.0 - r * r);  // at θ = 0: e_r = x, e_θ = y
        k[c] = 1.0 + r;
    }
    for (Label p = 0; p < static_cast<Label>(mesh.patches().size()); ++p) {
        U.setCondition(p, std::make_unique<ZeroGradientCondition<Vec3>>());
        k.setCondition(p, std::make_unique<ZeroGradientCondition<Scalar>>());
    }
    for (const char* name : {"front", "back"}) {
        U.setCondition(mesh.findPatch(name), std::make_unique<WedgeCondition<Vec3>>());
        k.setCondition(mesh.findPatch(name), std::make_unique<WedgeCondition<Scalar>>());
    }
    U.correctBoundaryConditions();
    k.correctBoundaryConditions();
    Scalar worst = 0;
    for (const char* name : {"front", "back"}) {
        const Patch& patch = mesh.patches()[mesh.findPatch(name)];
        const Scalar theta = std::string(name) == "front" ? beta : -beta;
        const Vec3 er(std::cos(theta), std::sin(theta), 0), et(-std::sin(theta), std::cos(theta), 0);
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const Vec3& uP = U[mesh.owner()[f]];
            const Vec3 expected = uP.x() * er + uP.y() * et + uP.z() * Vec3::UnitZ();
            worst = std::max(worst, (U.boundaryValue(f) - expected).norm());
            EXPECT_EQ(k.boundaryValue(f), k[mesh.owner()[f]]);
        }
    }
    EXPECT_LT(worst, 1e-15);
    // The rotation is proper and carries the centre-plane normal onto the side normal.
    const Vec3 n(-std::sin(beta), std::cos(beta), 0);
    const Tensor3 R = wedgeSideRotation(n);
    EXPECT_LT((R.transpose() * R - Tensor3::Identity()).norm(), 1e-15);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
    EXPECT_LT((R * Vec3::UnitY() - n).norm(), 1e-15);
    EXPECT_LT((R * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 1e-15);  // the axis stays
}

TEST(AxisymmetricFlow, HydrostaticColumnInACylinderStaysAtRest)
{
    // A closed cylinder (R = 0.5 m, H = 1 m), water below z = 0.5 (on a face row), air above.
    PolyMesh mesh = cylinderWedge(0.5, 1.0, 10, 20, PatchType::Wall);
    VolScalarField alpha("alpha", mesh, 0.0);
    VolVectorField U("U", mesh, Vec3::Zero());
    VolScalarField p("p_rgh", mesh, 0.0);
    for (Label c = 0; c < mesh.nCells(); ++c) alpha[c] = mesh.cellCentres()[c].z() < 0.5 ? 1 : 0;
    for (const char* name : {"side", "bottom", "top"}) {
        test::setWallAtRest(alpha, U, p, mesh.findPatch(name));
    }
    setWedge(mesh, alpha, U, p);
    PimpleSettings settings;
    settings.pressureFinal.tolerance = settings.pressure.tolerance = 1e-12;
    TwoPhasePimple model(mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.07),
                         Vec3(0, 0, -9.81), settings, std::move(alpha), std::move(U), std::move(p));
    const Scalar v0 = model.waterVolume();
    for (int step = 0; step < 100; ++step) model.advance(1e-3);
    // The bound of the planar column (TwoPhaseEquilibriumTest): 1e-6 m/s, a displacement
    // below 1e-7 m over the 0.1 s run; gravity is balanced face by face on the wedge too.
    const Scalar speed = maxSpeed(model);
    std::printf("wedge hydrostatic column: max spurious speed after 100 steps %.3e m/s\n", speed);
    EXPECT_LT(speed, 1e-6);
    EXPECT_NEAR(model.waterVolume(), v0, 1e-12 * v0);
}

TEST(AxisymmetricFlow, UniformAxialFlowStaysUniform)
{
    // Water at 1 m/s up a pipe with a slip side wall; no gravity.
    PolyMesh mesh = cylinderWedge(0.5, 2.0, 8, 20, PatchType::Wall);
    const Vec3 u0(0, 0, 1);
    VolScalarField alpha("alpha", mesh, 1.0);
    VolVectorField U("U", mesh, u0);
    VolScalarField p("p_rgh", mesh, 0.0);
    const Label bottom = mesh.findPatch("bottom"), top = mesh.findPatch("top"),
                side = mesh.findPatch("side");
    alpha.setCondition(bottom, std::make_unique<FixedValueCondition<Scalar>>(1.0));
    U.setCondition(bottom, std::make_unique<FixedValueCondition<Vec3>>(u0));
    p.setCondition(bottom, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    alpha.setCondition(top, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(top, std::make_unique<ZeroGradientCondition<Vec3>>());
    p.setCondition(top, std::make_unique<FixedValueCondition<Scalar>>(0.0));
    alpha.setCondition(side, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(side, std::make_unique<SlipCondition>());
    p.setCondition(side, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    setWedge(mesh, alpha, U, p);
    PimpleSettings settings;
    settings.momentumPredictor = true;
    TwoPhasePimple model(mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.0), Vec3::Zero(),
                         settings, std::move(alpha), std::move(U), std::move(p));
    for (int step = 0; step < 20; ++step) model.advance(0.01);
    Scalar deviation = 0, sideFlux = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) deviation = std::max(deviation, (model.U()[c] - u0).norm());
    for (const char* name : {"front", "back"}) {
        const Patch& patch = mesh.patches()[mesh.findPatch(name)];
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            sideFlux = std::max(sideFlux, std::abs(model.phi()[f]));
        }
    }
    std::printf("wedge uniform flow: max |U - U0| %.3e m/s, largest flux through a side %.3e "
                "m3/s\n", deviation, sideFlux);
    // As for the planar channel: exact in exact arithmetic, 1e-10 m/s for round-off and
    // solver tolerances; no flux through the sides of a flow without swirl.
    EXPECT_LT(deviation, 1e-10);
    EXPECT_LT(sideFlux, 1e-15);
}

namespace {

struct PoiseuilleResult {
    Scalar maxError = 0;  // max |u − u_exact| / u_exact(0)
    Scalar volumeFlowError = 0;
};

// Fully developed laminar pipe flow driven by a uniform axial force density G: the exact
// profile u = G (R² − r²)/(4μ) enters at the bottom (prescribed per face) and the flow
// leaves at the top at uniform pressure. The discrete solution relaxes from the exact
// inflow to the discrete fully developed profile within about a radius (Re = u R/ν = 1),
// which the top row of cells, 2 R up, has reached.
// The wedge is 1 degree: its flat faces make the wall's face centres lie at R cos β,
// where the exact u is u(0) sin² β, and the face areas differ from the sector's by O(β²)
// (AxisymmetricWedge.h), a floor of about β² of u(0) that does not shrink with the cells:
// 1.9e-3 at 5 degrees, 7.6e-5 at 1.
PoiseuilleResult poiseuille(Label nr)
{
    const Scalar R = 1.0, H = 2.0, rho = 1000, nu = 1.0, mu = rho * nu, G = 4000.0;
    PolyMesh mesh = cylinderWedge(R, H, nr, 8, PatchType::Wall, 1.0);
    VolScalarField alpha("alpha", mesh, 1.0);
    VolVectorField U("U", mesh, Vec3::Zero());
    VolScalarField p("p_rgh", mesh, 0.0);
    test::setWallAtRest(alpha, U, p, mesh.findPatch("side"));
    const Label bottom = mesh.findPatch("bottom"), top = mesh.findPatch("top");
    const auto exact = [&](Scalar r) { return G * (R * R - r * r) / (4 * mu); };
    alpha.setCondition(bottom, std::make_unique<FixedValueCondition<Scalar>>(1.0));
    U.setCondition(bottom, std::make_unique<MovingWallVelocityCondition>());  // per face
    p.setCondition(bottom, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
    alpha.setCondition(top, std::make_unique<ZeroGradientCondition<Scalar>>());
    U.setCondition(top, std::make_unique<ZeroGradientCondition<Vec3>>());
    p.setCondition(top, std::make_unique<FixedValueCondition<Scalar>>(0.0));
    setWedge(mesh, alpha, U, p);
    for (Label c = 0; c < mesh.nCells(); ++c) U[c] = Vec3(0, 0, exact(mesh.cellCentres()[c].x()));
    PimpleSettings settings;
    settings.momentumPredictor = true;
    settings.nOuterCorrectors = 2;
    settings.velocity = {"symGaussSeidel", 1e-12, 0.0, 5000, 0};
    settings.pressure.tolerance = settings.pressureFinal.tolerance = 1e-12;
    TwoPhasePimple model(mesh, TwoPhaseMixture({rho, nu}, {1, 1.48e-5}, 0.0), Vec3::Zero(),
                         settings, std::move(alpha), std::move(U), std::move(p));
    const Patch& inlet = mesh.patches()[bottom];
    VectorList inflow(inlet.size);
    for (Label i = 0; i < inlet.size; ++i) {
        const Vec3& x = mesh.faceCentres()[inlet.start + i];
        inflow[i] = Vec3(0, 0, exact(std::hypot(x.x(), x.y())));
    }
    model.setWallVelocity(bottom, inflow);
    model.setMomentumSource([G](const TwoPhasePimple& flow) {
        VectorList f(flow.mesh().nCells());
        for (Label c = 0; c < flow.mesh().nCells(); ++c) {
            f[c] = Vec3(0, 0, G * flow.mesh().cellVolumes()[c]);
        }
        return f;
    });
    // Viscous time R²/ν = 1 s: 0.4 s settle the deviation from the start (the exact
    // profile, an O(Δr²) distance from the discrete solution) by e^(-5.8 t) = 10 %, i.e.
    // to 1e-4 of u(0) on the finest mesh. Steps with ν Δt / Δr² = 1: with much longer
    // ones the PIMPLE loop lets a radial pressure–velocity mode grow (measured here, on the
    // planar channel too), the explicit part of the viscous stress being as large as the
    // implicit part when ν is this large.
    const Scalar dr = R / nr, dt = dr * dr / nu;
    const int steps = static_cast<int>(std::ceil(0.4 / dt));
    for (int step = 0; step < steps; ++step) model.advance(dt);
    const Scalar u0 = exact(0);
    PoiseuilleResult result;
    const Patch& outlet = mesh.patches()[top];
    Scalar flow = 0;
    for (Label f = outlet.start; f < outlet.start + outlet.size; ++f) {
        const Label c = mesh.owner()[f];
        const Scalar r = mesh.cellCentres()[c].x();
        result.maxError = std::max(result.maxError, std::abs(model.U()[c].z() - exact(r)) / u0);
        flow += model.phi()[f];
    }
    // Q = π G R⁴ / (8 μ) for the whole pipe; the wedge carries sin(angle)/(2π) of it
    // (its faces' areas are those of the chords).
    const Scalar exactFlow = pi * G * std::pow(R, 4) / (8 * mu) * std::sin(1.0 * pi / 180) / (2 * pi);
    result.volumeFlowError = std::abs(flow - exactFlow) / exactFlow;
    return result;
}

}  // namespace

TEST(AxisymmetricFlow, HagenPoiseuilleFlowConvergesAtSecondOrder)
{
    const PoiseuilleResult coarse = poiseuille(8), medium = poiseuille(16), fine = poiseuille(32);
    std::printf("Hagen-Poiseuille on a wedge: max |u - u_exact| / u(0) = %.3e, %.3e, %.3e "
                "(8, 16, 32 cells); flow rate errors %.3e, %.3e, %.3e\n",
                coarse.maxError, medium.maxError, fine.maxError, coarse.volumeFlowError,
                medium.volumeFlowError, fine.volumeFlowError);
    // Second order: each halving of the cell size divides the error by about 4; the bound
    // 3 (order 1.58) leaves room for the pre-asymptotic behaviour of the axis cells.
    EXPECT_GT(coarse.maxError / medium.maxError, 3.0);
    EXPECT_GT(medium.maxError / fine.maxError, 3.0);
    // The discretisation error of the 32-cell radius: a 2nd-order scheme with an O(h²)
    // constant of order 1 (h = 1/32 of R): below 1e-3 of the centreline velocity.
    EXPECT_LT(fine.maxError, 1e-3);
    EXPECT_LT(fine.volumeFlowError, 1e-3);
}
