// BlockMesher: counts, volumes, orientation, ordering and error handling. The
// point-by-point comparison with OpenFOAM's blockMesh output lives in
// tests/unit/io/PolyMeshBlockMeshFixtureTest.cpp (it needs the polyMesh reader).
#include <cmath>
#include <numeric>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/mesh/BlockMesher.h"
#include "tests/unit/solver/BlockMesherTestCases.h"

namespace keelson {
namespace {

using ::testing::HasSubstr;

using meshtest::boxVertices;
using meshtest::damBreakDescription;

// Sum of each cell's outward area vectors; zero for a closed cell.
VectorList cellAreaSums(const PolyMesh& mesh)
{
    VectorList sums(mesh.nCells(), Vec3::Zero());
    for (Label f = 0; f < mesh.nFaces(); ++f) sums[mesh.owner()[f]] += mesh.faceAreas()[f];
    for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
        sums[mesh.neighbour()[f]] -= mesh.faceAreas()[f];
    }
    return sums;
}

void expectUpperTriangular(const PolyMesh& mesh)
{
    for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
        ASSERT_LT(mesh.owner()[f], mesh.neighbour()[f]) << "face " << f;
        if (f > 0) {
            const bool ordered = mesh.owner()[f - 1] < mesh.owner()[f] ||
                                 (mesh.owner()[f - 1] == mesh.owner()[f] &&
                                  mesh.neighbour()[f - 1] < mesh.neighbour()[f]);
            ASSERT_TRUE(ordered) << "faces " << f - 1 << " and " << f << " out of order";
        }
    }
}

// Every face's area vector must point from its owner's centre towards the neighbour's
// centre (or out of the domain on the boundary).
void expectOutwardFaces(const PolyMesh& mesh)
{
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        const Vec3& cP = mesh.cellCentres()[mesh.owner()[f]];
        const Vec3 d = f < mesh.nInternalFaces() ? Vec3(mesh.cellCentres()[mesh.neighbour()[f]] - cP)
                                                 : Vec3(mesh.faceCentres()[f] - cP);
        ASSERT_GT(d.dot(mesh.faceAreas()[f]), 0.0) << "face " << f;
    }
}

TEST(GradedEdgeParameters, UniformWithoutGrading)
{
    const ScalarList l = gradedEdgeParameters(4, 1.0);
    ASSERT_EQ(l.size(), 5u);
    for (int i = 0; i <= 4; ++i) EXPECT_DOUBLE_EQ(l[i], i / 4.0);
}

TEST(GradedEdgeParameters, LastOverFirstWidthIsTheExpansionRatio)
{
    for (Scalar ratio : {0.2, 3.0, 1.0 + 1e-9}) {
        const ScalarList l = gradedEdgeParameters(10, ratio);
        EXPECT_EQ(l.front(), 0.0);
        EXPECT_EQ(l.back(), 1.0);
        const Scalar first = l[1] - l[0];
        const Scalar last = l[10] - l[9];
        // Widths are differences of numbers of order 1: relative error ~ 10 eps / width.
        EXPECT_NEAR(last / first, ratio, 1e-12 * ratio) << "ratio " << ratio;
        const Scalar r = std::pow(ratio, 1.0 / 9.0);
        for (int i = 1; i < 10; ++i) {
            EXPECT_NEAR((l[i + 1] - l[i]) / (l[i] - l[i - 1]), r, 1e-12) << "cell " << i;
        }
    }
}

