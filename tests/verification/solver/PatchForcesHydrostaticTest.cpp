// Forces on a closed body: a box-shaped cavity inside a 3 × 3 × 3 block mesh (the middle
// block left out, its six faces the "body" patch). For a linear pressure the face-centre
// rule is exact on planar faces, so the pressure force is the buoyancy −V ∇p to
// round-off (Gauss: −∮ p n dA = −∫ ∇p dV), and its moment is x_B × F about the origin,
// x_B the centroid (∮ x × p n dA = ∫ x × ∇p dV). The moment is exact too although the
// face-centre rule misses each face's second moment: that error, A (C ∇p) × n with C
// the face's covariance, cancels between the identical opposite faces of a box.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "solver/forces/BoundaryPressure.h"
#include "solver/forces/PatchForces.h"
#include "solver/forces/PatchSelection.h"
#include "solver/forces/WettedArea.h"
#include "solver/mesh/BlockMesher.h"

namespace keelson {
namespace {

constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();

// Slab planes and cells per slab; graded cells, the middle slab too.
const Scalar planes[3][4] = {{0, 1, 2.5, 4}, {0, 0.8, 1.5, 3}, {-2, -1.2, -0.4, 0.5}};
const Label cells[3][3] = {{3, 4, 3}, {2, 3, 4}, {3, 4, 2}};
const Scalar gradings[3][3] = {{2, 1.3, 0.5}, {1.5, 0.8, 0.7}, {0.6, 1.2, 1.3}};

const Vec3 bodyLow(1, 0.8, -1.2), bodyHigh(2.5, 1.5, -0.4);
const Scalar bodyVolume = 1.5 * 0.7 * 0.8;
const Vec3 bodyCentroid = 0.5 * (bodyLow + bodyHigh);

PolyMesh cavityMesh()
{
    BlockMeshDescription d;
    auto v = [](int i, int j, int k) { return static_cast<Label>(i + 4 * j + 16 * k); };
    for (int k = 0; k < 4; ++k) {
        for (int j = 0; j < 4; ++j) {
            for (int i = 0; i < 4; ++i)
                d.vertices.emplace_back(planes[0][i], planes[1][j], planes[2][k]);
        }
    }
    // The block face of block (i, j, k) normal to `dir` at its low (side 0) or high side.
    auto blockFace = [&](std::array<int, 3> ijk, int dir, int side) {
        ijk[dir] += side;
        const int a = (dir + 1) % 3, b = (dir + 2) % 3;
        std::array<Label, 4> face{};
        const int corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int c = 0; c < 4; ++c) {
            std::array<int, 3> p = ijk;
            p[a] += corners[c][0];
            p[b] += corners[c][1];
            face[c] = v(p[0], p[1], p[2]);
        }
        return face;
    };
    BlockPatchDescription body{"body", PatchType::Wall, {}};
    BlockPatchDescription outer{"outer", PatchType::Patch, {}};
    for (int dir = 0; dir < 3; ++dir) {
        for (int side = 0; side < 2; ++side) body.faces.push_back(blockFace({1, 1, 1}, dir, side));
    }
    for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < 3; ++j) {
            for (int i = 0; i < 3; ++i) {
                if (i == 1 && j == 1 && k == 1) continue;
                d.blocks.push_back({{v(i, j, k), v(i + 1, j, k), v(i + 1, j + 1, k), v(i, j + 1, k),
                                     v(i, j, k + 1), v(i + 1, j, k + 1), v(i + 1, j + 1, k + 1),
                                     v(i, j + 1, k + 1)},
                                    {cells[0][i], cells[1][j], cells[2][k]},
                                    {gradings[0][i], gradings[1][j], gradings[2][k]}});
                const std::array<int, 3> ijk{i, j, k};
                for (int dir = 0; dir < 3; ++dir) {
                    if (ijk[dir] == 0) outer.faces.push_back(blockFace(ijk, dir, 0));
                    if (ijk[dir] == 2) outer.faces.push_back(blockFace(ijk, dir, 1));
                }
            }
        }
    }
    d.patches = {body, outer};
    return generateBlockMesh(d);
}

