#pragma once
// Triangulated bodies with known geometry, generated in code: the verification cases of
// the hydrostatics (a box, whose triangulation is exact; a sphere, a horizontal cylinder
// and the Wigley hull, whose triangulations converge to the smooth bodies as they are
// refined) and the input of the import benchmark. Every surface is closed (except a half
// model) and oriented with outward normals.

#include "solver/core/Types.h"
#include "solver/geometry/TriSurface.h"

namespace keelson {

// Axis-aligned box [min, max]; each face divided into an nx × ny × nz lattice of
// squares, each split into two triangles. Throws std::invalid_argument unless
// min < max componentwise and every count >= 1.
TriSurface makeBox(const Vec3& min, const Vec3& max, int nx = 1, int ny = 1, int nz = 1);

// Latitude–longitude sphere: nLatitude bands between the poles (>= 2), nLongitude
// meridians (>= 3); the poles lie on the z axis through the centre. All points lie on
// the sphere, so the polyhedron is inscribed and convex.
// Triangles: 2 nLongitude (nLatitude - 1).
TriSurface makeSphere(const Vec3& centre, Scalar radius, int nLatitude, int nLongitude);

// Cylinder with its axis along x from `firstEndCentre` to firstEndCentre + length e_x: a
// regular nAround-gon prism (inscribed in the circle of `radius`, a vertex at the +y
// side), nAlong stations along the axis (>= 1), flat ends fanned from their centres.
TriSurface makeCylinderAlongX(const Vec3& firstEndCentre, Scalar radius, Scalar length, int nAround,
                              int nAlong = 1);

// The Wigley hull  y = ±(B/2) (1 − ξ²) (1 − ζ²),  ξ = 2x/L ∈ [−1, 1],  ζ = (z − T)/T,
// for 0 <= z <= T (keel at z = 0, design waterline at z = T, midship at x = 0), wall-sided
// above the waterline up to a flat deck at z = depth. Points on an nLength × nDraft grid
// below the waterline, all quads split along the same diagonal; stem, stern and keel are
// lines on the centre plane where the two sides meet.
struct WigleyHullParameters {
    Scalar length = 1.0;
    Scalar beam = 0.1;
    Scalar draft = 0.0625;
    Scalar depth = 0.1;      // deck height above the keel, > draft
    int nLength = 40;        // intervals along x (even, so that x = 0 is a station)
    int nDraft = 16;         // intervals from keel to waterline
    int nAbove = 2;          // intervals from waterline to deck
    bool halfModel = false;  // port side only (y >= 0), open along the centre plane
};
TriSurface makeWigleyHull(const WigleyHullParameters& parameters);

}  // namespace keelson
