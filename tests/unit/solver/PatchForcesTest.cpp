// Patch forces on single-block meshes: the viscous wall shear of a linear shear flow, the
// tangential and normal-gradient forms, the rigid-rotation correction, open and closed
// patch sets under constant pressure, the per-patch breakdown, wetted areas, the static
// pressure from p_rgh and the input checks. The closed-cavity (buoyancy, rotated mesh)
// cases are in tests/verification/solver/PatchForcesHydrostaticTest.cpp.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/forces/BoundaryPressure.h"
#include "solver/forces/PatchForces.h"
#include "solver/forces/PatchSelection.h"
#include "solver/forces/WettedArea.h"
#include "solver/mesh/BlockMesher.h"

namespace keelson {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();

// Two blocks side by side along x over the wall y = 0 (patches "wallA" for x in [0, 1],
// "wallB" for x in [1, 2.5], depth 0.4), height 0.6, cells graded away from the wall
// and sheared: the top is shifted by 0.3 in x, so the cells are not orthogonal.
PolyMesh channelMesh()
{
    BlockMeshDescription d;
    const Scalar xs[3] = {0, 1, 2.5};
    const Scalar ys[2] = {0, 0.6};
    const Scalar zs[2] = {0, 0.4};
    const Scalar shear = 0.3;
    for (int k = 0; k < 2; ++k) {
        for (int j = 0; j < 2; ++j) {
            for (int i = 0; i < 3; ++i) d.vertices.emplace_back(xs[i] + shear * j, ys[j], zs[k]);
        }
    }
    auto v = [](int i, int j, int k) { return static_cast<Label>(i + 3 * j + 6 * k); };
    for (int i = 0; i < 2; ++i) {
        d.blocks.push_back({{v(i, 0, 0), v(i + 1, 0, 0), v(i + 1, 1, 0), v(i, 1, 0), v(i, 0, 1),
                             v(i + 1, 0, 1), v(i + 1, 1, 1), v(i, 1, 1)},
                            {i == 0 ? 4 : 6, 5, 3},
                            {1, 3, 1}});
    }
    d.patches = {{"wallA", PatchType::Wall, {{v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1)}}},
                 {"wallB", PatchType::Wall, {{v(1, 0, 0), v(2, 0, 0), v(2, 0, 1), v(1, 0, 1)}}}};
    d.defaultPatchName = "sides";
    d.defaultPatchType = PatchType::Patch;
    return generateBlockMesh(d);
}

// A linear velocity field U(x) = A x sampled at the cell centres and boundary faces.
struct SampledVelocity {
    VectorList cells, boundary;
};
SampledVelocity sampleVelocity(const PolyMesh& mesh, const Tensor3& gradient)
{
    SampledVelocity u;
    for (const Vec3& x : mesh.cellCentres()) u.cells.push_back(gradient * x);
    for (Label f = mesh.nInternalFaces(); f < mesh.nFaces(); ++f) {
        u.boundary.push_back(gradient * mesh.faceCentres()[f]);
    }
    return u;
}

struct ShearCase {
    Scalar mu = 1.8e-3, shearRate = 2.5;
    Scalar wallArea = 2.5 * 0.4;
    Vec3 wallCentroid{1.25, 0, 0.2};
};

Label nFaces(const PolyMesh& mesh, const LabelList& patches)
{
    Label n = 0;
    for (Label p : patches) n += mesh.patches()[p].size;
    return n;
}

// Each face's term is exact to a few roundings (area, centre, product); recursive
// summation of N terms adds at most N eps Σ|terms| (Higham, Accuracy and Stability, 4.2).
Scalar roundOffBound(std::size_t nTerms, Scalar sumOfMagnitudes)
{
    return 8 * static_cast<Scalar>(nTerms) * eps * sumOfMagnitudes;
}

TEST(PatchForces, LinearShearFlowGivesViscousForceMuGammaDotPerArea)
{
    const PolyMesh mesh = channelMesh();
    const ShearCase c;
    Tensor3 grad = Tensor3::Zero();
    grad(0, 1) = c.shearRate;  // U = (γ̇ y, 0, 0)
    const SampledVelocity u = sampleVelocity(mesh, grad);
    const ScalarList mu(mesh.nBoundaryFacesWithValues(), c.mu);
    const LabelList walls = findPatches(mesh, {"wallA", "wallB"});
    ForceSettings s;
    s.referencePoint = {0.3, 0.5, -0.2};
    const RigidBodyLoad load = viscousLoad(mesh, walls, mu, u.cells, u.boundary, s);

    // The fluid above moves in +x and drags the wall along: τ_w = μ γ̇ exactly, because
    // (U_b − U_P)·δ_f = −γ̇ y_P / y_P even on the sheared cells (d·n = y_P).
    const Scalar expected = c.mu * c.shearRate * c.wallArea;
    const Label nWallFaces = nFaces(mesh, walls);
    const Scalar tol = roundOffBound(nWallFaces, expected);
    EXPECT_NEAR(load.force.x(), expected, tol);
    EXPECT_NEAR(load.force.y(), 0.0, tol);
    EXPECT_NEAR(load.force.z(), 0.0, tol);
    // Uniform traction: the resultant acts at the wall's centroid.
    const Vec3 moment = (c.wallCentroid - s.referencePoint).cross(Vec3(expected, 0, 0));
    EXPECT_LT((load.moment - moment).norm(), roundOffBound(nWallFaces, expected * 3));
}

