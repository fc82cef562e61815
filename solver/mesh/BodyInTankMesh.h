#pragma once
// Structured hexahedral O-grid meshes of a body in a rectangular tank, for the floating
// body and water-entry validation cases: a circular cylinder (2D) and a sphere (3D).
//
// Layout (3D; the 2D mesh is its section in the x-y plane, extruded by one cell in z):
//  - The sphere (centre C, radius R) sits in an axis-aligned cube of half-width c > R
//    about C. Between them lies the cube-sphere O-grid: each cube face is split at its
//    centre lines into four quadrant blocks of (n/2) x (n/2) cells, n = nTangential cells
//    along a cube edge, with nRadial cells from the sphere out to the cube.
//  - A point of a cube face with normalised face coordinates (q1, q2) in [-1, 1]^2 lies at
//    C + c (f(q1), f(q2), ±1) on the cube and at C + R (f(q1), f(q2), ±1) / |...| on the
//    sphere, with f(q) = tan(pi q / 4) (Equiangular: the grid lines seen from the centre
//    are equally spaced in angle; the largest and smallest sphere faces differ in area by
//    a factor of about 1.3) or f(q) = q (Gnomonic: the cube face is uniform, the sphere's
//    corner faces are 3^(3/2) = 5.2 times smaller than its central ones). The grid lines
//    between the two are radial, so cells meet the body orthogonally. With zeta in [0, 1]
//    the geometrically graded parameter along a line (radialExpansion = width of the last
//    cell, at the cube / width of the first, at the body), the point on the line through
//    the cube point B lies at distance
//        r = R + zeta (c - R) + zeta^m (|B - C| - c),   m = shellRounding >= 1,
//    from the centre: a sphere growing from the body to the cube's inscribed sphere, plus
//    zeta^m of the cube's excess over that sphere. With m = 1 the shells flatten towards
//    the cube at a steady rate and the radial lines cross them at up to ~51 degrees near
//    the cube's corners, where a radial line meets the cube face at arccos(1/sqrt(3)) =
//    54.7 degrees. A larger m keeps the shells round for longer, which lowers that angle,
//    but leaves more of the corners' excess to the last layers, whose cells then grow
//    faster. Measured on the default sphere mesh (m = 1, 2, 4, 8): maximum
//    non-orthogonality 50.7, 47.7, 41.1, 36.0 degrees; largest volume ratio of
//    neighbouring cells 1.4, 1.8, 2.7, 5.3. The default m = 4 keeps both moderate.
//  - The rest of the tank box is filled by axis-aligned blocks (3 x 3 x 3 minus the cube).
//    Along each axis the band of the cube's extent carries the cube's n cells spaced by f,
//    and the layer between the cube and each tank wall has that wall's own cell count and
//    expansion (width of the cell at the wall / width of the cell at the cube; > 1 coarsens
//    towards the wall). A wall flush with the cube face has no layer (its count is unused).
//
// Vertical axis and symmetry: the 2D meshes of Keelson lie in the x-y plane with gravity
// along -y and z the empty direction (one cell from z = 0 to z = thickness); the 3D
// meshes use ship axes, z up. The symmetry planes contain the vertical axis through the
// body centre: in 3D, Half keeps y >= C.y (plane y = C.y, patch "symmetryY") and Quarter
// keeps x >= C.x and y >= C.y (planes "symmetryX" and "symmetryY"); in 2D, halfDomain
// keeps x >= C.x (plane x = C.x, patch "symmetryX"). The tank box is always given whole;
// the mesh is its part on the kept side of the planes.
//
// Patches, in this order: the body (wall, default name "body"); the tank walls in the
// order x-min, x-max, y-min, y-max[, z-min, z-max] (3D) with names and types from the
// settings (walls sharing a name are one patch; they must share its type too; a wall cut
// away by a symmetry plane has no faces and no patch); "symmetryX", "symmetryY" (type
// symmetry) when present; in 2D, "frontAndBack" (type empty). Defaults: 2D "left",
// "right", "bottom" (walls) and "atmosphere" (patch) at the top; 3D "xMin", "xMax",
// "yMin", "yMax", "bottom" (walls) and "atmosphere" (patch) at the top (z-max).
//
// Points on the body lie on the circle or sphere to round-off; the faces between them are
// flat, so the mesh volume approaches (tank - body) at second order in the cell size.
// Cells and points are numbered like OpenFOAM's blockMesh for the equivalent block
// layout (BlockMesher.h); the generated mesh is checked with requireValidMesh().
//
// Example (a quarter of a sphere, R = 0.1 m, in a tall tank, finer near the body):
//   SphereInTankSettings s;
//   s.radius = 0.1;
//   s.centre = Vec3(0, 0, 1.0);
//   s.cubeHalfWidth = 0.2;
//   s.tankMin = Vec3(-1, -1, -1);
//   s.tankMax = Vec3(1, 1, 1.6);
//   s.domain = SphereInTankSettings::Domain::Quarter;
//   s.walls[TankWall::ZMin].cells = 40;  // the long drop below the sphere
//   PolyMesh mesh = generateSphereInTankMesh(s);

