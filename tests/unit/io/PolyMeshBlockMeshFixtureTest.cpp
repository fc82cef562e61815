// The BlockMesher reproduces OpenFOAM's blockMesh (v1912) output for the same
// blockMeshDict: same point numbering and positions, same faces (same starting point),
// owners, neighbours and patches, so results compare cell by cell with OpenFOAM.
#include <gtest/gtest.h>

#include "io/openfoam/PolyMeshReader.h"
#include "solver/mesh/BlockMesher.h"
#include "tests/unit/io/PolyMeshTestSupport.h"
#include "tests/unit/solver/BlockMesherTestCases.h"

namespace keelson {
namespace {

// blockMesh interpolates points in a different order of operations and keeps, for points
// shared by blocks, the last block's copy where the BlockMesher keeps the first one's:
// the positions agree to round-off, ~1e-16 m on coordinates below 1.2 m.
constexpr Scalar pointTolerance = 1e-12;

TEST(PolyMeshBlockMeshFixture, DamBreakEqualsBlockMeshOutput)
{
    const PolyMesh openFoam = openfoam::readPolyMesh(meshtest::fixtureDir() / "damBreak/constant/polyMesh");
    const PolyMesh keelson = generateBlockMesh(meshtest::damBreakDescription());
    meshtest::expectSameMesh(keelson, openFoam, pointTolerance);
}

TEST(PolyMeshBlockMeshFixture, GradedBlocksInDifferentOrientationsEqualBlockMeshOutput)
{
    const PolyMesh openFoam =
        openfoam::readPolyMesh(meshtest::fixtureDir() / "gradedBlocks/constant/polyMesh");
    const PolyMesh keelson = generateBlockMesh(meshtest::gradedBlocksDescription());
    meshtest::expectSameMesh(keelson, openFoam, pointTolerance);
}

}  // namespace
}  // namespace keelson