TEST(PatchForces, TangentialFormDropsTheNormalPartOfTheWallGradient)
{
    const PolyMesh mesh = channelMesh();
    const ShearCase c;
    const Scalar c2 = 0.7;  // U = (γ̇ y, c y, 0): a wall-normal gradient the tangential form drops
    Tensor3 grad = Tensor3::Zero();
    grad(0, 1) = c.shearRate;
    grad(1, 1) = c2;
    const SampledVelocity u = sampleVelocity(mesh, grad);
    const ScalarList mu(mesh.nBoundaryFacesWithValues(), c.mu);
    const LabelList walls = findPatches(mesh, {"wallA", "wallB"});
    ForceSettings s;
    const Vec3 tangential = viscousLoad(mesh, walls, mu, u.cells, u.boundary, s).force;
    s.viscousTraction = ViscousTraction::NormalGradient;
    const Vec3 full = viscousLoad(mesh, walls, mu, u.cells, u.boundary, s).force;

    const Scalar scale = c.mu * (c.shearRate + c2) * c.wallArea;
    const Scalar tol = roundOffBound(nFaces(mesh, walls), scale);
    EXPECT_LT((tangential - Vec3(c.mu * c.shearRate * c.wallArea, 0, 0)).norm(), tol);
    // −μ (∂U/∂n) |S| with n = −y: the normal part pulls the wall into the fluid.
    EXPECT_LT((full - c.mu * c.wallArea * Vec3(c.shearRate, c2, 0)).norm(), tol);
}

TEST(PatchForces, RigidRotationWithTheBodyGivesNoViscousLoad)
{
    // A box of fluid rotating rigidly with its walls carries no stress: the ω × n term
    // cancels the one-sided gradient exactly on this orthogonal (graded) mesh, where d ∥ n.
    BlockMeshDescription d;
    d.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {4, 5, 3}, {2, 0.5, 1.5}}};
    d.defaultPatchName = "walls";
    d.defaultPatchType = PatchType::Wall;
    const PolyMesh mesh = generateBlockMesh(d);
    const Vec3 omega(0.3, -0.7, 1.1);
    const Vec3 centre(0.2, 0.4, 0.1);
    Tensor3 spin;  // W x = ω × x
    spin << 0, -omega.z(), omega.y(), omega.z(), 0, -omega.x(), -omega.y(), omega.x(), 0;
    SampledVelocity u = sampleVelocity(mesh, spin);
    for (Vec3& v : u.cells) v -= spin * centre;
    for (Vec3& v : u.boundary) v -= spin * centre;
    const Scalar mu = 2e-3;
    const ScalarList muB(mesh.nBoundaryFacesWithValues(), mu);
    const LabelList walls{0};

    ForceSettings s;
    s.referencePoint = {0.5, -0.3, 0.9};
    s.bodyAngularVelocity = omega;
    const RigidBodyLoad corrected = viscousLoad(mesh, walls, muB, u.cells, u.boundary, s);
    // Each face's term is μ|ω| |S| times 1 − (1 + O(eps)): compare with that scale.
    const Scalar scale = mu * omega.norm() * 6;
    EXPECT_LT(corrected.force.norm(), roundOffBound(mesh.nFaces(), scale));
    EXPECT_LT(corrected.moment.norm(), roundOffBound(mesh.nFaces(), 2 * scale));

    // Without the correction, −μ Σ r × (ω × S) = −μ (3Vω − Vω): the spurious moment the
    // header documents (V = 1; the fluid is inside the walls here, so the sign flips).
    s.bodyAngularVelocity = Vec3::Zero();
    const RigidBodyLoad uncorrected = viscousLoad(mesh, walls, muB, u.cells, u.boundary, s);
    EXPECT_LT(uncorrected.force.norm(), roundOffBound(mesh.nFaces(), scale));
    EXPECT_LT((uncorrected.moment + 2 * mu * omega).norm(),
              roundOffBound(mesh.nFaces(), 2 * scale));
}

