#pragma once
// Cell-to-face interpolation and face-flux helpers (explicit operators).

#include <string>

#include "solver/fields/VolField.h"

namespace keelson {

// w_f φ_P + (1 − w_f) φ_N on internal face f: the value interpolateCells gives it, for
// loops that use a face value once and need no list of them (the same expression, so the
// same bits).
template <class T>
inline T linearFaceValue(const PolyMesh& mesh, const std::vector<T>& cells, Label f)
{
    const Scalar w = mesh.weights()[f];
    return T(w * cells[mesh.owner()[f]] + (1.0 - w) * cells[mesh.neighbour()[f]]);
}

// Linear interpolation on internal faces, the boundary-condition value on boundary faces.
// Result has one value per face.
template <class T>
std::vector<T> interpolateLinear(const VolField<T>& field);

// Linear interpolation of a plain cell list; boundary faces take the owner's value.
template <class T>
std::vector<T> interpolateCells(const PolyMesh& mesh, const std::vector<T>& cells);

// This form, and that of surfaceSum below that takes an output list, write
// into a list the caller keeps from step to step (resized to the mesh when it is not): a
// new list of doubles is zeroed by one thread before the threads fill it, and the zeroing
// leaves all of it in that thread's cache. The output list is not one of the inputs.
template <class T>
void interpolateCells(const PolyMesh& mesh, const std::vector<T>& cells, std::vector<T>& faces);

// U_f · S_f on every face [m³/s].
ScalarList faceFlux(const VolVectorField& U);
ScalarList faceFlux(const PolyMesh& mesh, const VectorList& faceValues);

// Σ_f ±F_f over each cell's faces (+ for owner, − for neighbour), empty patches skipped:
// the volume integral of the divergence of a face flux.
ScalarList surfaceSum(const PolyMesh& mesh, const ScalarList& faceValues);
void surfaceSum(const PolyMesh& mesh, const ScalarList& faceValues, ScalarList& sums);
// Divergence (surfaceSum / V).
ScalarList divergence(const PolyMesh& mesh, const ScalarList& faceValues);

// Cell vector from face fluxes (least-squares inverse of the face projection):
// U_P = (Σ S Sᵀ/|S|)⁻¹ Σ S F/|S|.
VectorList reconstruct(const PolyMesh& mesh, const ScalarList& faceValues);

// Convection schemes for face values of a transported quantity.
enum class ConvectionScheme { Upwind, LinearUpwind, VanLeer, LimitedLinear, Linear };
ConvectionScheme convectionSchemeFromString(const std::string& name);

// True for faces on empty patches (no part in the discretisation).
std::vector<char> emptyFaceMask(const PolyMesh& mesh);

}  // namespace keelson
