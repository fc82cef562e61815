#pragma once
// A sphere on the axis of a cylindrical tank, as an axisymmetric wedge (AxisymmetricWedge.h):
// the meridian half (r >= 0) of the 2D circle-in-tank O-grid of BodyInTankMesh.h, revolved
// by a small angle about the vertical axis. For the floating-sphere and water-entry cases
// (issue 6): a few thousand cells instead of the quarter tank's tens of thousands.
//
// The meridian section: the half circle of radius R about (0, centreHeight) in the half
// square of half-width `squareHalfWidth` (the O-grid: nTangential cells along each edge of
// the square, i.e. 2 nTangential around the half circle, nRadial from the circle to the
// square), then rectangular blocks out to the tank's side at r = tankRadius, its bottom
// and its top. The line r = 0 (the meridian mesh's symmetry plane) becomes the axis; the
// cells along it become prisms.
//
// Axes: z up along the axis, which passes through x = y = 0; the wedge's centre plane is
// y = 0 and its sides lie at ±angle/2 about it.
// Patches, in this order: the body (wall, default "body"), the side, the bottom and the top
// in the order of `walls` (walls sharing a name are one patch, of one type), then the
// wedge sides "front" and "back" (names from `wedge`).
//
// Example (the floating sphere, R = 0.1 m, its centre on the waterline z = 0):
//   AxisymmetricSphereInTankSettings s;
//   s.radius = 0.1;
//   s.squareHalfWidth = 0.16;
//   s.tankRadius = 0.6;
//   s.tankBottom = -0.5;
//   s.tankTop = 0.35;
//   PolyMesh mesh = generateAxisymmetricSphereInTankMesh(s);

#include <array>
#include <string>

#include "solver/mesh/AxisymmetricWedge.h"
#include "solver/mesh/BodyInTankMesh.h"

namespace keelson {

struct AxisymmetricSphereInTankSettings {
    enum Wall { Side = 0, Bottom = 1, Top = 2 };

    Scalar radius = 0.1;
    Scalar centreHeight = 0;       // z of the sphere's centre [m]
    Scalar squareHalfWidth = 0.2;  // half-width of the square about the circle (> radius)
    Scalar tankRadius = 0.6;       // the side wall's radius (>= squareHalfWidth)
    Scalar tankBottom = -0.6;      // z of the bottom
    Scalar tankTop = 0.6;          // z of the top

    Label nTangential = 16;        // cells along each edge of the square (even)
    Label nRadial = 12;            // cells from the circle to the square
    Scalar radialExpansion = 4.0;  // width of the cell at the square / at the circle
    Scalar shellRounding = 4.0;    // as in BodyInTankMesh.h (>= 1)
    CubeSphereMap map = CubeSphereMap::Equiangular;

    std::string bodyPatchName = "body";
    // Side (r = tankRadius), bottom, top: patch, type, cells from the square, expansion.
    std::array<TankWall, 3> walls{TankWall{"side", PatchType::Wall, 8, 1.0},
                                  TankWall{"bottom", PatchType::Wall, 8, 1.0},
                                  TankWall{"atmosphere", PatchType::Patch, 8, 1.0}};
    WedgeSettings wedge;  // angle and side names; its axes are set by the generator
};

// The meridian section's settings (a half-domain CylinderInTankSettings in the x-y plane,
// x = r, y = z) that the generator revolves.
CylinderInTankSettings meridianSection(const AxisymmetricSphereInTankSettings& settings);

// Throws std::invalid_argument naming the parameter (in this struct's terms) and the reason
// for settings that cannot give a mesh; std::runtime_error if the mesh fails its check.
PolyMesh generateAxisymmetricSphereInTankMesh(const AxisymmetricSphereInTankSettings& settings);

}  // namespace keelson