TEST(PatchForces, ConstantPressureOnAClosedSetIsZeroAndOnAnOpenPatchIsGauge)
{
    const PolyMesh mesh = channelMesh();
    const Scalar p0 = 101325;
    const ScalarList p(mesh.nBoundaryFacesWithValues(), p0);
    const LabelList all = findPatches(mesh, {"wallA", "wallB", "sides"});
    const Vec3 ref(1, 2, 3);
    const RigidBodyLoad closed = pressureLoad(mesh, all, p, ref);
    Scalar totalArea = patchArea(mesh, all);
    // Σ S_f vanishes over a closed surface; the terms are of size p0 |S_f|.
    EXPECT_LT(closed.force.norm(), roundOffBound(mesh.nFaces(), p0 * totalArea));
    EXPECT_LT(closed.moment.norm(), roundOffBound(mesh.nFaces(), p0 * totalArea * 5));

    const LabelList wall = findPatches(mesh, {"wallA"});
    const Scalar area = 1.0 * 0.4;
    const RigidBodyLoad open = pressureLoad(mesh, wall, p, ref);
    // S_f points out of the fluid (−y): the fluid pushes the wall down.
    EXPECT_LT((open.force - Vec3(0, -p0 * area, 0)).norm(),
              roundOffBound(nFaces(mesh, wall), p0 * area));
    const RigidBodyLoad gauge = pressureLoad(mesh, wall, p, ref, p0);
    EXPECT_EQ(gauge.force.norm(), 0.0);
    EXPECT_EQ(gauge.moment.norm(), 0.0);
}

TEST(PatchForces, PerPatchBreakdownSumsToTheTotal)
{
    const PolyMesh mesh = channelMesh();
    const ShearCase c;
    Tensor3 grad = Tensor3::Zero();
    grad(0, 1) = c.shearRate;
    const SampledVelocity u = sampleVelocity(mesh, grad);
    const ScalarList mu(mesh.nBoundaryFacesWithValues(), c.mu);
    ScalarList p(mesh.nBoundaryFacesWithValues());
    for (std::size_t b = 0; b < p.size(); ++b) {
        p[b] = 2000 - 9810 * mesh.faceCentres()[mesh.nInternalFaces() + b].x();
    }
    const LabelList walls = findPatches(mesh, {"wallB", "wallA"});
    ForceSettings s;
    s.referencePoint = {1, 0.2, 0};
    s.referencePressure = 1000;
    const BoundaryFlow flow{p, mu, u.cells, u.boundary};
    const auto parts = computeForcesPerPatch(mesh, walls, flow, s);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].patch, "wallB");
    EXPECT_EQ(parts[1].patch, "wallA");
    // Each wall's shear is μ γ̇ times its own area (1.5 × 0.4 and 1 × 0.4).
    EXPECT_NEAR(parts[0].forces.viscous.force.x(), c.mu * c.shearRate * 0.6,
                roundOffBound(nFaces(mesh, walls), c.mu * c.shearRate));
    EXPECT_NEAR(parts[1].forces.viscous.force.x(), c.mu * c.shearRate * 0.4,
                roundOffBound(nFaces(mesh, walls), c.mu * c.shearRate));

    const PatchForces total = computePatchForces(mesh, walls, flow, s);
    const RigidBodyLoad sum = parts[0].forces.total() + parts[1].forces.total();
    // Equal up to the order of four additions: pressure and viscous parts are summed
    // over the patches first in the total, patch by patch first in `sum`.
    Scalar forceScale = 0, momentScale = 0;
    for (const auto& part : parts) {
        forceScale += part.forces.pressure.force.norm() + part.forces.viscous.force.norm();
        momentScale += part.forces.pressure.moment.norm() + part.forces.viscous.moment.norm();
    }
    EXPECT_LT((total.force() - sum.force).norm(), 4 * eps * forceScale);
    EXPECT_LT((total.moment() - sum.moment).norm(), 4 * eps * momentScale);
    EXPECT_EQ(total.referencePoint, s.referencePoint);
    const RigidBodyLoad pressureOnly = pressureLoad(mesh, walls, p, s.referencePoint, 1000);
    EXPECT_EQ(total.pressure.force, pressureOnly.force);  // same sums in the same order
}

