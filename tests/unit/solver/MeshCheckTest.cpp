// MeshCheck: good meshes pass with checkMesh's numbers; broken meshes (flipped face,
// inverted cell, out-of-order faces) fail with the offending cells named.
#include <cmath>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/mesh/BlockMesher.h"
#include "solver/mesh/MeshCheck.h"
#include "tests/unit/solver/BlockMesherTestCases.h"

namespace keelson {
namespace {

using ::testing::HasSubstr;

PolyMesh boxMesh(Label n)
{
    BlockMeshDescription d;
    d.vertices = meshtest::boxVertices({0, 0, 0}, {1, 1, 1});
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {n, n, n}, {1, 1, 1}}};
    d.defaultPatchType = PatchType::Wall;
    return generateBlockMesh(d);
}

// The same topology with face `f` reversed (its area vector flipped).
PolyMesh withFlippedFace(const PolyMesh& mesh, Label f)
{
    std::vector<PolyMesh::Face> faces = mesh.faceLists();
    std::reverse(faces[f].begin(), faces[f].end());
    return PolyMesh(mesh.points(), faces, mesh.owner(), mesh.neighbour(), mesh.patches());
}

std::string errorOf(const PolyMesh& mesh)
{
    try {
        requireValidMesh(mesh, "test mesh");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "no error";
}

TEST(MeshCheck, DamBreakIsValidAndOrthogonal)
{
    const PolyMesh mesh = generateBlockMesh(meshtest::damBreakDescription());
    const MeshCheckReport r = checkMesh(mesh);
    EXPECT_TRUE(r.ok()) << r.summary();
    EXPECT_FALSE(r.hasWarnings());
    // checkMesh (v1912) on blockMesh's damBreak: max cell openness 1.8e-16, non-
    // orthogonality 0, skewness 5.6e-14: all round-off.
    EXPECT_LT(r.maxOpenness, 1e-14);
    EXPECT_LT(r.maxNonOrthogonality, 1e-5);  // acos near 1 amplifies eps to ~1e-6 deg
    EXPECT_LT(r.maxSkewness, 1e-12);
    EXPECT_NEAR(r.totalVolume, 0.0049625991288240363, 1e-17);
    EXPECT_NO_THROW(requireValidMesh(mesh));
    EXPECT_THAT(r.summary(), HasSubstr("Mesh OK."));
}

TEST(MeshCheck, PlanarFacedGradedBlockMatchesOpenFoamCheckMesh)
{
    // An extruded general quadrilateral, graded: non-orthogonal and skewed, but every
    // face is planar, where PolyMesh's face and cell centres coincide with OpenFOAM's.
    // Reference: checkMesh (v1912) on blockMesh's output of the same block (hex
    // (0 1 2 3 4 5 6 7) (6 5 2) simpleGrading (3 0.4 1), default patch a wall).
    BlockMeshDescription d;
    d.vertices = {{0, 0, 0}, {2, 0.3, 0}, {1.7, 1.5, 0}, {0.2, 1, 0}};
    for (int m = 0; m < 4; ++m) d.vertices.push_back(d.vertices[m] + Vec3(0, 0, 0.5));
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {6, 5, 2}, {3, 0.4, 1}}};
    d.defaultPatchType = PatchType::Wall;
    const MeshCheckReport r = checkMesh(generateBlockMesh(d));
    EXPECT_TRUE(r.ok()) << r.summary();
    // checkMesh prints 17 digits; the geometry is round-off apart (~1e-15 relative,
    // amplified by acos and by the skewness normalisation to ~1e-12).
    EXPECT_NEAR(r.totalVolume, 0.97250000000000003, 1e-14);
    EXPECT_NEAR(r.minVolume, 0.0039274658615287561, 1e-16);
    EXPECT_NEAR(r.maxVolume, 0.047200138427852922, 1e-16);
    EXPECT_NEAR(r.maxNonOrthogonality, 26.947823934918254, 1e-10);
    EXPECT_NEAR(r.averageNonOrthogonality, 14.287926586669782, 1e-10);
    EXPECT_NEAR(r.maxSkewness, 0.56648211081325095, 1e-12);
}

