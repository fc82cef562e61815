// Face-to-cell gathers (solver/mesh/CellFaceGather.h): the cell-face addressing lists every
// cell's faces in ascending order, so the gathered sums of the finite-volume operators are
// bit for bit those of the serial face loops they replace, and the same for any number of
// threads; the MULES limiter, built on them, is too.

#include <algorithm>
#include <functional>
#include <random>

#include <gtest/gtest.h>
#include <omp.h>

#include "solver/finiteVolume/FaceInterpolation.h"
#include "solver/mesh/BlockMesher.h"
#include "solver/mesh/CellFaceGather.h"
#include "solver/twoPhase/MulesLimiter.h"
#include "tests/support/DamBreakMesh.h"
#include "tests/unit/solver/BlockMesherTestCases.h"

namespace keelson {
namespace {

// The tutorial's dam break refined twice: 9,072 cells, more than kMinParallelLoop, so the
// loops take their parallel path.
const PolyMesh& damBreakMesh()
{
    static const PolyMesh mesh = generateBlockMesh(test::damBreakBlocks(2));
    return mesh;
}

ScalarList randomFaceValues(const PolyMesh& mesh, unsigned seed)
{
    std::mt19937 generator(seed);
    std::uniform_real_distribution<Scalar> uniform(-1.0, 1.0);
    ScalarList v(mesh.nFaces());
    for (Scalar& x : v) x = uniform(generator);
    return v;
}

// As many threads as the machine has, at most two (tests never ask for more).
int testThreads() { return std::min(2, omp_get_num_procs()); }

template <class Result>
void expectSameForOneAndMoreThreads(const std::function<Result()>& compute)
{
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const Result one = compute();
    omp_set_num_threads(testThreads());
    const Result more = compute();
    omp_set_num_threads(threads);
    EXPECT_TRUE(one == more);
}

TEST(CellFaceAddressing, ListsEveryCellsFacesInAscendingOrderWithoutEmptyPatches)
{
    const PolyMesh& mesh = damBreakMesh();
    const CellFaceAddressing& a = mesh.cellFaceAddressing();
    ASSERT_EQ(static_cast<Label>(a.start.size()), mesh.nCells() + 1);
    std::vector<int> seenAsOwner(mesh.nFaces(), 0), seenAsNeighbour(mesh.nFaces(), 0);
    for (Label c = 0; c < mesh.nCells(); ++c) {
        Label previous = -1;
        forEachCellFace(
            a, c,
            [&](Label f) {
                EXPECT_EQ(mesh.owner()[f], c);
                EXPECT_GT(f, previous);
                previous = f;
                ++seenAsOwner[f];
            },
            [&](Label f) {
                ASSERT_LT(f, mesh.nInternalFaces());
                EXPECT_EQ(mesh.neighbour()[f], c);
                EXPECT_GT(f, previous);
                previous = f;
                ++seenAsNeighbour[f];
            });
    }
    const std::vector<char> empty = emptyFaceMask(mesh);
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        EXPECT_EQ(seenAsOwner[f], empty[f] ? 0 : 1) << "face " << f;
        EXPECT_EQ(seenAsNeighbour[f], f < mesh.nInternalFaces() ? 1 : 0) << "face " << f;
    }
}

TEST(CellFaceGather, SurfaceSumAndReconstructionEqualTheSerialFaceLoopsToTheLastBit)
{
    const PolyMesh& mesh = damBreakMesh();
    const ScalarList F = randomFaceValues(mesh, 7);
    const std::vector<char> empty = emptyFaceMask(mesh);
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& S = mesh.faceAreas();
    const auto& magS = mesh.faceAreaMagnitudes();
    // The scatter loops the gathers replaced.
    ScalarList sum(mesh.nCells(), 0.0);
    std::vector<Tensor3> T(mesh.nCells(), Tensor3::Zero());
    VectorList rhs(mesh.nCells(), Vec3::Zero());
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        if (empty[f]) continue;
        const Tensor3 ss = S[f] * S[f].transpose() / magS[f];
        const Vec3 sf = S[f] * (F[f] / magS[f]);
        sum[own[f]] += F[f];
        T[own[f]] += ss;
        rhs[own[f]] += sf;
        if (f < mesh.nInternalFaces()) {
            sum[nei[f]] -= F[f];
            T[nei[f]] += ss;
            rhs[nei[f]] += sf;
        }
    }
    const Vec3 emptyDirections = Vec3::Ones() - mesh.solutionDirections();
    VectorList U(mesh.nCells());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        Tensor3 t = T[c];
        for (int k = 0; k < 3; ++k) t(k, k) += emptyDirections[k];
        U[c] = t.inverse() * rhs[c];
        U[c] = U[c].cwiseProduct(mesh.solutionDirections());
    }
    const int threads = omp_get_max_threads();
    for (int n : {1, testThreads()}) {
        omp_set_num_threads(n);
        EXPECT_TRUE(surfaceSum(mesh, F) == sum) << n << " threads";
        EXPECT_TRUE(reconstruct(mesh, F) == U) << n << " threads";
    }
    omp_set_num_threads(threads);
}