#include <array>
#include <string>

#include <Eigen/Core>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

// One side of the tank: the patch its faces belong to and the cells between it and the
// cube (or square) around the body.
struct TankWall {
    enum Side { XMin = 0, XMax = 1, YMin = 2, YMax = 3, ZMin = 4, ZMax = 5 };

    std::string patchName;
    PatchType patchType = PatchType::Wall;
    Label cells = 8;         // cells from the cube face to the wall (>= 1 unless flush)
    Scalar expansion = 1.0;  // width of the cell at the wall / width at the cube (> 0)
};

enum class CubeSphereMap { Equiangular, Gnomonic };

// Circular cylinder (axis z) in a rectangular tank, one cell thick: the x-y plane section.
struct CylinderInTankSettings {
    Scalar radius = 0.1;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    Scalar squareHalfWidth = 0.2;  // half-width of the square around the circle (> radius)
    Eigen::Vector2d tankMin = Eigen::Vector2d(-0.6, -0.6);
    Eigen::Vector2d tankMax = Eigen::Vector2d(0.6, 0.6);
    Scalar thickness = 0.1;  // extent in z (z from 0 to thickness)

    Label nTheta = 64;             // cells around the whole circle (a multiple of 8)
    Label nRadial = 12;            // cells from the circle to the square
    Scalar radialExpansion = 4.0;  // width of the cell at the square / at the circle
    Scalar shellRounding = 4.0;    // m of the layout above (>= 1)
    CubeSphereMap map = CubeSphereMap::Equiangular;
    bool halfDomain = false;  // keep x >= centre.x, symmetry plane x = centre.x

    std::string bodyPatchName = "body";
    // x-min, x-max, y-min, y-max (TankWall::Side order).
    std::array<TankWall, 4> walls{TankWall{"left", PatchType::Wall, 8, 1.0},
                                  TankWall{"right", PatchType::Wall, 8, 1.0},
                                  TankWall{"bottom", PatchType::Wall, 8, 1.0},
                                  TankWall{"atmosphere", PatchType::Patch, 8, 1.0}};
};

// Sphere in a rectangular tank (ship axes, z up).
struct SphereInTankSettings {
    enum class Domain { Full, Half, Quarter };

    Scalar radius = 0.1;
    Vec3 centre = Vec3::Zero();
    Scalar cubeHalfWidth = 0.2;  // half-width of the cube around the sphere (> radius)
    Vec3 tankMin = Vec3(-0.6, -0.6, -0.6);
    Vec3 tankMax = Vec3(0.6, 0.6, 0.6);

    Label nTangential = 16;        // cells along each edge of the cube (even)
    Label nRadial = 12;            // cells from the sphere to the cube
    Scalar radialExpansion = 4.0;  // width of the cell at the cube / at the sphere
    Scalar shellRounding = 4.0;    // m of the layout above (>= 1)
    CubeSphereMap map = CubeSphereMap::Equiangular;
    Domain domain = Domain::Full;

    std::string bodyPatchName = "body";
    // x-min, x-max, y-min, y-max, z-min, z-max (TankWall::Side order).
    std::array<TankWall, 6> walls{TankWall{"xMin", PatchType::Wall, 8, 1.0},
                                  TankWall{"xMax", PatchType::Wall, 8, 1.0},
                                  TankWall{"yMin", PatchType::Wall, 8, 1.0},
                                  TankWall{"yMax", PatchType::Wall, 8, 1.0},
                                  TankWall{"bottom", PatchType::Wall, 8, 1.0},
                                  TankWall{"atmosphere", PatchType::Patch, 8, 1.0}};
};

// Throw std::invalid_argument naming the parameter and the reason when the settings
// cannot give a mesh: non-positive or non-finite radius, thickness, expansions; the cube
// (square) not strictly larger than the body or not inside the tank; counts below 1 (a
// wall flush with the cube needs none); shellRounding below 1 or not finite; nTheta not a
// multiple of 8, nTangential odd;
// empty or clashing patch names, one name with two types.
void validateCylinderInTankSettings(const CylinderInTankSettings& settings);
void validateSphereInTankSettings(const SphereInTankSettings& settings);

// Build the mesh: validate the settings (std::invalid_argument as above), generate, and
// check it with requireValidMesh (std::runtime_error, which valid settings do not meet).
PolyMesh generateCylinderInTankMesh(const CylinderInTankSettings& settings);
PolyMesh generateSphereInTankMesh(const SphereInTankSettings& settings);

}  // namespace keelson