TEST(MeshCheck, WarpedGradedBlocksAreCloseToOpenFoamCheckMesh)
{
    const MeshCheckReport r = checkMesh(generateBlockMesh(meshtest::gradedBlocksDescription()));
    EXPECT_TRUE(r.ok()) << r.summary();
    EXPECT_FALSE(r.hasWarnings());
    // checkMesh (v1912) on the same mesh (tests/data/openfoam/README.md). Block 1 has
    // warped faces, whose centres OpenFOAM v1912 weights by the triangles' |area| and
    // PolyMesh by their area projected on the face normal; the centres then differ by
    // 3e-5 m on 0.1 m cells, which moves angles by up to ~1e-3 degrees.
    EXPECT_NEAR(r.totalVolume, 0.40000000000000002, 1e-15);
    EXPECT_NEAR(r.maxNonOrthogonality, 16.04168166437432, 2e-3);
    EXPECT_NEAR(r.averageNonOrthogonality, 5.1258195213153472, 2e-3);
    EXPECT_NEAR(r.maxSkewness, 0.40900506724729074, 1e-4);
}

TEST(MeshCheck, ShearedMeshWarnsAboutNonOrthogonality)
{
    // A parallelepiped whose top is shifted by 3 along x over a height of 1: the line
    // between the centres of cells stacked in z makes atan(3) = 71.565 deg with the
    // z normal, and so does the line between neighbours in x with the x-face normal
    // (1, 0, -3)/sqrt(10).
    BlockMeshDescription d;
    d.vertices = meshtest::boxVertices({0, 0, 0}, {1, 1, 1});
    for (int m = 4; m < 8; ++m) d.vertices[m].x() += 3.0;
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {2, 2, 2}, {1, 1, 1}}};
    const PolyMesh mesh = generateBlockMesh(d);
    const MeshCheckReport r = checkMesh(mesh);
    EXPECT_TRUE(r.ok()) << r.summary();
    EXPECT_TRUE(r.hasWarnings());
    const Scalar expected = std::atan(3.0) * 180.0 / std::numbers::pi;
    EXPECT_NEAR(r.maxNonOrthogonality, expected, 1e-10);
    EXPECT_EQ(r.nSevereNonOrthogonal, 8);  // 4 x faces and 4 z faces; y faces are orthogonal
    ASSERT_FALSE(r.worstNonOrthogonal.empty());
    EXPECT_NEAR(r.worstNonOrthogonal.front().value, expected, 1e-10);
    // Internal faces: the centre-to-centre line passes through the face centre. List
    // every face to see them all.
    MeshCheckOptions all;
    all.nWorst = static_cast<std::size_t>(mesh.nFaces());
    Label nInternalSeen = 0;
    for (const MeshDefect& skew : checkMesh(mesh, all).worstSkewness) {
        if (skew.face < mesh.nInternalFaces()) {
            EXPECT_LT(skew.value, 1e-12) << "face " << skew.face;
            ++nInternalSeen;
        }
    }
    EXPECT_EQ(nInternalSeen, mesh.nInternalFaces());
    EXPECT_THAT(r.summary(), HasSubstr("Mesh OK, with warnings."));
}

TEST(MeshCheck, FlippedInternalFaceIsFoundWithItsCells)
{
    const PolyMesh good = boxMesh(3);
    const Label f = 5;
    const PolyMesh mesh = withFlippedFace(good, f);
    const MeshCheckReport r = checkMesh(mesh);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.nWrongOrientation, 1);
    ASSERT_EQ(r.wrongOrientation.size(), 1u);
    EXPECT_EQ(r.wrongOrientation[0].face, f);
    EXPECT_EQ(r.wrongOrientation[0].cell, mesh.owner()[f]);
    EXPECT_NEAR(r.wrongOrientation[0].value, -1.0, 1e-12);
    // Both cells now miss 2 |S_f| of closure out of 6 |S_f|: openness 1/3.
    EXPECT_EQ(r.nOpenCells, 2);
    ASSERT_EQ(r.openCells.size(), 2u);
    EXPECT_NEAR(r.openCells[0].value, 1.0 / 3.0, 1e-12);
    const Label a = std::min(r.openCells[0].cell, r.openCells[1].cell);
    const Label b = std::max(r.openCells[0].cell, r.openCells[1].cell);
    EXPECT_EQ(a, mesh.owner()[f]);
    EXPECT_EQ(b, mesh.neighbour()[f]);

    const std::string message = errorOf(mesh);
    EXPECT_THAT(message, HasSubstr("test mesh is not a valid mesh"));
    EXPECT_THAT(message, HasSubstr("Face orientation: 1 faces"));
    EXPECT_THAT(message, HasSubstr("face 5 of cell " + std::to_string(mesh.owner()[f])));
    EXPECT_THAT(message, HasSubstr("Closed cells"));
}

