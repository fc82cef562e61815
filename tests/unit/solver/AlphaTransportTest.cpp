// α transport (solver/twoPhase/AlphaTransport.h): the semi-implicit MULES step (an implicit
// upwind predictor and limited corrections, the second at half weight as in interFoam's
// MULESCorr) keeps α bounded and conserved at Courant numbers above one and returns the flux
// that moved it; the interface normal honours α's boundary condition on walls.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "solver/finiteVolume/FaceInterpolation.h"
#include "solver/twoPhase/AlphaTransport.h"
#include "tests/support/UnitSquareMesh.h"

namespace keelson {
namespace {

const Scalar pi = std::acos(-1.0);

// A swirl inside the unit square from the stream function ψ = sin²(πx) sin²(πy) / π: the flux
// of a face is the difference of ψ between the ends of its edge in the z = 0 plane times the
// depth, so every cell's fluxes add up to zero to round-off and no flux crosses the walls.
ScalarList swirlFlux(const PolyMesh& mesh)
{
    const auto psi = [](const Vec3& p) {
        return std::pow(std::sin(pi * p.x()) * std::sin(pi * p.y()), 2) / pi;
    };
    ScalarList phi(mesh.nFaces(), 0.0);
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        const Vec3& S = mesh.faceAreas()[f];
        if (std::abs(S.z()) > 1e-12 * mesh.faceAreaMagnitudes()[f]) continue;  // front, back
        Vec3 a = Vec3::Zero(), b = Vec3::Zero();
        Scalar zMax = 0;
        int n = 0;
        for (Label p : mesh.faces()[f]) {
            const Vec3& x = mesh.points()[p];
            zMax = std::max(zMax, x.z());
            if (x.z() > 1e-12) continue;
            (n++ == 0 ? a : b) = x;
        }
        // U = (∂ψ/∂y, −∂ψ/∂x) crosses the edge a → b with normal (t_y, −t_x) at dψ/dl.
        const Vec3 t = b - a;
        const Scalar sign = S.x() * t.y() - S.y() * t.x() > 0 ? 1.0 : -1.0;
        phi[f] = sign * (psi(b) - psi(a)) * zMax;
    }
    return phi;
}

VolScalarField waterDisc(const PolyMesh& mesh)
{
    VolScalarField alpha("alpha", mesh, 0.0);
    alpha.setCondition(mesh.findPatch("sides"), std::make_unique<ZeroGradientCondition<Scalar>>());
    alpha.setCondition(mesh.findPatch("frontAndBack"), std::make_unique<EmptyCondition<Scalar>>());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vec3& x = mesh.cellCentres()[c];
        if ((x - Vec3(0.5, 0.7, x.z())).norm() < 0.2) alpha[c] = 1.0;
    }
    alpha.correctBoundaryConditions();
    return alpha;
}

Scalar maxCourant(const PolyMesh& mesh, const ScalarList& phi, Scalar dt)
{
    // Co = ½ Δt Σ|φ| / V.
    ScalarList sum(mesh.nCells(), 0.0);
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        sum[mesh.owner()[f]] += std::abs(phi[f]);
        if (f < mesh.nInternalFaces()) sum[mesh.neighbour()[f]] += std::abs(phi[f]);
    }
    Scalar co = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        co = std::max(co, 0.5 * sum[c] * dt / mesh.cellVolumes()[c]);
    }
    return co;
}

TEST(AlphaTransport, SemiImplicitMulesIsBoundedConservativeAndConsistentWithItsFlux)
{
    const PolyMesh mesh = test::unitSquareMesh(24);
    const ScalarList phi = swirlFlux(mesh);
    // Largest |div φ| / V: the discrete flux is solenoidal to round-off.
    const ScalarList div = divergence(mesh, phi);
    for (Scalar d : div) ASSERT_LT(std::abs(d), 1e-12);

    const Scalar dt = 2.5 / 24;  // speeds up to 1 (|∇ψ| ≤ 1) on cells 1/24 wide: Co ≤ 2.5
    for (int nAlphaCorr : {1, 2, 3}) {
        VolScalarField alpha = waterDisc(mesh);
        const ScalarList alphaOld = alpha.internal();
        AlphaSettings settings;
        settings.semiImplicit = true;
        settings.nAlphaCorr = nAlphaCorr;
        settings.predictorSolver.tolerance = 1e-13;
        ASSERT_GT(maxCourant(mesh, phi, dt), 1.5);
        const ScalarList flux = advanceAlpha(alpha, alphaOld, phi, dt, settings);

        const ScalarList divFlux = divergence(mesh, flux);
        Scalar before = 0, after = 0, worstConsistency = 0, lo = 1, hi = 0;
        for (Label c = 0; c < mesh.nCells(); ++c) {
            const Scalar V = mesh.cellVolumes()[c];
            before += alphaOld[c] * V;
            after += alpha[c] * V;
            // ρφ is built from this flux: the mass it carries must be the water that moved.
            worstConsistency = std::max(
                worstConsistency, std::abs(alpha[c] - (alphaOld[c] - dt * divFlux[c])));
            lo = std::min(lo, alpha[c]);
            hi = std::max(hi, alpha[c]);
        }
        // Mass: round-off of sums of O(1) terms over 576 cells (the walls are closed).
        // Flux and α agree to the predictor's solver tolerance (its α satisfies the implicit
        // equation to a normalised residual of 1e-13; measured 1.9e-12), far below the
        // 1e-2 a correction applied to α but not to the flux would leave. The bounds hold
        // to that tolerance too (the M-matrix solution is bounded exactly, its iterate nearly).
        EXPECT_NEAR(after, before, 1e-13) << nAlphaCorr << " correctors";
        EXPECT_LT(worstConsistency, 1e-10) << nAlphaCorr << " correctors";
        EXPECT_GE(lo, -1e-12) << nAlphaCorr << " correctors";
        EXPECT_LE(hi, 1 + 1e-12) << nAlphaCorr << " correctors";
        // The disc moved: the corrections did something measurable.
        Scalar change = 0;
        for (Label c = 0; c < mesh.nCells(); ++c) change += std::abs(alpha[c] - alphaOld[c]);
        EXPECT_GT(change, 1.0) << nAlphaCorr << " correctors";
    }
}