TEST(BlockMesher, SingleBlockBoxCountsVolumesAndOrder)
{
    BlockMeshDescription d;
    d.convertToMeters = 2.0;
    d.vertices = boxVertices({0, 0, 0}, {1, 2, 3});
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {2, 3, 4}, {1, 1, 1}}};
    d.patches = {{"bottom", PatchType::Wall, {{0, 3, 2, 1}}}, {"top", PatchType::Patch, {{4, 5, 6, 7}}}};
    const PolyMesh mesh = generateBlockMesh(d);

    EXPECT_EQ(mesh.nCells(), 24);
    EXPECT_EQ(mesh.nPoints(), 3 * 4 * 5);
    // Internal faces of an nx x ny x nz grid: (nx-1) ny nz + nx (ny-1) nz + nx ny (nz-1).
    EXPECT_EQ(mesh.nInternalFaces(), 1 * 3 * 4 + 2 * 2 * 4 + 2 * 3 * 3);
    ASSERT_EQ(mesh.patches().size(), 3u);
    EXPECT_EQ(mesh.patches()[0].name, "bottom");
    EXPECT_EQ(mesh.patches()[0].size, 6);
    EXPECT_EQ(mesh.patches()[1].size, 6);
    EXPECT_EQ(mesh.patches()[2].name, "defaultFaces");
    EXPECT_EQ(mesh.patches()[2].type, PatchType::Empty);
    EXPECT_EQ(mesh.patches()[2].size, 2 * (3 * 4 + 2 * 4));
    // Volume 2 x 4 x 6 m^3, summed from 24 cells: round-off ~ 24 eps.
    EXPECT_NEAR(mesh.totalVolume(), 48.0, 1e-12);
    for (Scalar v : mesh.cellVolumes()) EXPECT_NEAR(v, 2.0, 1e-13);
    // Cells are numbered i fastest: cell 1 is next along x, cell 2 next along y.
    EXPECT_NEAR(mesh.cellCentres()[0].x(), 0.5, 1e-14);
    EXPECT_NEAR(mesh.cellCentres()[1].x(), 1.5, 1e-14);
    EXPECT_NEAR(mesh.cellCentres()[2].y(), 1.5 * 4.0 / 3.0, 1e-14);
    expectUpperTriangular(mesh);
    expectOutwardFaces(mesh);
}

TEST(BlockMesher, GradingIsApplied)
{
    BlockMeshDescription d;
    d.vertices = boxVertices({0, 0, 0}, {1, 1, 1});
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {5, 1, 1}, {4.0, 1, 1}}};
    const PolyMesh mesh = generateBlockMesh(d);
    ASSERT_EQ(mesh.nCells(), 5);
    // Volumes are the x widths of the cells; the last over the first is the ratio.
    EXPECT_NEAR(mesh.cellVolumes()[4] / mesh.cellVolumes()[0], 4.0, 1e-12);
    EXPECT_NEAR(mesh.totalVolume(), 1.0, 1e-14);
}

TEST(BlockMesher, DamBreakCountsVolumeAndPatches)
{
    const PolyMesh mesh = generateBlockMesh(damBreakDescription());
    EXPECT_EQ(mesh.nCells(), 2268);
    // blockMesh v1912 reports nPoints 4746, nFaces 9176, nInternalFaces 4432.
    EXPECT_EQ(mesh.nPoints(), 4746);
    EXPECT_EQ(mesh.nFaces(), 9176);
    EXPECT_EQ(mesh.nInternalFaces(), 4432);
    // The tank is 4 x 4 x 0.1 less the 0.16438 x 0.32876 obstacle, times 0.146^3.
    const Scalar volume = (16.0 - 0.16438 * 0.32876) * 0.1 * std::pow(0.146, 3);
    EXPECT_NEAR(mesh.totalVolume(), volume, 1e-15);

    const std::pair<const char*, Label> expected[] = {{"leftWall", 50},   {"rightWall", 50},
                                                      {"lowerWall", 62},  {"atmosphere", 46},
                                                      {"defaultFaces", 4536}};
    ASSERT_EQ(mesh.patches().size(), 5u);
    for (std::size_t p = 0; p < 5; ++p) {
        EXPECT_EQ(mesh.patches()[p].name, expected[p].first);
        EXPECT_EQ(mesh.patches()[p].size, expected[p].second) << expected[p].first;
    }
    EXPECT_EQ(mesh.patches()[4].type, PatchType::Empty);
    EXPECT_EQ(mesh.nSolvedDimensions(), 2);

    // Closed cells: |sum S_f| is round-off against face areas of ~1e-4 m^2.
    for (const Vec3& s : cellAreaSums(mesh)) EXPECT_LT(s.norm(), 1e-18);
    expectUpperTriangular(mesh);
    expectOutwardFaces(mesh);
}

