#pragma once
// Sparse linear solvers for the matrices of FvMatrix, in compressed-row form so rows can
// be processed in parallel and swept in order.

#include <string>

#include "solver/core/Types.h"
#include "solver/linearSolvers/SolverPerformance.h"

namespace keelson {

struct LinearSolverSettings {
    std::string method = "PCG";  // "PCG" (symmetric), "PBiCGStab" (DILU), "symGaussSeidel"
    double tolerance = 1e-7;
    double relTol = 0.0;
    int maxIterations = 1000;
    int minIterations = 0;
    // PCG only: "DIC" (incomplete Cholesky) or "GAMG" (one V-cycle of aggregation
    // multigrid, AggregationMultigrid.h).
    std::string preconditioner = "DIC";
};

// A square sparse matrix in CSR form with the diagonal kept apart.
struct CsrMatrix {
    Label n = 0;
    LabelList rowStart;  // n + 1 entries
    LabelList column;    // off-diagonal columns, ascending within a row
    ScalarList value;    // off-diagonal values
    ScalarList diagonal;
    LabelList transposeEntry;  // index of entry (j, i) for entry (i, j)

    void multiply(const ScalarList& x, ScalarList& y) const;
};

// Row/column structure of an LDU matrix on a mesh, built once and reused.
struct LduAddressing {
    Label nCells = 0;
    LabelList rowStart;
    LabelList column;
    // For each CSR entry, the internal face and whether it is the face's upper (row =
    // owner) or lower (row = neighbour) coefficient.
    LabelList entryFace;
    std::vector<char> entryIsUpper;

    LduAddressing() = default;
    LduAddressing(Label nCells, const LabelList& owner, const LabelList& neighbour);
    void fill(const ScalarList& diag, const ScalarList& upper, const ScalarList& lower,
              CsrMatrix& matrix) const;
};

SolverPerformance solveLinearSystem(const CsrMatrix& A, ScalarList& x, const ScalarList& b,
                                    const LinearSolverSettings& settings);

}  // namespace keelson
