// Axisymmetric wedge meshes (issue 3, patch type wedge): the revolved meridian mesh has the
// exact polyhedral geometry of AxisymmetricWedge.h, passes the mesh check, turns the cells
// on the axis into prisms, and moves with its points kept in the wedge's planes.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "solver/mesh/AxisymmetricSphereInTank.h"
#include "solver/mesh/AxisymmetricWedge.h"
#include "solver/mesh/BlockMesher.h"
#include "solver/mesh/MeshCheck.h"
#include "solver/meshMotion/MeshMotion.h"

using namespace keelson;

namespace {

constexpr Scalar pi = std::numbers::pi;

// The meridian of a frustum: r from 0 to R1 at z = 0 and to R2 at z = H, graded both ways
// (x = r, y = z, one cell thick in z).
PolyMesh frustumMeridian(Scalar R1, Scalar R2, Scalar H, Label nr, Label nz)
{
    BlockMeshDescription d;
    d.vertices = {Vec3(0, 0, 0),  Vec3(R1, 0, 0),  Vec3(R2, H, 0),  Vec3(0, H, 0),
                  Vec3(0, 0, 0.1), Vec3(R1, 0, 0.1), Vec3(R2, H, 0.1), Vec3(0, H, 0.1)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {nr, nz, 1}, {0.5, 2.0, 1}}};
    d.patches = {{"axis", PatchType::Symmetry, {{0, 4, 7, 3}}},
                 {"side", PatchType::Wall, {{1, 2, 6, 5}}},
                 {"bottom", PatchType::Wall, {{0, 1, 5, 4}}},
                 {"top", PatchType::Patch, {{3, 7, 6, 2}}}};
    d.defaultPatchName = "frontAndBack";
    return generateBlockMesh(d);
}

// ∫ r dA over a polygon of the meridian plane (r, z), by Green's theorem:
// (1/6) Σ (r_i + r_{i+1}) (r_i z_{i+1} − r_{i+1} z_i), taken positive.
Scalar radialMoment(const std::vector<Eigen::Vector2d>& polygon)
{
    Scalar sum = 0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Eigen::Vector2d& a = polygon[i];
        const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
        sum += (a.x() + b.x()) * (a.x() * b.y() - b.x() * a.y());
    }
    return std::abs(sum) / 6.0;
}

// ∫ r dA of every meridian cell, from its face on the lower side of the thickness.
ScalarList cellRadialMoments(const PolyMesh& meridian)
{
    ScalarList moments(meridian.nCells(), 0.0);
    for (const Patch& patch : meridian.patches()) {
        if (patch.type != PatchType::Empty) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const auto& face = meridian.faces()[f];
            if (meridian.points()[face[0]].z() > 1e-12) continue;
            std::vector<Eigen::Vector2d> polygon;
            for (Label p : face) polygon.emplace_back(meridian.points()[p].x(), meridian.points()[p].y());
            moments[meridian.owner()[f]] = radialMoment(polygon);
        }
    }
    return moments;
}

}  // namespace

TEST(AxisymmetricWedge, CellVolumesAreThoseOfTheRevolvedMeridianCellsToRoundOff)
{
    const Scalar R1 = 0.3, R2 = 0.2, H = 0.5;
    const PolyMesh meridian = frustumMeridian(R1, R2, H, 6, 5);
    for (const Scalar angle : {5.0, 2.0, 30.0}) {
        WedgeSettings s;
        s.angleDegrees = angle;
        const PolyMesh wedge = revolveToWedge(meridian, s);
        ASSERT_EQ(wedge.nCells(), meridian.nCells());
        const Scalar alpha = angle * pi / 180;
        // V = sin(angle) ∫_P r dA per cell (AxisymmetricWedge.h); round-off of the pyramid
        // sums is ~1e-15 of a cell's volume.
        const ScalarList moments = cellRadialMoments(meridian);
        Scalar worst = 0;
        for (Label c = 0; c < wedge.nCells(); ++c) {
            const Scalar exact = std::sin(alpha) * moments[c];
            worst = std::max(worst, std::abs(wedge.cellVolumes()[c] - exact) / exact);
        }
        EXPECT_LT(worst, 1e-12) << angle << " degrees";
        // The whole against the frustum's exact volume π H (R1² + R1 R2 + R2²) / 3: the
        // wedge holds sin(angle)/(2π) of the solid of revolution.
        const Scalar frustum = pi * H * (R1 * R1 + R1 * R2 + R2 * R2) / 3;
        EXPECT_NEAR(wedge.totalVolume(), std::sin(alpha) / (2 * pi) * frustum, 1e-13 * frustum)
            << angle << " degrees";
    }
}

