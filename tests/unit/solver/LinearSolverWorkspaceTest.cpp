// LinearSolverWorkspace (solver/linearSolvers/LinearSolver.h): repeated solves of one matrix
// share one multigrid hierarchy (the solutions bit for bit those of solves without a
// workspace), changed coefficients refresh it, another structure builds a new one.

#include <cmath>

#include <gtest/gtest.h>

#include "solver/linearSolvers/LinearSolver.h"

namespace keelson {
namespace {

// The five-point Laplacian of an n x n grid (unit couplings) with a Dirichlet wall along
// x = 0, as LDU coefficients on OpenFOAM's face order.
struct GridLdu {
    Label nCells = 0;
    LabelList owner, neighbour;
    ScalarList diag, upper;
};

GridLdu gridLaplacian(int n)
{
    GridLdu g;
    g.nCells = n * n;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const Label c = j * n + i;
            if (i + 1 < n) {
                g.owner.push_back(c);
                g.neighbour.push_back(c + 1);
            }
            if (j + 1 < n) {
                g.owner.push_back(c);
                g.neighbour.push_back(c + n);
            }
        }
    }
    g.upper.assign(g.owner.size(), -1.0);
    g.diag.assign(g.nCells, 0.0);
    for (std::size_t f = 0; f < g.owner.size(); ++f) {
        g.diag[g.owner[f]] += 1.0;
        g.diag[g.neighbour[f]] += 1.0;
    }
    for (int j = 0; j < n; ++j) g.diag[j * n] += 2.0;
    return g;
}

LinearSolverSettings multigridPcg()
{
    LinearSolverSettings s;
    s.method = "PCG";
    s.preconditioner = "GAMG";
    s.tolerance = 1e-10;
    return s;
}

ScalarList solveFresh(const GridLdu& g, const ScalarList& b)
{
    const LduAddressing addressing(g.nCells, g.owner, g.neighbour);
    CsrMatrix A;
    addressing.fill(g.diag, g.upper, g.upper, A);
    ScalarList x(g.nCells, 0.0);
    solveLinearSystem(A, x, b, multigridPcg());
    return x;
}

TEST(LinearSolverWorkspace, ReusesTheHierarchyAndRefreshesItForNewCoefficients)
{
    GridLdu g = gridLaplacian(40);
    LinearSolverWorkspace workspace;
    // Three right-hand sides with one matrix, as the pressure correctors of a step.
    for (int k = 1; k <= 3; ++k) {
        ScalarList b(g.nCells);
        for (Label c = 0; c < g.nCells; ++c) b[c] = std::sin(0.01 * k * c);
        CsrMatrix& A = workspace.matrix(g.nCells, g.owner, g.neighbour, g.diag, g.upper, g.upper);
        ScalarList x(g.nCells, 0.0);
        const SolverPerformance perf = solveLinearSystem(A, x, b, multigridPcg(), &workspace);
        EXPECT_TRUE(perf.converged);
        EXPECT_TRUE(x == solveFresh(g, b)) << "right-hand side " << k;
    }
    EXPECT_EQ(workspace.multigridBuilds(), 1);

    EXPECT_EQ(workspace.multigridRefreshes(), 0);

    // Changed coefficients (the next time step's A⁻¹) refresh the hierarchy's coarse
    // coefficients on its aggregates: the solution is the fresh solve's to the tolerance.
    for (std::size_t f = 0; f < g.upper.size(); f += 3) {
        g.upper[f] = -1.5;
        g.diag[g.owner[f]] += 0.5;
        g.diag[g.neighbour[f]] += 0.5;
    }
    const ScalarList b(g.nCells, 1.0);
    CsrMatrix& A = workspace.matrix(g.nCells, g.owner, g.neighbour, g.diag, g.upper, g.upper);
    ScalarList x(g.nCells, 0.0);
    EXPECT_TRUE(solveLinearSystem(A, x, b, multigridPcg(), &workspace).converged);
    EXPECT_EQ(workspace.multigridBuilds(), 1);
    EXPECT_EQ(workspace.multigridRefreshes(), 1);
    const ScalarList fresh = solveFresh(g, b);
    for (Label c = 0; c < g.nCells; ++c) EXPECT_NEAR(x[c], fresh[c], 1e-8) << "cell " << c;

    // Another structure (another mesh) builds a new one.
    const GridLdu other = gridLaplacian(30);
    CsrMatrix& B = workspace.matrix(other.nCells, other.owner, other.neighbour, other.diag,
                                    other.upper, other.upper);
    ScalarList y(other.nCells, 0.0);
    solveLinearSystem(B, y, ScalarList(other.nCells, 1.0), multigridPcg(), &workspace);
    EXPECT_EQ(workspace.multigridBuilds(), 2);
}

TEST(LinearSolverWorkspace, ACopyStartsEmpty)
{
    const GridLdu g = gridLaplacian(8);
    LinearSolverWorkspace workspace;
    CsrMatrix& A = workspace.matrix(g.nCells, g.owner, g.neighbour, g.diag, g.upper, g.upper);
    ScalarList x(g.nCells, 0.0);
    solveLinearSystem(A, x, ScalarList(g.nCells, 1.0), multigridPcg(), &workspace);
    const LinearSolverWorkspace copy(workspace);
    EXPECT_EQ(workspace.multigridBuilds(), 1);
    EXPECT_EQ(copy.multigridBuilds(), 0);
}

}  // namespace
}  // namespace keelson