PolyMesh transformed(const PolyMesh& mesh, const Tensor3& rotation, const Vec3& translation)
{
    VectorList points;
    for (const Vec3& x : mesh.points()) points.push_back(rotation * x + translation);
    return PolyMesh(points, mesh.faces(), mesh.owner(), mesh.neighbour(), mesh.patches());
}

// Recursive summation of N terms errs by at most N eps Σ|terms| (Higham, Accuracy and
// Stability, 4.2); the factor 8 covers the few roundings inside each term.
Scalar roundOffBound(const PolyMesh& mesh, Label patch, Scalar termScale)
{
    return 8 * mesh.patches()[patch].size * eps * termScale;
}

// Σ |p_f − p_ref| |S_f| (and with |x_f − x_ref|) over the body: the size of the terms.
struct TermScales {
    Scalar force = 0, moment = 0;
};
TermScales termScales(const PolyMesh& mesh, Label patch, const ScalarList& p, const Vec3& ref)
{
    TermScales s;
    const Patch& pa = mesh.patches()[patch];
    for (Label f = pa.start; f < pa.start + pa.size; ++f) {
        const Scalar term = std::abs(p[f - mesh.nInternalFaces()]) * mesh.faceAreaMagnitudes()[f];
        s.force += term;
        s.moment += term * (mesh.faceCentres()[f] - ref).norm();
    }
    return s;
}

TEST(PatchForcesHydrostatic, TheMeshEnclosesTheBody)
{
    const PolyMesh mesh = cavityMesh();
    const Scalar outerVolume = 4 * 3 * 2.5;
    EXPECT_NEAR(mesh.totalVolume(), outerVolume - bodyVolume, 1e-12 * outerVolume);
    const Label body = mesh.findPatch("body");
    ASSERT_GE(body, 0);
    const Scalar area = 2 * (1.5 * 0.7 + 1.5 * 0.8 + 0.7 * 0.8);
    EXPECT_NEAR(patchArea(mesh, LabelList{body}), area, 1e-13 * area);
}

TEST(PatchForcesHydrostatic, PressureForceIsTheBuoyancyAndActsAtTheCentroid)
{
    const PolyMesh mesh = cavityMesh();
    const LabelList body = findPatches(mesh, {"body"});
    const Scalar rho = 998.2, g = 9.81, z0 = 0.3;
    // p = ρ g (z0 − z) from the solver's p_rgh formulation: p_rgh = ρ g z0 uniform.
    const Label nB = mesh.nBoundaryFacesWithValues();
    const ScalarList p = boundaryStaticPressure(mesh, ScalarList(nB, rho * g * z0),
                                                ScalarList(nB, rho), Vec3(0, 0, -g));
    const Vec3 ref(0.4, 2.2, -0.1);
    const RigidBodyLoad load = pressureLoad(mesh, body, p, ref);

    const Vec3 buoyancy(0, 0, rho * g * bodyVolume);
    const TermScales scale = termScales(mesh, body[0], p, ref);
    EXPECT_LT((load.force - buoyancy).norm(), roundOffBound(mesh, body[0], scale.force))
        << "force " << load.force.transpose();
    const Vec3 moment = (bodyCentroid - ref).cross(buoyancy);
    EXPECT_LT((load.moment - moment).norm(), roundOffBound(mesh, body[0], scale.moment))
        << "moment " << load.moment.transpose() << " expected " << moment.transpose();

    // A reference pressure does not change the force or moment on a closed body.
    const RigidBodyLoad gauge = pressureLoad(mesh, body, p, ref, rho * g * z0);
    EXPECT_LT((gauge.force - buoyancy).norm(), roundOffBound(mesh, body[0], scale.force));
    EXPECT_LT((gauge.moment - moment).norm(), roundOffBound(mesh, body[0], scale.moment));
}

TEST(PatchForcesHydrostatic, ConstantPressureOnTheClosedBodyGivesNoLoad)
{
    const PolyMesh mesh = cavityMesh();
    const LabelList body = findPatches(mesh, {"body"});
    const ScalarList p(mesh.nBoundaryFacesWithValues(), 101325.0);
    const Vec3 ref(-3, 1, 2);
    const RigidBodyLoad load = pressureLoad(mesh, body, p, ref);
    const TermScales scale = termScales(mesh, body[0], p, ref);
    EXPECT_LT(load.force.norm(), roundOffBound(mesh, body[0], scale.force));
    EXPECT_LT(load.moment.norm(), roundOffBound(mesh, body[0], scale.moment));
}