TEST(AxisymmetricWedge, FaceAreasAreThoseOfTheExactTrapeziaAndSides)
{
    const Scalar R1 = 0.3, R2 = 0.2, H = 0.5;
    const PolyMesh meridian = frustumMeridian(R1, R2, H, 6, 5);
    const PolyMesh wedge = revolveToWedge(meridian);
    const Scalar beta = 2.5 * pi / 180;
    const Label side = wedge.findPatch("side");
    ASSERT_GE(side, 0);
    // The side wall's faces come from the meridian edges (r1, z1)-(r2, z2): area
    // (r1 + r2) sin β sqrt((r2 − r1)² cos² β + (z2 − z1)²); summed, the conical wall of
    // the frustum, sin β / (β) times angle/(2π) of its lateral area to O(β²).
    const Patch& patch = wedge.patches()[side];
    Scalar sum = 0;
    for (Label f = patch.start; f < patch.start + patch.size; ++f) {
        const auto& face = wedge.faces()[f];
        ASSERT_EQ(face.size(), 4u);
        Scalar rMin = 1e9, rMax = 0, zMin = 1e9, zMax = -1e9;
        for (Label p : face) {
            const Vec3& x = wedge.points()[p];
            rMin = std::min(rMin, std::hypot(x.x(), x.y()));
            rMax = std::max(rMax, std::hypot(x.x(), x.y()));
            zMin = std::min(zMin, x.z());
            zMax = std::max(zMax, x.z());
        }
        const Scalar dr = rMax - rMin, dz = zMax - zMin;
        const Scalar exact = (rMin + rMax) * std::sin(beta) *
                             std::sqrt(dr * dr * std::cos(beta) * std::cos(beta) + dz * dz);
        EXPECT_NEAR(wedge.faceAreaMagnitudes()[f], exact, 1e-14 * exact);
        sum += wedge.faceAreaMagnitudes()[f];
    }
    const Scalar lateral = pi * (R1 + R2) * std::hypot(R1 - R2, H);
    EXPECT_NEAR(sum / (lateral * 2 * beta / (2 * pi)), 1.0, 1e-3);  // 1 - sin β/β = 3e-4
    // The sides: each is a meridian cell's polygon, rotated.
    for (const char* name : {"front", "back"}) {
        const Label p = wedge.findPatch(name);
        ASSERT_GE(p, 0) << name;
        EXPECT_EQ(wedge.patches()[p].type, PatchType::Wedge);
        Scalar area = 0;
        for (Label f = wedge.patches()[p].start; f < wedge.patches()[p].start + wedge.patches()[p].size; ++f) {
            area += wedge.faceAreaMagnitudes()[f];
            // Outward normal e_θ(±β) (front, y > 0) and -e_θ(-β) (back).
            const Vec3 n = wedge.faceAreas()[f].normalized();
            const Scalar sign = std::string(name) == "front" ? 1.0 : -1.0;
            EXPECT_NEAR(n.x(), -std::sin(beta), 1e-14);
            EXPECT_NEAR(n.y(), sign * std::cos(beta), 1e-14);
        }
        EXPECT_NEAR(area, 0.5 * (R1 + R2) * H, 1e-14);
    }
}

