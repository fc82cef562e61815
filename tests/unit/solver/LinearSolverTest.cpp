// The sparse linear solvers (solver/linearSolvers): every method solves a 2D Poisson-type
// M-matrix to its tolerance; the multigrid preconditioner is symmetric (as conjugate
// gradients need) and keeps its iteration count nearly flat as the mesh is refined, where
// the incomplete-Cholesky one does not.

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <omp.h>

#include "solver/linearSolvers/AggregationMultigrid.h"
#include "solver/linearSolvers/GaussSeidelOrdering.h"
#include "solver/linearSolvers/LinearSolver.h"

namespace keelson {
namespace {

// The five-point Laplacian of an nx x ny grid of cells with spacing ratio `aspect` (dy/dx;
// anisotropic couplings when not 1), a Dirichlet wall along x = 0 (extra diagonal), in
// OpenFOAM's face order (owner < neighbour, faces by owner).
CsrMatrix gridLaplacian(int nx, int ny, double aspect = 1.0)
{
    LabelList owner, neighbour;
    ScalarList upper;
    const double ax = aspect, ay = 1.0 / aspect;  // face area over distance, per direction
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const Label c = j * nx + i;
            if (i + 1 < nx) {
                owner.push_back(c);
                neighbour.push_back(c + 1);
                upper.push_back(-ax);
            }
            if (j + 1 < ny) {
                owner.push_back(c);
                neighbour.push_back(c + nx);
                upper.push_back(-ay);
            }
        }
    }
    const Label n = nx * ny;
    ScalarList diagonal(n, 0.0);
    for (std::size_t f = 0; f < owner.size(); ++f) {
        diagonal[owner[f]] -= upper[f];
        diagonal[neighbour[f]] -= upper[f];
    }
    for (int j = 0; j < ny; ++j) diagonal[j * nx] += 2 * ax;  // the wall at x = 0
    const LduAddressing addressing(n, owner, neighbour);
    CsrMatrix A;
    addressing.fill(diagonal, upper, upper, A);
    return A;
}

