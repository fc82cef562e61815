#pragma once
// Areas of a set of patches, for the monitors and for resistance coefficients
// (C_T = R_T / (½ ρ V² S) uses the wetted surface S).
//
// The wetted area of a body cut by the free surface is the water fraction of each face
// times its area, S_w = Σ_f α_f |S_f|, with α_f the boundary value of the VOF volume
// fraction (1 = water). α_f is used as given: values a bounded VOF scheme leaves a few
// round-offs outside [0, 1] are not clipped, so S_w stays a linear function of α.

#include <span>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

// Σ_f |S_f| over the patches [m²].
Scalar patchArea(const PolyMesh& mesh, std::span<const Label> patches);

// Σ_f α_f |S_f| over the patches [m²]; `boundaryAlpha` holds one value per boundary face
// (face − nInternalFaces, as VolField::boundaryValues()). Throws std::invalid_argument
// for a patch out of range or listed twice and for a list of the wrong length.
Scalar wettedArea(const PolyMesh& mesh, std::span<const Label> patches,
                  std::span<const Scalar> boundaryAlpha);

}  // namespace keelson