TEST(AxisymmetricWedge, CellsOnTheAxisArePrismsAndTheMeshPassesTheCheck)
{
    const PolyMesh meridian = frustumMeridian(0.3, 0.2, 0.5, 6, 5);
    const PolyMesh wedge = revolveToWedge(meridian);
    const MeshCheckReport report = checkMesh(wedge);
    EXPECT_TRUE(report.ok()) << report.summary();
    EXPECT_EQ(report.nZeroAreaFaces, 0);
    EXPECT_EQ(wedge.findPatch("axis"), -1);  // collapsed onto the axis and dropped
    // Axis points are merged: 6 + 1 points per row of the meridian's 7 x 6 x 2 become
    // 6 x 2 + 1.
    EXPECT_EQ(wedge.nPoints(), meridian.nPoints() - 6);
    Label prisms = 0;
    for (Label c = 0; c < wedge.nCells(); ++c) {
        const auto& faces = wedge.cellFaces()[c];
        bool onAxis = false;
        for (Label f : faces) {
            for (Label p : wedge.faces()[f]) {
                onAxis = onAxis || (wedge.points()[p].x() == 0 && wedge.points()[p].y() == 0);
            }
        }
        if (onAxis) {
            ++prisms;
            EXPECT_EQ(faces.size(), 5u) << "cell " << c;
            Label triangles = 0;
            for (Label f : faces) triangles += wedge.faces()[f].size() == 3;
            EXPECT_EQ(triangles, 2) << "cell " << c;
        } else {
            EXPECT_EQ(faces.size(), 6u) << "cell " << c;
        }
        EXPECT_NEAR(wedge.cellCentres()[c].y(), 0.0, 1e-15);  // on the centre plane
    }
    EXPECT_EQ(prisms, 5);
}

TEST(AxisymmetricWedge, RejectsMeshesThatAreNotMeridianSections)
{
    // Crossing the axis.
    BlockMeshDescription d;
    d.vertices = {Vec3(-0.1, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-0.1, 1, 0),
                  Vec3(-0.1, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(-0.1, 1, 1)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {2, 2, 1}, {1, 1, 1}}};
    d.patches = {{"walls", PatchType::Wall, {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}}}};
    try {
        revolveToWedge(generateBlockMesh(d));
        FAIL() << "a mesh at r < 0 was revolved";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("r = -0.1 < 0"), std::string::npos) << e.what();
    }
    // Not 2D in the given plane: the same block, 3D (no empty patch).
    d.vertices[0].x() = d.vertices[3].x() = d.vertices[4].x() = d.vertices[7].x() = 0;
    d.blocks[0].cells = {2, 2, 2};
    d.defaultPatchType = PatchType::Wall;
    EXPECT_THROW(revolveToWedge(generateBlockMesh(d)), std::invalid_argument);
    WedgeSettings wide;
    wide.angleDegrees = 90;
    EXPECT_THROW(revolveToWedge(frustumMeridian(0.3, 0.2, 0.5, 2, 2), wide), std::invalid_argument);
}