ScalarList randomVector(Label n, unsigned seed)
{
    std::mt19937 generator(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    ScalarList v(n);
    for (double& x : v) x = uniform(generator);
    return v;
}

double maxError(const ScalarList& a, const ScalarList& b)
{
    double e = 0;
    for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
    return e;
}

SolverPerformance solve(const CsrMatrix& A, const std::string& method,
                        const std::string& preconditioner, ScalarList& x, const ScalarList& b)
{
    LinearSolverSettings s;
    s.method = method;
    s.preconditioner = preconditioner;
    s.tolerance = 1e-12;
    s.maxIterations = 1000;
    x.assign(A.n, 0.0);
    return solveLinearSystem(A, x, b, s);
}

TEST(LinearSolver, EveryMethodSolvesTheGridLaplacian)
{
    const CsrMatrix A = gridLaplacian(12, 8, 2.0);
    const ScalarList exact = randomVector(A.n, 7);
    ScalarList b;
    A.multiply(exact, b);
    for (const auto& [method, preconditioner] : std::vector<std::pair<std::string, std::string>>{
             {"PCG", "DIC"}, {"PCG", "GAMG"}, {"PBiCGStab", "DIC"}, {"symGaussSeidel", "DIC"}}) {
        ScalarList x;
        const SolverPerformance perf = solve(A, method, preconditioner, x, b);
        EXPECT_TRUE(perf.converged) << method << "/" << preconditioner;
        // The residual is normalised to about |b|, so 1e-12 of it leaves the solution
        // within a condition number's worth (~1e3 here) of that.
        EXPECT_LT(maxError(x, exact), 1e-8) << method << "/" << preconditioner;
    }
}

TEST(AggregationMultigrid, CoarsensAboutFourfoldPerLevelToTheCoarsestSize)
{
    const CsrMatrix A = gridLaplacian(128, 128);
    const AggregationMultigrid mg(A, 200);
    ASSERT_GE(mg.levelCount(), 4);
    for (int l = 1; l < mg.levelCount(); ++l) {
        const double ratio = double(mg.cellsOnLevel(l - 1)) / mg.cellsOnLevel(l);
        EXPECT_GT(ratio, 3.0) << "level " << l;
        EXPECT_LT(ratio, 4.5) << "level " << l;
    }
    EXPECT_LE(mg.cellsOnLevel(mg.levelCount() - 1), 200);
}

TEST(AggregationMultigrid, TheCycleIsASymmetricPositiveDefiniteOperator)
{
    // Forward sweep, coarse correction, backward sweep: (M r1, r2) = (r1, M r2), (M r, r) > 0.
    const CsrMatrix A = gridLaplacian(40, 30, 3.0);
    const AggregationMultigrid mg(A, 50);
    const ScalarList r1 = randomVector(A.n, 1), r2 = randomVector(A.n, 2);
    ScalarList z1, z2;
    mg.apply(r1, z1);
    mg.apply(r2, z2);
    double a = 0, b = 0, c = 0, scale = 0;
    for (Label i = 0; i < A.n; ++i) {
        a += z1[i] * r2[i];
        b += r1[i] * z2[i];
        c += z1[i] * r1[i];
        scale += std::abs(z1[i] * r2[i]);
    }
    EXPECT_NEAR(a, b, 1e-12 * scale);
    EXPECT_GT(c, 0.0);
}

TEST(AggregationMultigrid, IterationsStayNearlyFlatUnderRefinementUnlikeIncompleteCholesky)
{
    // Each refinement doubles the cells per direction. DIC-preconditioned CG needs about
    // twice the iterations each time (its condition number grows as h^-2, iterations as
    // h^-1); the multigrid cycle removes the smooth error on its coarse levels.
    int gamgFirst = 0, gamgLast = 0, dicFirst = 0, dicLast = 0;
    for (int n : {24, 48, 96}) {
        const CsrMatrix A = gridLaplacian(n, n);
        const ScalarList b = randomVector(A.n, 3);
        ScalarList x;
        LinearSolverSettings s;
        s.tolerance = 1e-8;
        s.maxIterations = 5000;
        s.preconditioner = "GAMG";
        x.assign(A.n, 0.0);
        const int gamg = solveLinearSystem(A, x, b, s).iterations;
        s.preconditioner = "DIC";
        x.assign(A.n, 0.0);
        const int dic = solveLinearSystem(A, x, b, s).iterations;
        std::printf("%d x %d cells: PCG-GAMG %d iterations, PCG-DIC %d\n", n, n, gamg, dic);
        if (n == 24) {
            gamgFirst = gamg;
            dicFirst = dic;
        }
        gamgLast = gamg;
        dicLast = dic;
    }
    // Measured 9 / 10 / 12 (GAMG) against 39 / 75 / 150 (DIC).
    EXPECT_LE(gamgLast, gamgFirst + gamgFirst / 2);  // sixteen times the cells
    EXPECT_GT(dicLast, 3 * dicFirst);                // about four times the iterations
    EXPECT_LT(5 * gamgLast, dicLast);                // and far fewer on the finest
}

TEST(AggregationMultigrid, TheCycleIsTheSameForAnyNumberOfThreads)
{
    // Rows of one colour are swept together; 10,000 rows take the parallel path.
    const CsrMatrix A = gridLaplacian(100, 100, 1.5);
    const AggregationMultigrid mg(A);
    const ScalarList r = randomVector(A.n, 5);
    ScalarList one, two;
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    mg.apply(r, one);
    omp_set_num_threads(2);
    mg.apply(r, two);
    omp_set_num_threads(threads);
    EXPECT_EQ(one, two);
}

TEST(GaussSeidelOrdering, SweepsEveryRowOnceTheSameForAnyNumberOfThreads)
{
    // 10,000 rows take the parallel path; 8 blocks of 12.5 grid lines each.
    const CsrMatrix A = gridLaplacian(100, 100, 1.5);
    const GaussSeidelOrdering ordering(A);
    // The rows next to the 7 cuts between blocks, about 2 x 7 x 100 of them, are the
    // only ones swept by colour (greedily: the five-point stencil needs two at least).
    EXPECT_GE(ordering.borderRows(), 1400);
    EXPECT_LE(ordering.borderRows(), 1500);
    EXPECT_GE(ordering.colours(), 2);
    EXPECT_LE(ordering.colours(), 4);
    // A matrix one thread sweeps keeps the natural order.
    EXPECT_EQ(GaussSeidelOrdering(gridLaplacian(12, 8)).borderRows(), 0);

    // Every row once: with the couplings removed a sweep gives x = b / a_ii everywhere.
    CsrMatrix diagonalOnly = A;
    std::fill(diagonalOnly.value.begin(), diagonalOnly.value.end(), 0.0);
    const ScalarList b = randomVector(A.n, 11);
    for (bool forward : {true, false}) {
        ScalarList x(A.n, 7.0);
        ordering.sweep(diagonalOnly, b, x, forward);
        for (Label i = 0; i < A.n; ++i) ASSERT_DOUBLE_EQ(x[i], b[i] / A.diagonal[i]) << "row " << i;
    }

    // The same to the bit on one and on two threads (nothing read is written alongside).
    auto sweeps = [&](int threads) {
        const int before = omp_get_max_threads();
        omp_set_num_threads(threads);
        ScalarList x = randomVector(A.n, 12);
        for (int k = 0; k < 3; ++k) {
            ordering.sweep(A, b, x, true);
            ordering.sweep(A, b, x, false);
        }
        omp_set_num_threads(before);
        return x;
    };
    EXPECT_EQ(sweeps(1), sweeps(2));

    // And it converges like Gauss–Seidel, to the exact solution of a matrix of the kind it
    // serves (a momentum or α predictor: the time derivative adds to the diagonal).
    CsrMatrix M = A;
    for (Scalar& d : M.diagonal) d += 4.0;
    const ScalarList exact = randomVector(A.n, 13);
    ScalarList rhs;
    M.multiply(exact, rhs);
    ScalarList x(A.n, 0.0);
    LinearSolverSettings s;
    s.method = "symGaussSeidel";
    s.tolerance = 1e-12;
    s.maxIterations = 1000;
    LinearSolverWorkspace workspace;
    const SolverPerformance perf = solveLinearSystem(M, x, rhs, s, &workspace);
    EXPECT_TRUE(perf.converged) << perf.iterations << " sweeps, residual " << perf.finalResidual;
    EXPECT_LT(perf.iterations, 100);
    EXPECT_LT(maxError(x, exact), 1e-10);
    EXPECT_EQ(&workspace.gaussSeidelOrdering(M), &workspace.gaussSeidelOrdering(M));
}

TEST(GaussSeidelOrdering, AForwardSweepFromZeroIsZeroingThenSweepingToTheBit)
{
    // Parallel path (8 blocks) and one-thread path (one block), on one and two threads;
    // x starts with values a sweep must not read, and of the wrong size.
    for (const CsrMatrix& A : {gridLaplacian(100, 100, 1.5), gridLaplacian(30, 20, 1.5)}) {
        const GaussSeidelOrdering ordering(A);
        const ScalarList b = randomVector(A.n, 21);
        ScalarList expected(A.n, 0.0);
        ordering.sweep(A, b, expected, true);
        for (int threads : {1, 2}) {
            const int before = omp_get_max_threads();
            omp_set_num_threads(threads);
            ScalarList x = randomVector(A.n + 3, 22);
            ordering.forwardSweepFromZero(A, b, x);
            omp_set_num_threads(before);
            EXPECT_EQ(x, expected) << A.n << " rows, " << threads << " threads";
        }
    }
}

// The matrix of the next time step: the same structure, every coupling scaled by its own
// factor (as A⁻¹ and the mixture density change), rows kept diagonally dominant.
CsrMatrix rescaledCouplings(CsrMatrix A, unsigned seed)
{
    std::mt19937 generator(seed);
    std::uniform_real_distribution<double> factor(0.5, 2.0);
    for (Label i = 0; i < A.n; ++i) {
        for (Label k = A.rowStart[i]; k < A.rowStart[i + 1]; ++k) {
            const Label j = A.column[k];
            if (j < i) continue;
            const Scalar old = A.value[k];
            const Scalar scaled = old * factor(generator);
            A.value[k] = A.value[A.transposeEntry[k]] = scaled;
            A.diagonal[i] += old - scaled;
            A.diagonal[j] += old - scaled;
        }
    }
    return A;
}

TEST(AggregationMultigrid, ARefreshForTheBuildMatrixGivesTheBuiltCycle)
{
    // The refreshed coarse matrices sum the fine entries in another order than the two
    // pairings of the build, so the cycle agrees to rounding, not to the bit.
    const CsrMatrix A = gridLaplacian(100, 100, 1.5);
    AggregationMultigrid mg(A);
    const ScalarList r = randomVector(A.n, 7);
    ScalarList built, refreshed;
    mg.apply(r, built);
    mg.refresh(A);
    mg.apply(r, refreshed);
    double largest = 0;
    for (double v : built) largest = std::max(largest, std::abs(v));
    EXPECT_LT(maxError(built, refreshed), 1e-12 * largest);
}

TEST(AggregationMultigrid, ARefreshedHierarchyPreconditionsTheNewMatrixAsWellAsAFreshOne)
{
    const CsrMatrix A = gridLaplacian(100, 100, 1.5);
    const CsrMatrix next = rescaledCouplings(A, 11);
    AggregationMultigrid refreshed(A);
    refreshed.refresh(next);
    const AggregationMultigrid fresh(next);
    EXPECT_EQ(refreshed.levelCount(), fresh.levelCount());
    // PCG on `next` with either preconditioner (the solver's loop, written out here so
    // that the hierarchy is the one given).
    const ScalarList b = randomVector(A.n, 3);
    auto iterations = [&](const AggregationMultigrid& mg) {
        ScalarList x(A.n, 0.0), r = b, z, p(A.n), q(A.n);
        double rzOld = 0, bNorm = 0;
        for (double v : b) bNorm += std::abs(v);
        for (int it = 1; it <= 200; ++it) {
            mg.apply(r, z);
            double rz = 0;
            for (Label i = 0; i < A.n; ++i) rz += r[i] * z[i];
            for (Label i = 0; i < A.n; ++i) p[i] = it == 1 ? z[i] : z[i] + rz / rzOld * p[i];
            rzOld = rz;
            next.multiply(p, q);
            double pq = 0;
            for (Label i = 0; i < A.n; ++i) pq += p[i] * q[i];
            double rNorm = 0;
            for (Label i = 0; i < A.n; ++i) {
                x[i] += rz / pq * p[i];
                r[i] -= rz / pq * q[i];
                rNorm += std::abs(r[i]);
            }
            if (rNorm < 1e-10 * bNorm) return it;
        }
        return 1000;
    };
    const int withFresh = iterations(fresh);
    const int withRefreshed = iterations(refreshed);
    // Measured: 28 fresh, 29 refreshed (aggregates paired on couplings that have since
    // changed by up to fourfold, to 1e-10 of |b|).
    EXPECT_LE(withFresh, 40);
    EXPECT_LE(withRefreshed, withFresh + withFresh / 4);
}

TEST(AggregationMultigrid, ARefreshIsTheSameForAnyNumberOfThreadsAndRefusesAnotherStructure)
{
    const CsrMatrix A = gridLaplacian(100, 100, 1.5);
    const CsrMatrix next = rescaledCouplings(A, 19);
    const ScalarList r = randomVector(A.n, 5);
    const int threads = omp_get_max_threads();
    ScalarList one, two;
    AggregationMultigrid mg(A);
    omp_set_num_threads(1);
    mg.refresh(next);
    mg.apply(r, one);
    omp_set_num_threads(2);
    mg.refresh(next);
    mg.apply(r, two);
    omp_set_num_threads(threads);
    EXPECT_EQ(one, two);

    EXPECT_THROW(mg.refresh(gridLaplacian(100, 99, 1.5)), std::invalid_argument);
    // A matrix small enough for one level, solved exactly: refreshed, it solves the new one.
    const CsrMatrix small = gridLaplacian(10, 10, 1.5);
    const CsrMatrix smallNext = rescaledCouplings(small, 23);
    AggregationMultigrid oneLevel(small);
    ASSERT_EQ(oneLevel.levelCount(), 1);
    oneLevel.refresh(smallNext);
    const ScalarList b = randomVector(small.n, 29);
    ScalarList x, Ax;
    oneLevel.apply(b, x);
    smallNext.multiply(x, Ax);
    EXPECT_LT(maxError(Ax, b), 1e-12);
    CsrMatrix broken = next;
    broken.diagonal[42] = -1.0;
    EXPECT_THROW(mg.refresh(broken), std::invalid_argument);
}

TEST(AggregationMultigrid, RefusesANonPositiveDiagonalAndAnUnknownPreconditioner)
{
    CsrMatrix A = gridLaplacian(4, 4);
    A.diagonal[5] = 0.0;
    EXPECT_THROW(AggregationMultigrid{A}, std::invalid_argument);
    const CsrMatrix B = gridLaplacian(4, 4);
    ScalarList x(B.n, 0.0), b(B.n, 1.0);
    LinearSolverSettings s;
    s.preconditioner = "Jacobi";
    EXPECT_THROW(solveLinearSystem(B, x, b, s), std::invalid_argument);
}

}  // namespace
}  // namespace keelson
