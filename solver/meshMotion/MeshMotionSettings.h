#pragma once
// Settings of the mesh motion that follows a rigid body (MeshMotion.h).
//
// Modes:
//  - Laplacian: the point displacement d solves  div(gamma grad d) = 0  (reference study
//    eq. 14) with d rigid on the moving patches, d = 0 on fixed patches and d . n = 0 on
//    slip patches; gamma is the diffusivity below.
//  - SolidBody: every point moves with the body (the whole domain is carried along).
//  - InnerRegion: points within innerDistance of the moving patches move rigidly, points
//    beyond outerDistance stay put, and in between the rigid transform is applied by a
//    fraction that falls smoothly from 1 to 0 with the distance (BodyPose.h). With an
//    innerRegionAxis the distance is measured along that axis only, from the band of
//    heights the body spans: the whole layer of the mesh level with the body moves with it
//    and the layers above and below stretch. A body that heaves along the axis then moves
//    every column of a tank alike, so no cell is sheared and a level free surface stays
//    level in the cells it crosses (the water entry: a sheared far field made interface
//    currents).
//
// Boundaries: patches named in movingPatches follow the body; patches named in
// slipPatches and every empty patch (front and back of a 2D mesh) let their points slide
// in the patch plane; all other patches are fixed. Slip is meant for plane patches
// (symmetry planes, the 2D front and back).
//
// Example (a hull in a tank, half model, Laplacian with 1/r^2 diffusivity):
//   MeshMotionSettings s;
//   s.movingPatches = {"hull"};
//   s.slipPatches = {"midPlane"};
//   s.diffusivity = MeshMotionSettings::Diffusivity::QuadraticInverseDistance;

#include <optional>
#include <string>
#include <vector>

#include "solver/core/Types.h"

namespace keelson {

struct MeshMotionSettings {
    enum class Mode { Laplacian, SolidBody, InnerRegion };
    // gamma of eq. 14 in terms of r, the distance of a cell centre from the nearest face of
    // a moving patch (reference geometry): 1, 1/r or 1/r^2. A larger gamma near the body
    // makes the cells there move more nearly rigidly, so the deformation goes to the
    // larger cells away from it.
    enum class Diffusivity { Uniform, InverseDistance, QuadraticInverseDistance };

    Mode mode = Mode::Laplacian;
    Diffusivity diffusivity = Diffusivity::InverseDistance;
    std::vector<std::string> movingPatches;
    std::vector<std::string> slipPatches;

    // InnerRegion only [m]: 0 <= innerDistance < outerDistance.
    Scalar innerDistance = 0;
    Scalar outerDistance = 0;
    // InnerRegion only: zero for the distance to the body's faces, else the direction along
    // which the distance is measured (normalised when used).
    Vec3 innerRegionAxis = Vec3::Zero();

    // Quality watch: the motion is refused if a cell's volume falls below this fraction of
    // its reference volume, or a tetrahedron of its decomposition is not positive.
    Scalar minVolumeRatio = 0.1;

    // Laplacian only: relative residual |b - A x| / |b| of the conjugate-gradient solve.
    Scalar solverTolerance = 1e-10;
    int maxSolverIterations = 2000;
};

const char* toString(MeshMotionSettings::Mode mode);
const char* toString(MeshMotionSettings::Diffusivity diffusivity);
// "laplacian", "solidBody", "innerRegion"; nullopt for another name.
std::optional<MeshMotionSettings::Mode> meshMotionModeFromString(const std::string& name);
// "uniform", "inverseDistance", "quadraticInverseDistance"; nullopt for another name.
std::optional<MeshMotionSettings::Diffusivity> motionDiffusivityFromString(const std::string& name);

}  // namespace keelson