TEST(WettedArea, WaterFractionTimesFaceArea)
{
    const PolyMesh mesh = channelMesh();
    const LabelList walls = findPatches(mesh, {"wallA", "wallB"});
    EXPECT_NEAR(patchArea(mesh, walls), 1.0, roundOffBound(nFaces(mesh, walls), 1.0));
    ScalarList alpha(mesh.nBoundaryFacesWithValues(), 0.25);
    EXPECT_NEAR(wettedArea(mesh, walls, alpha), 0.25, roundOffBound(nFaces(mesh, walls), 1.0));
    // Water only on wallA (x < 1): its area, 1 × 0.4.
    for (std::size_t b = 0; b < alpha.size(); ++b) {
        alpha[b] = mesh.faceCentres()[mesh.nInternalFaces() + b].x() < 1 ? 1.0 : 0.0;
    }
    EXPECT_NEAR(wettedArea(mesh, walls, alpha), 0.4, roundOffBound(nFaces(mesh, walls), 1.0));
}

TEST(BoundaryStaticPressure, AddsTheHydrostaticPartFromTheFaceCentres)
{
    const PolyMesh mesh = channelMesh();
    const Label n = mesh.nBoundaryFacesWithValues();
    const Vec3 g(0, -9.81, 0);
    ScalarList pRgh(n), rho(n);
    for (Label b = 0; b < n; ++b) {
        pRgh[b] = 100.0 + b;
        rho[b] = b % 2 == 0 ? 998.2 : 1.2;
    }
    const ScalarList p = boundaryStaticPressure(mesh, pRgh, rho, g);
    ASSERT_EQ(p.size(), static_cast<std::size_t>(n));
    for (Label b = 0; b < n; ++b) {
        const Scalar y = mesh.faceCentres()[mesh.nInternalFaces() + b].y();
        EXPECT_DOUBLE_EQ(p[b], pRgh[b] - rho[b] * 9.81 * y) << "boundary face " << b;
    }
    EXPECT_THAT([&] { boundaryStaticPressure(mesh, pRgh, ScalarList(3, 1.0), g); },
                ::testing::ThrowsMessage<std::invalid_argument>(
                    AllOf(HasSubstr("boundary density"), HasSubstr("has 3 values"),
                          HasSubstr("expected " + std::to_string(n)))));
}

TEST(PatchForces, BadPatchesAndListSizesAreRejectedWithTheirNamesAndSizes)
{
    const PolyMesh mesh = channelMesh();
    using ::testing::ThrowsMessage;
    EXPECT_THAT(
        [&] {
            findPatches(mesh, {"wallA", "hull"});
        },
        ThrowsMessage<std::invalid_argument>(
            AllOf(HasSubstr("unknown patch 'hull'"), HasSubstr("'wallA', 'wallB', 'sides'"))));
    EXPECT_THAT(
        [&] {
            findPatches(mesh, {"wallA", "wallA"});
        },
        ThrowsMessage<std::invalid_argument>(HasSubstr("'wallA' is listed twice")));

    const Label n = mesh.nBoundaryFacesWithValues();
    const ScalarList p(n, 0.0), mu(n, 1e-3);
    const VectorList uCells(mesh.nCells(), Vec3::Zero()), uB(n, Vec3::Zero());
    const LabelList walls{0};
    EXPECT_THAT([&] { pressureLoad(mesh, LabelList{3}, p, Vec3::Zero()); },
                ThrowsMessage<std::invalid_argument>(
                    HasSubstr("patch index 3 is out of range (the mesh has 3 patches)")));
    EXPECT_THAT(
        [&] {
            pressureLoad(mesh, LabelList{1, 1}, p, Vec3::Zero());
        },
        ThrowsMessage<std::invalid_argument>(HasSubstr("'wallB' is listed twice")));
    EXPECT_THAT([&] { pressureLoad(mesh, walls, ScalarList(mesh.nCells()), Vec3::Zero()); },
                ThrowsMessage<std::invalid_argument>(AllOf(
                    HasSubstr("boundary pressure has " + std::to_string(mesh.nCells())),
                    HasSubstr("expected " + std::to_string(n) + " (one per boundary face)"))));
    const ForceSettings s;
    EXPECT_THAT([&] { viscousLoad(mesh, walls, mu, uB, uB, s); },
                ThrowsMessage<std::invalid_argument>(AllOf(
                    HasSubstr("cell velocity has " + std::to_string(n)),
                    HasSubstr("expected " + std::to_string(mesh.nCells()) + " (one per cell)"))));
    EXPECT_THAT(
        [&] {
            computePatchForces(mesh, walls, {p, ScalarList(2), uCells, uB}, s);
        },
        ThrowsMessage<std::invalid_argument>(HasSubstr("boundary viscosity has 2")));
    EXPECT_THAT(
        [&] {
            computePatchForces(mesh, walls, {p, mu, uCells, VectorList(5)}, s);
        },
        ThrowsMessage<std::invalid_argument>(HasSubstr("boundary velocity has 5")));
    EXPECT_THAT([&] { wettedArea(mesh, walls, ScalarList(1)); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("volume fraction has 1 values")));
}

}  // namespace
}  // namespace keelson