TEST(PatchForcesHydrostatic, RotatedMeshGivesTheRotatedLoad)
{
    // The same linear pressure and velocity fields carried along with the mesh: force
    // and moment (about the carried reference point) rotate with it, F' = R F, M' = R M.
    const PolyMesh mesh = cavityMesh();
    const Tensor3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    const Vec3 t(0.3, -1.1, 2.0);
    const PolyMesh moved = transformed(mesh, R, t);

    const Vec3 gradP(120, -340, -9790);
    const Scalar p0 = 2.0e4;
    Tensor3 gradU;
    gradU << 0.2, 1.3, -0.4, 0.5, -0.6, 0.9, -1.1, 0.3, 0.4;
    const Vec3 U0(1.5, -0.2, 0.1);
    // A quadratic part, so that the one-sided gradients on opposite faces differ and
    // the net viscous force is not zero by symmetry.
    const Vec3 q(0.3, -0.1, 0.2);
    auto velocity = [&](const Vec3& x) { return Vec3(U0 + gradU * x + q * x.squaredNorm()); };
    const Vec3 omega(0.05, -0.02, 0.3);
    const Vec3 ref(1.9, 1.0, -0.7);

    // Fields on the moved mesh evaluated at the pulled-back positions x = Rᵀ(x' − t).
    auto sample = [&](const PolyMesh& m, const Tensor3& rot, const Vec3& shift, ScalarList& p,
                      VectorList& uCells, VectorList& uB) {
        auto pullBack = [&](const Vec3& x) { return Vec3(rot.transpose() * (x - shift)); };
        for (const Vec3& x : m.cellCentres()) uCells.push_back(rot * velocity(pullBack(x)));
        for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f) {
            const Vec3 x = pullBack(m.faceCentres()[f]);
            p.push_back(p0 + gradP.dot(x));
            uB.push_back(rot * velocity(x));
        }
    };
    const ScalarList mu(mesh.nBoundaryFacesWithValues(), 1.1e-3);
    struct Result {
        PatchForces forces;
        TermScales pressure, viscous;  // Σ|terms| of each part
    };
    auto load = [&](const PolyMesh& m, const Tensor3& rot, const Vec3& shift) {
        ScalarList p;
        VectorList uCells, uB;
        sample(m, rot, shift, p, uCells, uB);
        ForceSettings s;
        s.referencePoint = rot * ref + shift;
        s.bodyAngularVelocity = rot * omega;
        s.referencePressure = 1.0e4;
        const LabelList body = findPatches(m, {"body"});
        Result r{computePatchForces(m, body, {p, mu, uCells, uB}, s), {}, {}};
        ScalarList gauge = p, viscousTerm(p.size(), 0.0);
        for (Scalar& value : gauge) value -= s.referencePressure;
        for (Label f = m.nInternalFaces(); f < m.nFaces(); ++f) {
            const Label b = f - m.nInternalFaces();
            viscousTerm[b] = mu[b] * ((uB[b] - uCells[m.owner()[f]]) * m.deltaCoeffs()[f] -
                                      s.bodyAngularVelocity.cross(m.faceAreas()[f].normalized()))
                                         .norm();
        }
        r.pressure = termScales(m, body[0], gauge, s.referencePoint);
        r.viscous = termScales(m, body[0], viscousTerm, s.referencePoint);
        return r;
    };
    const Result original = load(mesh, Tensor3::Identity(), Vec3::Zero());
    const Result rotated = load(moved, R, t);
    const PatchForces& f0 = original.forces;
    const PatchForces& f1 = rotated.forces;

    // The pressure force is −V ∇p on either mesh.
    const Label body = mesh.findPatch("body");
    EXPECT_LT((f0.pressure.force + bodyVolume * gradP).norm(),
              roundOffBound(mesh, body, original.pressure.force));
    // Moving the points rounds the coordinates to eps |x'|, which the area vectors (from
    // point differences) feel relative to the face size h: amplification |x'|max / h_min.
    Scalar xMax = 0, hMin = std::numeric_limits<Scalar>::max();
    for (const Vec3& x : moved.points()) xMax = std::max(xMax, x.norm());
    const Patch& bodyPatch = moved.patches()[body];
    for (Label f = bodyPatch.start; f < bodyPatch.start + bodyPatch.size; ++f) {
        hMin = std::min(hMin, std::sqrt(moved.faceAreaMagnitudes()[f]));
    }
    const Scalar amplification = xMax / hMin;
    auto bound = [&](Scalar scale) { return amplification * roundOffBound(mesh, body, scale); };
    EXPECT_LT((f1.pressure.force - R * f0.pressure.force).norm(), bound(original.pressure.force));
    EXPECT_LT((f1.pressure.moment - R * f0.pressure.moment).norm(),
              bound(original.pressure.moment));
    EXPECT_LT((f1.viscous.force - R * f0.viscous.force).norm(), bound(original.viscous.force));
    EXPECT_LT((f1.viscous.moment - R * f0.viscous.moment).norm(), bound(original.viscous.moment));
    // The viscous part is not trivially zero, so the comparison above has content.
    EXPECT_GT(f0.viscous.force.norm(), 1e-4);
    EXPECT_GT(f0.viscous.moment.norm(), 1e-4);
}

