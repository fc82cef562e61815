#pragma once
// The discretised transport equation of one cell field, in OpenFOAM's LDU layout:
//   diag_P φ_P + Σ_N a_PN φ_N = source_P
// with one upper coefficient a_PN (row owner, column neighbour) and one lower
// coefficient a_NP per internal face. Boundary faces contribute internalCoeffs (added to
// the diagonal, component-wise for vectors) and boundaryCoeffs (added to the source).

#include <string>

#include "solver/fields/VolField.h"
#include "solver/linearSolvers/SolverPerformance.h"

namespace keelson {

struct LinearSolverSettings;
class LinearSolverWorkspace;

template <class T>
class FvMatrix {
public:
    explicit FvMatrix(VolField<T>& field);

    // Zeroes every coefficient and the source, on all threads, as a matrix made anew for
    // the same field would be: an equation assembled every step can keep its matrix.
    void reset();

    VolField<T>& field() const { return *field_; }
    const PolyMesh& mesh() const { return field_->mesh(); }

    ScalarList& diag() { return diag_; }
    ScalarList& upper() { return upper_; }
    ScalarList& lower() { return lower_; }
    std::vector<T>& source() { return source_; }
    std::vector<T>& internalCoeffs() { return internalCoeffs_; }  // per boundary face
    std::vector<T>& boundaryCoeffs() { return boundaryCoeffs_; }  // per boundary face
    const ScalarList& diag() const { return diag_; }
    const ScalarList& upper() const { return upper_; }
    const ScalarList& lower() const { return lower_; }
    const std::vector<T>& source() const { return source_; }
    const std::vector<T>& internalCoeffs() const { return internalCoeffs_; }
    const std::vector<T>& boundaryCoeffs() const { return boundaryCoeffs_; }
    bool symmetric() const { return symmetric_; }
    void setAsymmetric() { symmetric_ = false; }

    FvMatrix& operator+=(const FvMatrix& other);
    // Adds an explicit source term S (per cell, already integrated over the volume) to the
    // right-hand side: the equation becomes ... = source + S.
    void addSource(const std::vector<T>& integratedSource);

    // A = diagonal / V, with the component average of the boundary coefficients.
    ScalarList A() const;
    // H = (source − Σ_N a_PN φ_N + boundary parts) / V for the current field.
    std::vector<T> H() const;

    // Fixes the value of one cell (a pressure reference for closed domains).
    void setReference(Label cell, Scalar value);

    // Solves for the field's internal values; returns initial/final residuals. Repeated
    // solves of one equation on one mesh may share a workspace (LinearSolver.h), which
    // keeps the matrix addressing and a multigrid hierarchy while the coefficients stay
    // the same; the result is the same with or without it.
    SolverPerformance solve(const LinearSolverSettings& settings,
                            LinearSolverWorkspace* workspace = nullptr);

private:
    VolField<T>* field_;
    ScalarList diag_, upper_, lower_;
    std::vector<T> source_;
    std::vector<T> internalCoeffs_, boundaryCoeffs_;
    bool symmetric_ = true;
};

using FvScalarMatrix = FvMatrix<Scalar>;
using FvVectorMatrix = FvMatrix<Vec3>;

}  // namespace keelson