TEST(AlphaTransport, SecondCorrectionIsAppliedAtHalfWeight)
{
    // Two correctors end half-way between the first corrector's α and the fully corrected
    // one, so 2 α₂ − α₁ (the full second correction) must itself be bounded: it is a
    // limited correction of α₁.
    const PolyMesh mesh = test::unitSquareMesh(24);
    const ScalarList phi = swirlFlux(mesh);
    const Scalar dt = 2.5 / 24;
    AlphaSettings settings;
    settings.semiImplicit = true;
    settings.predictorSolver.tolerance = 1e-13;
    VolScalarField one = waterDisc(mesh), two = waterDisc(mesh);
    const ScalarList alphaOld = one.internal();
    settings.nAlphaCorr = 1;
    advanceAlpha(one, alphaOld, phi, dt, settings);
    settings.nAlphaCorr = 2;
    advanceAlpha(two, alphaOld, phi, dt, settings);
    Scalar lo = 1, hi = 0, difference = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Scalar full = 2 * two[c] - one[c];
        lo = std::min(lo, full);
        hi = std::max(hi, full);
        difference += std::abs(two[c] - one[c]);
    }
    EXPECT_GT(difference, 1e-3);  // the second corrector changes α
    EXPECT_GE(lo, -1e-12);
    EXPECT_LE(hi, 1 + 1e-12);
}

TEST(AlphaTransport, InterfaceNormalCarriesNoFluxThroughAZeroGradientWall)
{
    // A tilted plane interface meets the left and right walls: ∂α/∂n = 0 there, so the
    // normal has no wall-normal component on wall faces (a 90° contact angle, as the
    // condition says), while inside it has the plane's normal near the walls too.
    const PolyMesh mesh = test::unitSquareMesh(20);
    VolScalarField alpha("alpha", mesh, 0.0);
    alpha.setCondition(mesh.findPatch("sides"), std::make_unique<ZeroGradientCondition<Scalar>>());
    alpha.setCondition(mesh.findPatch("frontAndBack"), std::make_unique<EmptyCondition<Scalar>>());
    const Vec3 n = Vec3(-0.3, 1.0, 0.0).normalized();  // from water (below) to air
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Scalar d = n.dot(mesh.cellCentres()[c] - Vec3(0.5, 0.5, 0.0));
        alpha[c] = std::clamp(0.5 - d / 0.2, 0.0, 1.0);  // a ramp four cells wide
    }
    alpha.correctBoundaryConditions();
    const ScalarList nHatFlux = interfaceNormalFlux(alpha);
    const Patch& sides = mesh.patches()[mesh.findPatch("sides")];
    for (Label f = sides.start; f < sides.start + sides.size; ++f) {
        EXPECT_LT(std::abs(nHatFlux[f]), 1e-12 * mesh.faceAreaMagnitudes()[f]) << "face " << f;
    }
    // Inside, two cells from the wall where the Gauss gradient of the ramp is exact, the
    // face normal is the plane's.
    Label checked = 0;
    for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
        const Vec3& x = mesh.faceCentres()[f];
        const Vec3& S = mesh.faceAreas()[f];
        if (std::abs(x.x() - 0.15) > 1e-9 || std::abs(x.y() - 0.375) > 1e-9) continue;
        // ∇α = −n/0.2 in the ramp: n̂ = −n.
        EXPECT_NEAR(nHatFlux[f], -n.dot(S), 1e-9);
        ++checked;
    }
    EXPECT_EQ(checked, 1);
}

}  // namespace
}  // namespace keelson