TEST(AxisymmetricSphereInTank, IsTheRevolvedMeridianHalfOfTheCircleInTank)
{
    AxisymmetricSphereInTankSettings s;
    s.radius = 0.1;
    s.squareHalfWidth = 0.16;
    s.tankRadius = 0.6;
    s.tankBottom = -0.5;
    s.tankTop = 0.35;
    s.nTangential = 8;
    s.nRadial = 6;
    const PolyMesh mesh = generateAxisymmetricSphereInTankMesh(s);
    EXPECT_TRUE(checkMesh(mesh).ok()) << checkMesh(mesh).summary();
    ASSERT_EQ(mesh.patches().size(), 6u);
    const char* names[] = {"body", "side", "bottom", "atmosphere", "front", "back"};
    for (int i = 0; i < 6; ++i) EXPECT_EQ(mesh.patches()[i].name, names[i]);
    // Per cell exactly sin(angle) ∫ r dA of its meridian cell.
    const PolyMesh meridian = generateCylinderInTankMesh(meridianSection(s));
    ASSERT_EQ(mesh.nCells(), meridian.nCells());
    const ScalarList moments = cellRadialMoments(meridian);
    const Scalar alpha = 5 * pi / 180;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        ASSERT_NEAR(mesh.cellVolumes()[c], std::sin(alpha) * moments[c], 1e-12 * moments[c]);
    }
    // The whole: the cylinder less the sphere. The sphere's meridian is a polygon of 16
    // chords of about θ = 11.25 degrees (2 nTangential), short of the circle's area by
    // about θ²/6 = 0.64 %: bound 2 % of the sphere.
    const Scalar sphere = 4.0 / 3.0 * pi * std::pow(0.1, 3);
    const Scalar exact = pi * 0.36 * 0.85 - sphere;
    const Scalar wedgeFraction = std::sin(alpha) / (2 * pi);
    EXPECT_NEAR(mesh.totalVolume() / wedgeFraction, exact, 0.02 * sphere);
    // Body points on the sphere, to round-off.
    const Patch& body = mesh.patches()[0];
    for (Label f = body.start; f < body.start + body.size; ++f) {
        for (Label p : mesh.faces()[f]) {
            const Vec3& x = mesh.points()[p];
            const Scalar r = std::hypot(x.x(), x.y());
            // The point lies on the circle of radius 0.1 in its own side plane.
            EXPECT_NEAR(std::hypot(r, x.z()), 0.1, 1e-14);
        }
    }
}

TEST(AxisymmetricWedge, MeshMotionKeepsThePointsInTheWedgePlanes)
{
    AxisymmetricSphereInTankSettings s;
    s.radius = 0.1;
    s.squareHalfWidth = 0.16;
    s.tankRadius = 0.4;
    s.tankBottom = -0.4;
    s.tankTop = 0.3;
    s.nTangential = 6;
    s.nRadial = 4;
    const PolyMesh mesh = generateAxisymmetricSphereInTankMesh(s);
    MeshMotionSettings settings;
    settings.movingPatches = {"body"};
    settings.slipPatches = {"side"};
    const MeshMotion motion(mesh, settings);
    // Axis points: two wedge normals (they slide along the axis only); other side points one.
    const Scalar tanBeta = std::tan(2.5 * pi / 180);
    Label axisPoints = 0;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Vec3& x = mesh.points()[p];
        if (motion.boundary().role[p] != PointMotionRole::Slip) continue;
        if (x.x() == 0 && x.y() == 0) {
            ++axisPoints;
            EXPECT_EQ(motion.boundary().slipNormals[p].size(), 2u) << "axis point " << p;
        }
    }
    EXPECT_GT(axisPoints, 0);
    // Heave by 0.02 m: points stay on their side planes y = ±x tan β, the axis on the axis.
    const MeshMotionResult moved =
        motion.pointsFor(Tensor3::Identity(), Vec3::Zero(), Vec3(0, 0, 0.02));
    Scalar worstPlane = 0, worstAxis = 0, bodyMove = 0;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Vec3& x0 = mesh.points()[p];
        const Vec3& x = moved.points[p];
        if (x0.x() == 0 && x0.y() == 0) {
            worstAxis = std::max(worstAxis, std::hypot(x.x(), x.y()));
        } else if (x0.y() != 0) {
            worstPlane = std::max(worstPlane, std::abs(std::abs(x.y()) - x.x() * tanBeta));
        }
        bodyMove = std::max(bodyMove, x.z() - x0.z());
    }
    // Round-off of the conjugate-gradient solve (tolerance 1e-10 of a 0.02 m motion).
    EXPECT_LT(worstAxis, 1e-12);
    EXPECT_LT(worstPlane, 1e-12);
    EXPECT_NEAR(bodyMove, 0.02, 1e-12);
}
