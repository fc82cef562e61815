#pragma once
// The explicit part of the Laplacian face flux Γ S·∇φ on non-orthogonal and skewed faces.
//
// The matrix carries the two-point part Γ|S| δ (φ_N − φ_P), δ = 1/(d·n), d = C_N − C_P.
// Split S = |S| δ d + |S| k (k = n − δ d, tangential to the face). The two-point
// difference is the derivative along d at a point of the line C_P C_N, which on a
// skewed face misses the face centre x_f: it meets the face at x_i ≠ x_f. Shifting both
// ends by the skewness vector s = x_f − x_i (in the face plane) moves it onto the face
// centre's normal line, so the explicit flux is
//   Γ|S| [ δ s·(∇φ_N − ∇φ_P) + k·(∇_t φ)_f ]
// with least-squares cell gradients ∇φ_P, ∇φ_N and the tangential face gradient
// (∇_t φ)_f from point values (PointInterpolation.h) by Stokes' theorem on the face
// polygon, (∇_t φ)_f = Σ_edges ½(φ_a + φ_b) (e × n) / |S|, which is evaluated at the
// face centre, as the flux's midpoint rule asks. A cell gradient interpolated to the
// face instead is the gradient at x_i, and its O(h²) errors, large on coarse distorted
// cells, enter the flux through k directly (measured in DiscretisationOrderTest: on the
// skewed unit square the Laplacian then converged at 1.27, 1.52, 1.82, 1.94 from 8 to
// 128 cells, second order only from 64 cells on).
// On a value-fixing boundary face d runs from C_P to x_f (no skewness) and the flux adds
// Γ|S| k·∇φ_P. Both corrections vanish on orthogonal, unskewed faces (uniform meshes).
//
// Cost, measured on 36,100 skewed 2D cells (73,000 points), one core, CPU time per call:
// scalar 12.9 ms against 3.0 ms for the cell-gradient form (the point values take most),
// vector 49–64 ms against 31–37 ms (there the vector least-squares gradient dominates).
// The cell-gradient form stays selectable.

#include <string>

#include "solver/fields/VolField.h"

namespace keelson {

enum class LaplacianCorrectionScheme {
    Uncorrected,   // the two-point part alone
    CellGradient,  // Γ|S| k·∇φ_f with the least-squares cell gradient interpolated to the face
    SkewCorrected  // skewness and tangential parts as above (the default)
};
// "uncorrected", "cellGradient", "corrected"; throws std::invalid_argument otherwise.
LaplacianCorrectionScheme laplacianCorrectionSchemeFromString(const std::string& name);

// s_f = x_f − x_i on internal face f (zero where C_P C_N is parallel to the face).
Vec3 skewnessVector(const PolyMesh& mesh, Label f);
// The same on every face (zero on boundary faces).
VectorList skewnessVectors(const PolyMesh& mesh);

// Explicit flux [Γ φ-units · m²/m] on every face (zero on faces that need none), to be
// added to the two-point flux; for a vector field each component alike.
template <class T>
std::vector<T> laplacianCorrectionFlux(
    const VolField<T>& field, const ScalarList& gammaFace,
    LaplacianCorrectionScheme scheme = LaplacianCorrectionScheme::SkewCorrected);

}  // namespace keelson
