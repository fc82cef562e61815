// BodyInTankMesh: validity and quality (MeshCheck), the body on the circle or sphere,
// second-order convergence of the volume and of the body's area, exact cell counts, tank
// walls and symmetry planes, patch names and types, and the settings' error messages.
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/mesh/BodyInTankMesh.h"
#include "solver/mesh/MeshCheck.h"

namespace keelson {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using Domain = SphereInTankSettings::Domain;

constexpr Scalar pi = std::numbers::pi;

Scalar patchArea(const PolyMesh& mesh, const std::string& name)
{
    const Label p = mesh.findPatch(name);
    EXPECT_GE(p, 0) << "no patch " << name;
    if (p < 0) return 0;
    Scalar area = 0;
    const Patch& patch = mesh.patches()[p];
    for (Label f = patch.start; f < patch.start + patch.size; ++f) {
        area += mesh.faceAreaMagnitudes()[f];
    }
    return area;
}

std::vector<std::pair<std::string, PatchType>> patchList(const PolyMesh& mesh)
{
    std::vector<std::pair<std::string, PatchType>> list;
    for (const Patch& p : mesh.patches()) list.emplace_back(p.name, p.type);
    return list;
}

// Largest |distance to the centre - R| over the body's points, relative to R (2D: the
// distance in the x-y plane).
Scalar bodyPointError(const PolyMesh& mesh, const Vec3& centre, Scalar radius, bool planar)
{
    const Patch& body = mesh.patches()[mesh.findPatch("body")];
    Scalar worst = 0;
    for (Label f = body.start; f < body.start + body.size; ++f) {
        for (Label v : mesh.faces()[f]) {
            Vec3 d = mesh.points()[v] - centre;
            if (planar) d.z() = 0;
            worst = std::max(worst, std::abs(d.norm() - radius) / radius);
        }
    }
    return worst;
}

// Observed orders log2(e_h / e_h/2) of a sequence of errors at halving cell sizes.
std::vector<Scalar> observedOrders(const std::vector<Scalar>& errors)
{
    std::vector<Scalar> orders;
    for (std::size_t i = 1; i < errors.size(); ++i) {
        orders.push_back(std::log2(errors[i - 1] / errors[i]));
    }
    return orders;
}

CylinderInTankSettings cylinderAtLevel(int level)
{
    CylinderInTankSettings s;
    s.nTheta = 16 << level;
    s.nRadial = 3 << level;
    for (TankWall& w : s.walls) w.cells = 2 << level;
    return s;
}

// The sphere with the tank flush with the cube (only the O-grid), where the volume and
// area errors come from: keeps the convergence study small.
SphereInTankSettings sphereAtLevel(int level, Domain domain)
{
    SphereInTankSettings s;
    s.tankMin = Vec3::Constant(-s.cubeHalfWidth);
    s.tankMax = Vec3::Constant(s.cubeHalfWidth);
    s.nTangential = 4 << level;
    s.nRadial = 2 << level;
    s.domain = domain;
    return s;
}

Scalar domainFraction(Domain domain)
{
    return domain == Domain::Full ? 1.0 : (domain == Domain::Half ? 0.5 : 0.25);
}

void printQuality(const std::string& what, const PolyMesh& mesh)
{
    const MeshCheckReport r = checkMesh(mesh);
    std::cout << what << ": " << mesh.nCells() << " cells, max non-orthogonality "
              << r.maxNonOrthogonality << " deg (average " << r.averageNonOrthogonality
              << "), max skewness " << r.maxSkewness << "\n";
}

// A radial line meets a cube face at up to arccos(1/sqrt(3)) = 54.7 deg at the cube's
// corners (45 deg at a square's); the rounded shells keep every face below that (header).
constexpr Scalar nearCubeCorner = 54.7;

// MeshCheck: no errors; non-orthogonality below `maxNonOrthogonality` (the brief's 45 deg
// for default settings, well below checkMesh's 70 deg warning, keeps the Laplacian's
// non-orthogonal correction mild), and skewness below checkMesh's warning level of 4.
void expectGoodQuality(const std::string& what, const PolyMesh& mesh, Scalar maxNonOrthogonality)
{
    const MeshCheckReport r = checkMesh(mesh);
    EXPECT_TRUE(r.ok()) << what << "\n" << r.errors();
    EXPECT_LT(r.maxNonOrthogonality, maxNonOrthogonality) << what;
    EXPECT_LT(r.maxSkewness, 4.0) << what;
    printQuality(what, mesh);
}

TEST(CylinderInTankMesh, DefaultSettingsGiveAGoodMesh)
{
    const CylinderInTankSettings s;
    const PolyMesh mesh = generateCylinderInTankMesh(s);
    expectGoodQuality("cylinder, default", mesh, 45.0);
    EXPECT_EQ(mesh.nSolvedDimensions(), 2);
    // 8 blocks of (nTheta/8) x nRadial around the circle, a 3 x 3 lattice minus the
    // square outside: (8 + nTheta/4 + 8)^2 - (nTheta/4)^2 cells.
    const Label across = 8 + s.nTheta / 4 + 8;
    EXPECT_EQ(mesh.nCells(), s.nTheta * s.nRadial + across * across - s.nTheta * s.nTheta / 16);
}

TEST(CylinderInTankMesh, PatchNamesAndTypesAsDocumented)
{
    CylinderInTankSettings s;
    EXPECT_EQ(patchList(generateCylinderInTankMesh(s)),
              (std::vector<std::pair<std::string, PatchType>>{{"body", PatchType::Wall},
                                                              {"left", PatchType::Wall},
                                                              {"right", PatchType::Wall},
                                                              {"bottom", PatchType::Wall},
                                                              {"atmosphere", PatchType::Patch},
                                                              {"frontAndBack", PatchType::Empty}}));
    s.halfDomain = true;
    s.walls[TankWall::XMax].patchName = "walls";
    s.walls[TankWall::YMin].patchName = "walls";
    EXPECT_EQ(patchList(generateCylinderInTankMesh(s)),
              (std::vector<std::pair<std::string, PatchType>>{{"body", PatchType::Wall},
                                                              {"walls", PatchType::Wall},
                                                              {"atmosphere", PatchType::Patch},
                                                              {"symmetryX", PatchType::Symmetry},
                                                              {"frontAndBack", PatchType::Empty}}));
}

TEST(CylinderInTankMesh, BodyPointsLieOnTheCircle)
{
    CylinderInTankSettings s;
    s.centre = Eigen::Vector2d(0.13, -0.07);
    s.radius = 0.17;
    s.squareHalfWidth = 0.3;
    for (CubeSphereMap map : {CubeSphereMap::Equiangular, CubeSphereMap::Gnomonic}) {
        s.map = map;
        const PolyMesh mesh = generateCylinderInTankMesh(s);
        // Round-off of a few operations on O(1) numbers.
        EXPECT_LT(bodyPointError(mesh, Vec3(0.13, -0.07, 0), s.radius, true), 1e-12);
    }
}

// The straight faces between body points cut the circle's segments off: the volume and
// the body's area err by O(h^2), and nothing else errs (the tank is a box).
TEST(CylinderInTankMesh, VolumeAndBodyAreaConvergeAtSecondOrder)
{
    for (bool half : {false, true}) {
        std::vector<Scalar> volumeErrors;
        std::vector<Scalar> areaErrors;
        for (int level = 0; level < 3; ++level) {
            CylinderInTankSettings s = cylinderAtLevel(level);
            s.halfDomain = half;
            const PolyMesh mesh = generateCylinderInTankMesh(s);
            const Scalar f = half ? 0.5 : 1.0;
            const Scalar tank = (s.tankMax - s.tankMin).prod() * s.thickness;
            const Scalar body = pi * s.radius * s.radius * s.thickness;
            volumeErrors.push_back(std::abs(mesh.totalVolume() - f * (tank - body)));
            areaErrors.push_back(
                std::abs(patchArea(mesh, "body") - f * 2 * pi * s.radius * s.thickness));
        }
        // Second order: the observed order of an O(h^2) error with its O(h^4) remainder
        // lies within a few percent of 2 at these resolutions (16..64 cells around).
        for (Scalar p : observedOrders(volumeErrors)) EXPECT_NEAR(p, 2.0, 0.05) << half;
        for (Scalar p : observedOrders(areaErrors)) EXPECT_NEAR(p, 2.0, 0.05) << half;
        std::cout << (half ? "half" : "full") << " cylinder: volume orders "
                  << observedOrders(volumeErrors)[0] << ", " << observedOrders(volumeErrors)[1]
                  << "; body area orders " << observedOrders(areaErrors)[0] << ", "
                  << observedOrders(areaErrors)[1] << "\n";
    }
}

TEST(CylinderInTankMesh, HalfDomainIsHalfTheFullOne)
{
    CylinderInTankSettings s;
    const PolyMesh full = generateCylinderInTankMesh(s);
    s.halfDomain = true;
    const PolyMesh half = generateCylinderInTankMesh(s);
    EXPECT_EQ(2 * half.nCells(), full.nCells());
    // The half mesh is the full one's mirror half, so to round-off.
    EXPECT_NEAR(half.totalVolume(), full.totalVolume() / 2, 1e-13 * full.totalVolume());
    EXPECT_NEAR(patchArea(half, "body"), patchArea(full, "body") / 2,
                1e-13 * patchArea(full, "body"));
    const Label sym = half.findPatch("symmetryX");
    ASSERT_GE(sym, 0);
    const Patch& p = half.patches()[sym];
    for (Label f = p.start; f < p.start + p.size; ++f) {
        for (Label v : half.faces()[f]) EXPECT_NEAR(half.points()[v].x(), 0.0, 1e-15);
        EXPECT_NEAR(half.faceAreas()[f].normalized().x(), -1.0, 1e-14);
    }
    // The symmetry plane spans the tank's height minus the circle's diameter.
    EXPECT_NEAR(patchArea(half, "symmetryX"), (1.2 - 2 * s.radius) * s.thickness, 1e-14);
}

TEST(CylinderInTankMesh, TankWallsHaveTheirExactAreas)
{
    CylinderInTankSettings s;
    s.tankMin = Eigen::Vector2d(-1.5, -0.8);
    s.tankMax = Eigen::Vector2d(2.5, 0.4);
    s.walls[TankWall::XMin].expansion = 3;
    s.walls[TankWall::XMax].cells = 20;
    s.walls[TankWall::YMin].expansion = 0.5;
    const PolyMesh mesh = generateCylinderInTankMesh(s);
    expectGoodQuality("cylinder, unequal tank", mesh, 45.0);
    EXPECT_NEAR(patchArea(mesh, "left"), 1.2 * s.thickness, 1e-14);
    EXPECT_NEAR(patchArea(mesh, "right"), 1.2 * s.thickness, 1e-14);
    EXPECT_NEAR(patchArea(mesh, "bottom"), 4.0 * s.thickness, 1e-14);
    EXPECT_NEAR(patchArea(mesh, "atmosphere"), 4.0 * s.thickness, 1e-14);
}

TEST(CylinderInTankMesh, WallFlushWithTheSquareHasNoLayer)
{
    CylinderInTankSettings s;
    s.tankMax.y() = s.squareHalfWidth;
    s.walls[TankWall::YMax].cells = 0;  // unused when flush
    const PolyMesh mesh = generateCylinderInTankMesh(s);
    expectGoodQuality("cylinder, top flush", mesh, 45.0);
    EXPECT_NEAR(patchArea(mesh, "atmosphere"), 1.2 * s.thickness, 1e-14);
    const Label across = 8 + s.nTheta / 4 + 8;
    const Label up = 8 + s.nTheta / 4;
    EXPECT_EQ(mesh.nCells(), s.nTheta * s.nRadial + across * up - s.nTheta * s.nTheta / 16);
}

TEST(SphereInTankMesh, DefaultSettingsGiveAGoodMesh)
{
    const SphereInTankSettings s;
    const PolyMesh mesh = generateSphereInTankMesh(s);
    expectGoodQuality("sphere, default", mesh, 45.0);
    EXPECT_EQ(mesh.nSolvedDimensions(), 3);
    // 6 n^2 nRadial O-grid cells and the 3 x 3 x 3 lattice minus the cube.
    const Label n = s.nTangential;
    const Label across = 8 + n + 8;
    EXPECT_EQ(mesh.nCells(), 6 * n * n * s.nRadial + across * across * across - n * n * n);
}

TEST(SphereInTankMesh, QuarterMeshesAreGoodWithEitherMap)
{
    for (CubeSphereMap map : {CubeSphereMap::Equiangular, CubeSphereMap::Gnomonic}) {
        for (Scalar expansion : {1.0, 4.0}) {
            SphereInTankSettings s;
            s.domain = Domain::Quarter;
            s.map = map;
            s.radialExpansion = expansion;
            const std::string what =
                std::string("sphere, quarter, ") +
                (map == CubeSphereMap::Equiangular ? "equiangular" : "gnomonic") +
                ", radialExpansion " + std::to_string(expansion);
            expectGoodQuality(what, generateSphereInTankMesh(s), nearCubeCorner);
        }
    }
}

// The header's claim: rounder shells lower the non-orthogonality near the cube's corners.
TEST(SphereInTankMesh, ShellRoundingLowersNonOrthogonality)
{
    SphereInTankSettings s;
    s.domain = Domain::Quarter;
    s.shellRounding = 1;
    const Scalar linear = checkMesh(generateSphereInTankMesh(s)).maxNonOrthogonality;
    s.shellRounding = 4;
    const Scalar rounded = checkMesh(generateSphereInTankMesh(s)).maxNonOrthogonality;
    std::cout << "quarter sphere: max non-orthogonality " << linear << " deg (shellRounding 1), "
              << rounded << " deg (4)\n";
    // The linear blend tends to the 54.7 deg at which radial lines meet the cube's corner
    // faces; rounding must take a visible part of it off (header: 50.7 -> 41.1 deg).
    EXPECT_GT(linear, 48.0);
    EXPECT_LT(rounded, linear - 5.0);
}

TEST(SphereInTankMesh, PatchNamesAndTypesAsDocumented)
{
    SphereInTankSettings s;
    s.nTangential = 4;
    s.nRadial = 2;
    for (TankWall& w : s.walls) w.cells = 2;
    const std::vector<std::pair<std::string, PatchType>> full{
        {"body", PatchType::Wall},       {"xMin", PatchType::Wall}, {"xMax", PatchType::Wall},
        {"yMin", PatchType::Wall},       {"yMax", PatchType::Wall}, {"bottom", PatchType::Wall},
        {"atmosphere", PatchType::Patch}};
    EXPECT_EQ(patchList(generateSphereInTankMesh(s)), full);
    s.domain = Domain::Half;
    EXPECT_EQ(patchList(generateSphereInTankMesh(s)),
              (std::vector<std::pair<std::string, PatchType>>{{"body", PatchType::Wall},
                                                              {"xMin", PatchType::Wall},
                                                              {"xMax", PatchType::Wall},
                                                              {"yMax", PatchType::Wall},
                                                              {"bottom", PatchType::Wall},
                                                              {"atmosphere", PatchType::Patch},
                                                              {"symmetryY", PatchType::Symmetry}}));
    s.domain = Domain::Quarter;
    for (int side : {1, 3, 4}) s.walls[side].patchName = "walls";
    EXPECT_EQ(patchList(generateSphereInTankMesh(s)),
              (std::vector<std::pair<std::string, PatchType>>{{"body", PatchType::Wall},
                                                              {"walls", PatchType::Wall},
                                                              {"atmosphere", PatchType::Patch},
                                                              {"symmetryX", PatchType::Symmetry},
                                                              {"symmetryY", PatchType::Symmetry}}));
}

TEST(SphereInTankMesh, BodyPointsLieOnTheSphere)
{
    SphereInTankSettings s;
    s.centre = Vec3(0.05, -0.02, 1.0);
    s.radius = 0.13;
    s.cubeHalfWidth = 0.25;
    s.tankMin = Vec3(-0.5, -0.5, -0.4);
    s.tankMax = Vec3(0.5, 0.6, 1.6);
    s.nTangential = 8;
    for (TankWall& w : s.walls) w.cells = 3;
    for (Domain domain : {Domain::Full, Domain::Quarter}) {
        for (CubeSphereMap map : {CubeSphereMap::Equiangular, CubeSphereMap::Gnomonic}) {
            s.domain = domain;
            s.map = map;
            const PolyMesh mesh = generateSphereInTankMesh(s);
            // Round-off of a few operations on O(1) numbers.
            EXPECT_LT(bodyPointError(mesh, s.centre, s.radius, false), 1e-12);
        }
    }
}

TEST(SphereInTankMesh, VolumeAndBodyAreaConvergeAtSecondOrder)
{
    for (Domain domain : {Domain::Full, Domain::Half, Domain::Quarter}) {
        std::vector<Scalar> volumeErrors;
        std::vector<Scalar> areaErrors;
        for (int level = 0; level < 3; ++level) {
            const SphereInTankSettings s = sphereAtLevel(level, domain);
            const PolyMesh mesh = generateSphereInTankMesh(s);
            const Scalar f = domainFraction(domain);
            const Scalar r = s.radius;
            const Scalar tank = (s.tankMax - s.tankMin).prod();
            volumeErrors.push_back(
                std::abs(mesh.totalVolume() - f * (tank - 4 * pi * r * r * r / 3)));
            areaErrors.push_back(std::abs(patchArea(mesh, "body") - f * 4 * pi * r * r));
        }
        const std::vector<Scalar> volumeOrders = observedOrders(volumeErrors);
        const std::vector<Scalar> areaOrders = observedOrders(areaErrors);
        std::cout << "sphere (" << domainFraction(domain) << "): volume orders " << volumeOrders[0]
                  << ", " << volumeOrders[1] << "; body area orders " << areaOrders[0] << ", "
                  << areaOrders[1] << "\n";
        // From 4 to 16 cells along a cube edge the O(h^4) remainder still shows in the
        // first pair; the second pair is within a few percent of 2.
        EXPECT_NEAR(volumeOrders[1], 2.0, 0.1);
        EXPECT_NEAR(areaOrders[1], 2.0, 0.1);
        EXPECT_GT(volumeOrders[0], 1.8);
        EXPECT_GT(areaOrders[0], 1.8);
    }
}

TEST(SphereInTankMesh, HalfAndQuarterAreMirrorPartsOfTheFullMesh)
{
    SphereInTankSettings s;
    s.nTangential = 8;
    s.nRadial = 6;
    for (TankWall& w : s.walls) w.cells = 4;
    const PolyMesh full = generateSphereInTankMesh(s);
    for (Domain domain : {Domain::Half, Domain::Quarter}) {
        s.domain = domain;
        const PolyMesh part = generateSphereInTankMesh(s);
        const Scalar f = domainFraction(domain);
        EXPECT_EQ(part.nCells(), f * full.nCells());
        EXPECT_NEAR(part.totalVolume(), f * full.totalVolume(), 1e-13 * full.totalVolume());
        EXPECT_NEAR(patchArea(part, "body"), f * patchArea(full, "body"),
                    1e-13 * patchArea(full, "body"));
        EXPECT_NEAR(patchArea(part, "atmosphere"), f * 1.44, 1e-13);
    }
}

TEST(SphereInTankMesh, SymmetryPlanesArePlanarAndOnTheirPlanes)
{
    SphereInTankSettings s;
    s.centre = Vec3(0.1, -0.05, 0.3);
    s.tankMin = Vec3(-0.6, -0.6, -1.0);
    s.tankMax = Vec3(0.7, 0.5, 0.8);
    s.domain = Domain::Quarter;
    const PolyMesh mesh = generateSphereInTankMesh(s);
    for (int axis : {0, 1}) {
        const std::string name = axis == 0 ? "symmetryX" : "symmetryY";
        const Label index = mesh.findPatch(name);
        ASSERT_GE(index, 0) << name;
        const Patch& p = mesh.patches()[index];
        EXPECT_EQ(p.type, PatchType::Symmetry);
        for (Label f = p.start; f < p.start + p.size; ++f) {
            // The points are the block corners' trilinear blend: round-off of O(1) numbers.
            for (Label v : mesh.faces()[f]) {
                EXPECT_NEAR(mesh.points()[v][axis], s.centre[axis], 1e-15);
            }
            EXPECT_NEAR(mesh.faceAreas()[f].normalized()[axis], -1.0, 1e-14);
        }
        // The plane's part of the tank minus a quarter of the sphere's great circle.
        const Scalar width = s.tankMax[1 - axis] - s.centre[1 - axis];
        const Scalar height = s.tankMax.z() - s.tankMin.z();
        const Scalar expected = width * height - pi * s.radius * s.radius / 2;
        // The circle's segments cut off by straight edges: O(h^2), with h = R pi / 32 here.
        EXPECT_NEAR(patchArea(mesh, name), expected, 1e-2 * pi * s.radius * s.radius / 2);
    }
}

TEST(SphereInTankMesh, TallTankWithUnequalWallLayers)
{
    // The water entry: R = 0.1 m, released 1 m above the free surface, a drop of 1.2 m.
    SphereInTankSettings s;
    s.radius = 0.1;
    s.cubeHalfWidth = 0.2;
    s.centre = Vec3(0, 0, 1.1);
    s.tankMin = Vec3(-0.8, -0.8, -0.8);
    s.tankMax = Vec3(0.8, 0.8, 1.6);
    s.domain = Domain::Quarter;
    s.nTangential = 16;
    s.nRadial = 12;
    s.walls[TankWall::XMax] = {"walls", PatchType::Wall, 10, 3.0};
    s.walls[TankWall::YMax] = {"walls", PatchType::Wall, 10, 3.0};
    s.walls[TankWall::ZMin] = {"walls", PatchType::Wall, 40, 2.0};
    s.walls[TankWall::ZMax] = {"atmosphere", PatchType::Patch, 6, 2.0};
    const auto start = std::chrono::steady_clock::now();
    const PolyMesh mesh = generateSphereInTankMesh(s);
    const Scalar seconds =
        std::chrono::duration<Scalar>(std::chrono::steady_clock::now() - start).count();
    std::cout << "water-entry quarter tank: generated in " << seconds << " s\n";
    expectGoodQuality("sphere, water-entry quarter tank", mesh, 45.0);
    const Label along = s.nTangential / 2 + 10;
    const Label up = 40 + s.nTangential + 6;
    const Label oGrid = 6 * s.nTangential * s.nTangential * s.nRadial / 4;
    EXPECT_EQ(mesh.nCells(), oGrid + along * along * up -
                                 (s.nTangential / 2) * (s.nTangential / 2) * s.nTangential);
    const Scalar tank = 0.8 * 0.8 * 2.4;
    EXPECT_NEAR(patchArea(mesh, "atmosphere"), 0.64, 1e-13);
    EXPECT_NEAR(patchArea(mesh, "walls"), 2 * 0.8 * 2.4 + 0.64, 1e-13);
    // The O-grid's volume error at this resolution (h = pi R / 32): below 1 % of the body's.
    const Scalar body = pi * s.radius * s.radius * s.radius / 3;
    EXPECT_NEAR(mesh.totalVolume(), tank - body, 1e-2 * body);
}

// Each bad setting is named in the message.
TEST(BodyInTankSettings, BadSettingsAreRejectedWithTheParameterNamed)
{
    auto expectError = [](const std::function<void(SphereInTankSettings&)>& change,
                          const std::string& parameter) {
        SphereInTankSettings s;
        change(s);
        try {
            generateSphereInTankMesh(s);
            ADD_FAILURE() << "no error for " << parameter;
        } catch (const std::invalid_argument& e) {
            EXPECT_THAT(e.what(), AllOf(HasSubstr("sphere-in-tank"), HasSubstr(parameter)));
        }
    };
    expectError([](auto& s) { s.radius = 0; }, "radius");
    expectError([](auto& s) { s.radius = std::nan(""); }, "radius");
    expectError([](auto& s) { s.cubeHalfWidth = 0.1; }, "cubeHalfWidth");
    expectError([](auto& s) { s.tankMax.z() = 0.1; }, "inside the tank");
    expectError([](auto& s) { s.centre.x() = 0.5; }, "inside the tank");
    expectError([](auto& s) { s.nTangential = 7; }, "nTangential");
    expectError([](auto& s) { s.nTangential = 0; }, "nTangential");
    expectError([](auto& s) { s.nRadial = 0; }, "nRadial");
    expectError([](auto& s) { s.radialExpansion = -1; }, "radialExpansion");
    expectError([](auto& s) { s.shellRounding = 0.5; }, "shellRounding");
    expectError([](auto& s) { s.walls[TankWall::ZMin].cells = 0; }, "walls[z-min].cells");
    expectError([](auto& s) { s.walls[TankWall::XMax].expansion = 0; }, "walls[x-max].expansion");
    expectError([](auto& s) { s.bodyPatchName = ""; }, "bodyPatchName");
    expectError([](auto& s) { s.walls[TankWall::YMax].patchName = "body"; },
                "walls[y-max].patchName");
    expectError([](auto& s) { s.walls[TankWall::XMin].patchName = "symmetryY"; },
                "walls[x-min].patchName");
    expectError([](auto& s) { s.walls[TankWall::ZMax].patchName = "xMin"; },
                "walls[z-max].patchName");
    expectError([](auto& s) { s.walls[TankWall::ZMax].patchType = PatchType::Empty; },
                "walls[z-max].patchType");

    // A wall cut away by a symmetry plane needs no layer.
    SphereInTankSettings quarter;
    quarter.domain = Domain::Quarter;
    quarter.walls[TankWall::XMin].cells = 0;
    quarter.walls[TankWall::YMin].cells = 0;
    EXPECT_NO_THROW(generateSphereInTankMesh(quarter));

    auto expectCylinderError = [](const std::function<void(CylinderInTankSettings&)>& change,
                                  const std::string& parameter) {
        CylinderInTankSettings s;
        change(s);
        try {
            generateCylinderInTankMesh(s);
            ADD_FAILURE() << "no error for " << parameter;
        } catch (const std::invalid_argument& e) {
            EXPECT_THAT(e.what(), AllOf(HasSubstr("cylinder-in-tank"), HasSubstr(parameter)));
        }
    };
    expectCylinderError([](auto& s) { s.thickness = 0; }, "thickness");
    expectCylinderError([](auto& s) { s.nTheta = 60; }, "nTheta");
    expectCylinderError([](auto& s) { s.squareHalfWidth = 0.05; }, "squareHalfWidth");
    expectCylinderError([](auto& s) { s.tankMin.x() = -0.1; }, "inside the tank");
    expectCylinderError([](auto& s) { s.walls[TankWall::YMin].cells = -2; }, "walls[y-min].cells");
    expectCylinderError([](auto& s) { s.walls[TankWall::XMin].patchName = "frontAndBack"; },
                        "walls[x-min].patchName");
}

}  // namespace
}  // namespace keelson