TEST(MeshCheck, FlippedBoundaryFaceIsFound)
{
    const PolyMesh good = boxMesh(2);
    const Label f = good.nInternalFaces() + 3;
    const MeshCheckReport r = checkMesh(withFlippedFace(good, f));
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.nWrongOrientation, 1);
    ASSERT_FALSE(r.wrongOrientation.empty());
    EXPECT_EQ(r.wrongOrientation[0].face, f);
    EXPECT_EQ(r.nOpenCells, 1);
    ASSERT_FALSE(r.openCells.empty());
    EXPECT_EQ(r.openCells[0].cell, good.owner()[f]);
}

TEST(MeshCheck, InvertedCellHasNegativeVolume)
{
    // Mirroring a one-cell mesh (z -> -z) keeps the face loops, so every area vector now
    // points into the cell: the cell is closed but inside-out.
    const PolyMesh good = boxMesh(1);
    VectorList mirrored = good.points();
    for (Vec3& p : mirrored) p.z() = -p.z();
    const PolyMesh mesh(mirrored, good.faces(), good.owner(), good.neighbour(), good.patches());
    const MeshCheckReport r = checkMesh(mesh);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.nNonPositiveVolumes, 1);
    EXPECT_NEAR(r.minVolume, -1.0, 1e-14);
    EXPECT_EQ(r.nOpenCells, 0);
    EXPECT_EQ(r.nWrongOrientation, 6);
    const std::string message = errorOf(mesh);
    EXPECT_THAT(message, HasSubstr("1 not positive"));
    EXPECT_THAT(message, HasSubstr("cell 0 at (0.5 0.5 -0.5): volume -1"));
}

TEST(MeshCheck, CellTurnedInsideOutByAMovedPointIsNamed)
{
    // In a 3 x 3 x 3 unit cube, the point (1/3, 1/3, 1/3) is the far corner of cell 0;
    // pushing it to (-0.2, -0.2, -0.2) folds that cell through itself.
    PolyMesh mesh = boxMesh(3);
    VectorList points = mesh.points();
    const Label moved = 1 + 4 * (1 + 4 * 1);  // point (i, j, k) = (1, 1, 1), i fastest
    ASSERT_NEAR((points[moved] - Vec3::Constant(1.0 / 3.0)).norm(), 0.0, 1e-15);
    points[moved] = Vec3::Constant(-0.2);
    mesh.movePoints(points);
    const MeshCheckReport r = checkMesh(mesh);
    EXPECT_FALSE(r.ok());
    EXPECT_GE(r.nNonPositiveVolumes, 1);
    ASSERT_FALSE(r.smallestVolumes.empty());
    EXPECT_EQ(r.smallestVolumes.front().cell, 0);
    EXPECT_LT(r.smallestVolumes.front().value, 0.0);
    EXPECT_THAT(errorOf(mesh), HasSubstr("cell 0 at"));
}

TEST(MeshCheck, FacesOutOfUpperTriangularOrderAreAnError)
{
    // Swapping the first two internal faces (with their owners and neighbours) keeps a
    // consistent mesh but breaks the OpenFOAM ordering that PolyMesh promises.
    const PolyMesh good = boxMesh(2);
    std::vector<PolyMesh::Face> faces = good.faceLists();
    LabelList owner = good.owner();
    LabelList neighbour = good.neighbour();
    ASSERT_NE(neighbour[0], neighbour[1]);
    std::swap(faces[0], faces[1]);
    std::swap(owner[0], owner[1]);
    std::swap(neighbour[0], neighbour[1]);
    const PolyMesh mesh(good.points(), faces, owner, neighbour, good.patches());
    const MeshCheckReport r = checkMesh(mesh);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.nFacesOutOfOrder, 1);
    EXPECT_EQ(r.nWrongOrientation, 0);
    EXPECT_EQ(r.nOpenCells, 0);
    EXPECT_THAT(errorOf(mesh), HasSubstr("not in upper-triangular order"));
}

}  // namespace
}  // namespace keelson