TEST(BlockMesher, MergesPointsOfBlocksInDifferentOrientations)
{
    // Two unit cubes side by side; the second block's local axes are rotated so that
    // its x3-min face is the shared face.
    BlockMeshDescription d;
    d.vertices = boxVertices({0, 0, 0}, {1, 1, 1});
    for (const Vec3& v : boxVertices({1, 0, 0}, {2, 1, 1})) {
        if (v.x() > 1.5) d.vertices.push_back(v);  // 8:(2,0,0) 9:(2,1,0) 10:(2,0,1) 11:(2,1,1)
    }
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {3, 4, 2}, {2, 0.5, 3}},
                {{2, 6, 5, 1, 9, 11, 10, 8}, {2, 4, 3}, {3, 2, 1.5}}};
    const PolyMesh mesh = generateBlockMesh(d);
    // Block 1 adds its 3 x 5 x 4 points minus the 5 x 3 points on the shared face.
    EXPECT_EQ(mesh.nPoints(), 4 * 5 * 3 + 3 * 5 * 4 - 5 * 3);
    EXPECT_EQ(mesh.nCells(), 48);
    // The 4 x 2 cell faces of the shared block face became internal.
    EXPECT_EQ(mesh.nInternalFaces(), (2 * 4 * 2 + 3 * 3 * 2 + 3 * 4 * 1) +
                                         (1 * 4 * 3 + 2 * 3 * 3 + 2 * 4 * 2) + 4 * 2);
    EXPECT_NEAR(mesh.totalVolume(), 2.0, 1e-14);
    for (const Vec3& s : cellAreaSums(mesh)) EXPECT_LT(s.norm(), 1e-15);
    expectUpperTriangular(mesh);
    expectOutwardFaces(mesh);
}

TEST(BlockMesher, DefaultPatchCanBeRenamedAndRetyped)
{
    BlockMeshDescription d;
    d.vertices = boxVertices({0, 0, 0}, {1, 1, 1});
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {2, 2, 2}, {1, 1, 1}}};
    d.defaultPatchName = "walls";
    d.defaultPatchType = PatchType::Wall;
    const PolyMesh mesh = generateBlockMesh(d);
    ASSERT_EQ(mesh.patches().size(), 1u);
    EXPECT_EQ(mesh.patches()[0].name, "walls");
    EXPECT_EQ(mesh.patches()[0].type, PatchType::Wall);
    EXPECT_EQ(mesh.patches()[0].size, 24);
}

std::string errorOf(const BlockMeshDescription& d)
{
    try {
        generateBlockMesh(d);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "no error";
}

TEST(BlockMesher, RejectsInvalidDescriptionsWithReasons)
{
    BlockMeshDescription good;
    good.vertices = boxVertices({0, 0, 0}, {1, 1, 1});
    good.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {2, 2, 2}, {1, 1, 1}}};

    BlockMeshDescription d = good;
    d.blocks[0].vertices[3] = 8;
    EXPECT_THAT(errorOf(d), HasSubstr("refers to vertex 8"));

    d = good;
    d.blocks[0].vertices = {0, 3, 2, 1, 4, 7, 6, 5};  // left-handed
    EXPECT_THAT(errorOf(d), HasSubstr("inside-out"));

    d = good;
    d.blocks[0].cells[1] = 0;
    EXPECT_THAT(errorOf(d), HasSubstr("0 cells in direction 2"));

    d = good;
    d.blocks[0].vertices[7] = 0;
    EXPECT_THAT(errorOf(d), HasSubstr("degenerate"));

    d = good;
    d.patches = {{"inlet", PatchType::Patch, {{0, 1, 2, 5}}}};
    EXPECT_THAT(errorOf(d), HasSubstr("patch 'inlet' face (0 1 2 5) is not a face of any block"));

    d = good;
    d.patches = {{"inlet", PatchType::Patch, {{0, 2, 3, 1}}}};
    EXPECT_THAT(errorOf(d), HasSubstr("not in loop order"));

    d = good;
    d.patches = {{"a", PatchType::Patch, {{0, 3, 2, 1}}}, {"b", PatchType::Wall, {{1, 2, 3, 0}}}};
    EXPECT_THAT(errorOf(d), HasSubstr("already in patch 'a'"));

    d = good;
    d.vertices.push_back({2, 0, 0});
    d.vertices.push_back({2, 1, 0});
    d.vertices.push_back({2, 0, 1});
    d.vertices.push_back({2, 1, 1});
    d.blocks.push_back({{1, 8, 9, 2, 5, 10, 11, 6}, {2, 3, 2}, {1, 1, 1}});
    EXPECT_THAT(errorOf(d), HasSubstr("share the face (1 2 6 5) but have 2 x 2 and 3 x 2 cells"));
    d.blocks[1].cells = {2, 2, 2};
    d.patches = {{"between", PatchType::Patch, {{1, 2, 6, 5}}}};
    EXPECT_THAT(errorOf(d), HasSubstr("lies between blocks 0 and 1"));
    d.patches.clear();
    d.blocks[1].simpleGrading = {1, 2, 1};
    EXPECT_THAT(errorOf(d), HasSubstr("gradings along a shared edge or face differ"));
}

}  // namespace
}  // namespace keelson