// A row of cells whose boundary faces are all empty (blockMesh's defaultFaces): the faces
// left span one direction while the mesh solves two, so no cell's projection tensor has an
// inverse. The mesh keeps zero for it instead of dividing by a zero determinant (with
// floating-point traps on, as in these tests, that stopped the mesh's construction), and a
// flux reconstructs to zero there; a cell of a proper mesh gets the tensor's inverse.
TEST(CellFaceGather, ACellWhoseFacesSpanTooFewDirectionsReconstructsZero)
{
    BlockMeshDescription d;
    d.vertices = meshtest::boxVertices({0, 0, 0}, {1, 1, 1});
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {5, 1, 1}, {1, 1, 1}}};
    const PolyMesh row = generateBlockMesh(d);
    ASSERT_EQ(row.nCells(), 5);
    for (const Tensor3& inverse : row.reconstructionInverses()) EXPECT_TRUE(inverse.isZero(0));
    for (const Vec3& U : reconstruct(row, ScalarList(row.nFaces(), 1.0))) EXPECT_TRUE(U.isZero(0));

    const PolyMesh& mesh = damBreakMesh();
    const Tensor3 expected = mesh.reconstructionInverses()[0].inverse();
    // The first cell, dx by dy by the depth (the first block, 46 x 16 cells): S Sᵀ / |S|
    // sums to twice a face's area on each solved axis, the empty one has its unit diagonal.
    const Scalar dx = 0.146 * 2.0 / 46.0, dy = 0.146 * 0.32876 / 16.0, depth = 0.146 * 0.1;
    EXPECT_NEAR(expected(0, 0), 2 * dy * depth, 1e-15);
    EXPECT_NEAR(expected(1, 1), 2 * dx * depth, 1e-15);
    EXPECT_NEAR(expected(2, 2), 1.0, 1e-12);
    EXPECT_NEAR(expected(0, 1), 0.0, 1e-15);
}

TEST(CellFaceGather, TheMulesLimiterIsTheSameForAnyNumberOfThreadsAndBounded)
{
    const PolyMesh& mesh = damBreakMesh();
    ScalarList psi(mesh.nCells());
    for (Label c = 0; c < mesh.nCells(); ++c) psi[c] = mesh.cellCentres()[c].x() < 0.3 ? 1.0 : 0.0;
    const ScalarList low = randomFaceValues(mesh, 11);
    ScalarList antidiffusive = randomFaceValues(mesh, 13);
    ScalarList lowFlux(mesh.nFaces());
    for (Label f = 0; f < mesh.nFaces(); ++f) lowFlux[f] = 1e-6 * low[f];
    for (Scalar& a : antidiffusive) a *= 1e-6;
    const std::function<ScalarList()> limit = [&] {
        return mulesLimiter(mesh, psi, lowFlux, antidiffusive, 1e-3, MulesBounds{0.0, 1.0}, 3);
    };
    expectSameForOneAndMoreThreads(limit);
    const ScalarList lambda = limit();
    for (Scalar l : lambda) {
        EXPECT_GE(l, 0.0);
        EXPECT_LE(l, 1.0);
    }
}

}  // namespace
}  // namespace keelson
