#pragma once
// Mesh motion that follows one rigid body (DESIGN.md "Mesh motion", reference study
// eq. 14): given the body's pose, the new positions of all mesh points.
//
// Pose convention (BodyPose.h): a body point at x_ref in the reference geometry is at
//   x = R (x_ref - c_ref) + c,
// R the rotation (earth = R body), c_ref the centre of rotation in the reference geometry,
// c its present position; bodyPoseOf(rigidBody) gives the pose of a RigidBody.
//
// Points are always displaced from the reference points (the mesh as it was when the
// MeshMotion was made), never incrementally, so the start pose gives back the reference
// points exactly and the mesh does not drift over a long run. The modes (Laplacian,
// SolidBody, InnerRegion) and patch roles are described in MeshMotionSettings.h. On a 2D
// mesh (empty patches) the pose must keep to the plane (rotation about the empty
// direction, no motion along it) and the thickness coordinate of every point is kept
// exactly.
//
// Every proposed set of points passes the quality watch (MeshMotionQuality.h) before it is
// returned; a motion that would fold a cell or shrink it below minVolumeRatio throws
// MeshMotionQualityError naming the cell, its location, the measure and the limit, and
// the mesh keeps its last good points.
//
// Use in the time loop (the mesh must outlive the MeshMotion; only its topology is read
// after construction):
//   MeshMotion motion(mesh, settings);                 // mesh at its reference position
//   for (each time step) {
//       const MeshMotionResult moved = motion.pointsFor(bodyPoseOf(body));
//       log(moved.quality.summary());
//       const ScalarList swept = mesh.movePoints(moved.points);  // space conservation
//   }

#include <memory>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"
#include "solver/meshMotion/BodyPose.h"
#include "solver/meshMotion/MeshMotionQuality.h"
#include "solver/meshMotion/MeshMotionSettings.h"
#include "solver/meshMotion/MotionBoundary.h"

namespace keelson {

class PointDisplacementLaplacian;

struct MeshMotionResult {
    VectorList points;  // new point positions [m]
    MeshMotionQuality quality;
    FaceGeometry faces;         // the mesh's faces at `points`, for PolyMesh::movePoints
    int solverIterations = 0;   // Laplacian mode: conjugate-gradient iterations
    Scalar solverResidual = 0;  // and the relative residual reached
};

class MeshMotion {
public:
    // Throws std::invalid_argument for unknown patch names (listing the mesh's patches), a
    // patch both moving and slip, no moving patch, innerDistance >= outerDistance or a
    // negative innerDistance (InnerRegion), a fixed patch inside outerDistance
    // (InnerRegion), minVolumeRatio outside [0, 1), or a non-positive solver tolerance or
    // iteration limit.
    MeshMotion(const PolyMesh& referenceMesh, MeshMotionSettings settings);
    ~MeshMotion();
    MeshMotion(MeshMotion&&) noexcept;
    MeshMotion& operator=(MeshMotion&&) = delete;

    // The points for the body at `pose`. Throws MeshMotionQualityError (nothing returned)
    // if a cell would fold or fall below minVolumeRatio, std::invalid_argument for an
    // invalid pose (or, on a 2D mesh, one out of the plane), std::runtime_error if the
    // Laplacian solve fails. Deterministic: the same pose gives the same points, bit for bit.
    MeshMotionResult pointsFor(const BodyPose& pose) const;
    // The same with the pose given as R, c_ref and c.
    MeshMotionResult pointsFor(const Tensor3& rotation, const Vec3& referenceCentre,
                               const Vec3& centre) const;

    const MeshMotionSettings& settings() const { return settings_; }
    const VectorList& referencePoints() const { return referencePoints_; }
    const ScalarList& referenceCellVolumes() const { return referenceVolumes_; }
    const MotionBoundary& boundary() const { return boundary_; }
    // Distance of each cell centre from the moving patches (reference geometry) [m];
    // filled for the distance-based diffusivities.
    const ScalarList& cellBodyDistances() const { return cellDistances_; }
    // gamma per cell (Laplacian mode).
    const ScalarList& cellDiffusivities() const { return cellDiffusivities_; }
    // InnerRegion mode: the fraction of the rigid transform each point takes (1 within
    // innerDistance, 0 beyond outerDistance, a cosine ramp between).
    const ScalarList& rigidFractions() const { return rigidFractions_; }

private:
    VectorList displacementsFor(const BodyPose& pose, MeshMotionResult& result) const;

    const PolyMesh& mesh_;
    MeshMotionSettings settings_;
    VectorList referencePoints_;
    ScalarList referenceVolumes_;
    VectorList referenceCentres_;
    MotionBoundary boundary_;
    ScalarList cellDistances_;
    ScalarList cellDiffusivities_;
    ScalarList rigidFractions_;
    int emptyAxis_ = -1;  // the unsolved direction of a 2D mesh, or -1
    std::unique_ptr<PointDisplacementLaplacian> laplacian_;
};

// The fraction of the rigid transform at distance r from the body for the inner region:
// 1 for r <= inner, 0 for r >= outer, and 0.5 (1 + cos(pi (r - inner) / (outer - inner)))
// between (continuous with its slope, so the cells in the blend change size smoothly).
Scalar innerRegionFraction(Scalar r, Scalar innerDistance, Scalar outerDistance);

}  // namespace keelson