TEST(PatchForcesHydrostatic, BodyRotatingWithRigidlyRotatingFluidFeelsNoViscousLoad)
{
    // Zero stress in a rigid rotation; the cavity's cells are axis-aligned hexahedra, so
    // d ∥ n and the ω × n term cancels the one-sided gradient exactly.
    const PolyMesh mesh = cavityMesh();
    const LabelList body = findPatches(mesh, {"body"});
    const Vec3 omega(0.4, 0.9, -0.3), centre = bodyCentroid + Vec3(0.1, -0.2, 0.05);
    VectorList uCells, uB;
    for (const Vec3& x : mesh.cellCentres()) uCells.push_back(omega.cross(x - centre));
    for (Label f = mesh.nInternalFaces(); f < mesh.nFaces(); ++f) {
        uB.push_back(omega.cross(mesh.faceCentres()[f] - centre));
    }
    const Scalar mu = 1e-3;
    const ScalarList muB(mesh.nBoundaryFacesWithValues(), mu);
    ForceSettings s;
    s.referencePoint = centre;
    s.bodyAngularVelocity = omega;
    const RigidBodyLoad load = viscousLoad(mesh, body, muB, uCells, uB, s);
    const Scalar faceTerm = mu * omega.norm() * patchArea(mesh, body);  // Σ μ|ω||S_f|
    EXPECT_LT(load.force.norm(), roundOffBound(mesh, body[0], faceTerm));
    EXPECT_LT(load.moment.norm(), roundOffBound(mesh, body[0], 2 * faceTerm));

    // Without the correction: the spurious 2 μ V ω of the header.
    s.bodyAngularVelocity = Vec3::Zero();
    const RigidBodyLoad uncorrected = viscousLoad(mesh, body, muB, uCells, uB, s);
    EXPECT_LT((uncorrected.moment - 2 * mu * bodyVolume * omega).norm(),
              roundOffBound(mesh, body[0], 2 * faceTerm));
}

TEST(PatchForcesHydrostatic, WettedAreaBelowAWaterLineOnACellPlane)
{
    // The water line on the second graded cell plane above the body's bottom, so that
    // every side face is either wholly wet or wholly dry.
    const PolyMesh mesh = cavityMesh();
    const LabelList body = findPatches(mesh, {"body"});
    const ScalarList zPlanes = gradedEdgeParameters(cells[2][1], gradings[2][1]);
    const Scalar zWater = bodyLow.z() + zPlanes[2] * (bodyHigh.z() - bodyLow.z());
    ScalarList alpha(mesh.nBoundaryFacesWithValues());
    for (std::size_t b = 0; b < alpha.size(); ++b) {
        alpha[b] = mesh.faceCentres()[mesh.nInternalFaces() + b].z() < zWater ? 1.0 : 0.0;
    }
    const Scalar draught = zWater - bodyLow.z();
    const Scalar expected = 1.5 * 0.7 + 2 * (1.5 + 0.7) * draught;
    EXPECT_NEAR(wettedArea(mesh, body, alpha), expected, 1e-13 * expected);
}

}  // namespace
}  // namespace keelson
