#include "solver/meshMotion/MeshMotion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "solver/mesh/CellFaceGather.h"
#include "solver/meshMotion/PatchDistance.h"
#include "solver/meshMotion/PointDisplacementLaplacian.h"

namespace keelson {

namespace {

void validateSettings(const MeshMotionSettings& s)
{
    auto fail = [](const std::string& why) {
        throw std::invalid_argument("mesh motion settings: " + why);
    };
    if (!(s.minVolumeRatio >= 0 && s.minVolumeRatio < 1)) {
        fail("minVolumeRatio " + std::to_string(s.minVolumeRatio) + " is outside [0, 1)");
    }
    if (s.mode == MeshMotionSettings::Mode::InnerRegion) {
        if (!(s.innerDistance >= 0) || !std::isfinite(s.outerDistance)) {
            fail("innerDistance must be at least 0 and outerDistance finite (they are " +
                 std::to_string(s.innerDistance) + " and " + std::to_string(s.outerDistance) +
                 " m)");
        }
        if (!s.innerRegionAxis.allFinite()) fail("innerRegionAxis is not finite");
        if (!(s.innerDistance < s.outerDistance)) {
            fail("innerDistance " + std::to_string(s.innerDistance) +
                 " m must be less than outerDistance " + std::to_string(s.outerDistance) +
                 " m, so that the rigid region blends into the fixed one");
        }
    }
    if (s.mode == MeshMotionSettings::Mode::Laplacian) {
        if (!(s.solverTolerance > 0 && s.solverTolerance < 1)) {
            fail("solverTolerance " + std::to_string(s.solverTolerance) + " is outside (0, 1)");
        }
        if (s.maxSolverIterations < 1) {
            fail("maxSolverIterations " + std::to_string(s.maxSolverIterations) +
                 " must be positive");
        }
    }
}

std::string describePose(const BodyPose& pose)
{
    const Eigen::AngleAxisd angleAxis(pose.rotation);
    const Vec3 shift = pose.centre - pose.referenceCentre;
    std::ostringstream s;
    s << "mesh motion to the pose rotated " << angleAxis.angle() * 180 / std::numbers::pi
      << " deg and moved by (" << shift.x() << ", " << shift.y() << ", " << shift.z() << ") m";
    return s.str();
}

// A fixed patch that holds `point`.
Label fixedPatchOf(const PolyMesh& mesh, const MotionBoundary& boundary, Label point)
{
    for (Label patch : boundary.fixedPatches) {
        const Patch& p = mesh.patches()[patch];
        for (Label f = p.start; f < p.start + p.size; ++f) {
            const auto& face = mesh.faces()[f];
            if (std::find(face.begin(), face.end(), point) != face.end()) return patch;
        }
    }
    return boundary.fixedPatches.front();
}

void requireInPlaneMotion(const BodyPose& pose, int emptyAxis)
{
    const Vec3 e = Vec3::Unit(emptyAxis);
    const Scalar tilt = (pose.rotation * e - e).norm();
    const Vec3 shift = pose.centre - pose.referenceCentre;
    if (tilt > 1e-9 || std::abs(shift[emptyAxis]) > 1e-9 * (1 + shift.norm())) {
        std::ostringstream message;
        message << "mesh motion: the mesh is 2D (empty patches normal to the "
                << "xyz"[emptyAxis] << " axis), but the body pose tilts that axis by " << tilt
                << " or moves along it by " << shift[emptyAxis]
                << " m; a 2D mesh can only follow motion in its plane";
        throw std::invalid_argument(message.str());
    }
}

}  // namespace

Scalar innerRegionFraction(Scalar r, Scalar innerDistance, Scalar outerDistance)
{
    if (r <= innerDistance) return 1;
    if (r >= outerDistance) return 0;
    const Scalar t = (r - innerDistance) / (outerDistance - innerDistance);
    return 0.5 * (1 + std::cos(std::numbers::pi * t));
}

MeshMotion::MeshMotion(const PolyMesh& referenceMesh, MeshMotionSettings settings)
    : mesh_(referenceMesh),
      settings_(std::move(settings)),
      referencePoints_(referenceMesh.points()),
      referenceVolumes_(referenceMesh.cellVolumes()),
      referenceCentres_(referenceMesh.cellCentres())
{
    validateSettings(settings_);
    if (mesh_.nSolvedDimensions() == 2) {
        Eigen::Index axis = 0;
        mesh_.solutionDirections().minCoeff(&axis);
        emptyAxis_ = static_cast<int>(axis);
    }
    boundary_ = classifyMotionBoundary(mesh_, settings_);
    using Mode = MeshMotionSettings::Mode;
    using Diffusivity = MeshMotionSettings::Diffusivity;

    if (settings_.mode == Mode::Laplacian) {
        cellDiffusivities_.assign(mesh_.nCells(), 1.0);
        if (settings_.diffusivity != Diffusivity::Uniform) {
            const PatchDistance body(mesh_, boundary_.movingPatches);
            cellDistances_.resize(mesh_.nCells());
            for (Label c = 0; c < mesh_.nCells(); ++c) {
                // A cell centre lies inside its cell, so r > 0 off the body.
                const Scalar r = body.distance(mesh_.cellCentres()[c]);
                cellDistances_[c] = r;
                cellDiffusivities_[c] =
                    settings_.diffusivity == Diffusivity::InverseDistance ? 1 / r : 1 / (r * r);
            }
        }
        laplacian_ = std::make_unique<PointDisplacementLaplacian>(
            mesh_, boundary_, cellDiffusivities_, settings_.solverTolerance,
            settings_.maxSolverIterations);
    } else if (settings_.mode == Mode::InnerRegion) {
        const bool alongAxis = settings_.innerRegionAxis.squaredNorm() > 0;
        std::optional<PatchDistance> body;
        // Along an axis: the band of heights the body's points span.
        Vec3 axis = Vec3::Zero();
        Scalar bodyLow = std::numeric_limits<Scalar>::max(), bodyHigh = -bodyLow;
        if (alongAxis) {
            axis = settings_.innerRegionAxis.normalized();
            for (Label p = 0; p < mesh_.nPoints(); ++p) {
                if (boundary_.role[p] != PointMotionRole::Moving) continue;
                bodyLow = std::min(bodyLow, axis.dot(referencePoints_[p]));
                bodyHigh = std::max(bodyHigh, axis.dot(referencePoints_[p]));
            }
        } else {
            body.emplace(mesh_, boundary_.movingPatches);
        }
        auto distanceFromBody = [&](const Vec3& x) {
            if (!alongAxis) return body->distance(x);
            const Scalar h = axis.dot(x);
            return std::max({Scalar(0), h - bodyHigh, bodyLow - h});
        };
        rigidFractions_.resize(mesh_.nPoints());
        Label nearestFixedPoint = -1;
        Scalar nearestFixedDistance = std::numeric_limits<Scalar>::max();
        for (Label p = 0; p < mesh_.nPoints(); ++p) {
            const PointMotionRole role = boundary_.role[p];
            const Scalar r =
                role == PointMotionRole::Moving ? 0 : distanceFromBody(referencePoints_[p]);
            if (role == PointMotionRole::Fixed && r < nearestFixedDistance) {
                nearestFixedDistance = r;
                nearestFixedPoint = p;
            }
            rigidFractions_[p] =
                role == PointMotionRole::Fixed
                    ? 0
                    : innerRegionFraction(r, settings_.innerDistance, settings_.outerDistance);
        }
        if (nearestFixedPoint >= 0 && nearestFixedDistance < settings_.outerDistance) {
            std::ostringstream message;
            message << "mesh motion settings: fixed patch '"
                    << mesh_.patches()[fixedPatchOf(mesh_, boundary_, nearestFixedPoint)].name
                    << "' comes within " << nearestFixedDistance << " m of the moving patches"
                    << (alongAxis ? " along innerRegionAxis" : "") << " (point "
                    << nearestFixedPoint
                    << "), inside outerDistance " << settings_.outerDistance
                    << " m; fixed points must lie beyond outerDistance (reduce it, or name the "
                       "patch a slip patch)";
            throw std::invalid_argument(message.str());
        }
    }
}

MeshMotion::~MeshMotion() = default;
MeshMotion::MeshMotion(MeshMotion&&) noexcept = default;

VectorList MeshMotion::displacementsFor(const BodyPose& pose, MeshMotionResult& result) const
{
    using Mode = MeshMotionSettings::Mode;
    const auto nPoints = referencePoints_.size();
    VectorList d(nPoints, Vec3::Zero());
    switch (settings_.mode) {
        case Mode::SolidBody:
            parallelFor(static_cast<Label>(nPoints),
                        [&](Label p) { d[p] = pose.displacement(referencePoints_[p]); });
            break;
        case Mode::InnerRegion: {
            const BodyPoseBlend blend(pose);
            parallelFor(static_cast<Label>(nPoints), [&](Label p) {
                if (boundary_.role[p] == PointMotionRole::Fixed || rigidFractions_[p] == 0) {
                    return;
                }
                d[p] = blend.displacement(referencePoints_[p], rigidFractions_[p]);
                // Slip points stay in their planes, whatever the rigid motion does.
                if (boundary_.role[p] == PointMotionRole::Slip) {
                    d[p] = boundary_.projectOntoSlipPlanes(p, d[p]);
                }
            });
            break;
        }
        case Mode::Laplacian: {
            DisplacementSolveReport report;
            d = laplacian_->displacements(pose, report);
            result.solverIterations = report.iterations;
            result.solverResidual = report.relativeResidual;
            break;
        }
    }
    return d;
}

MeshMotionResult MeshMotion::pointsFor(const BodyPose& pose) const
{
    pose.validate();
    if (emptyAxis_ >= 0) requireInPlaneMotion(pose, emptyAxis_);
    MeshMotionResult result;
    VectorList d = displacementsFor(pose, result);
    // Round-off of an in-plane rotation must not change the thickness of a 2D mesh.
    const auto nPoints = static_cast<Label>(referencePoints_.size());
    result.points.resize(referencePoints_.size());
    parallelFor(nPoints, [&](Label p) {
        if (emptyAxis_ >= 0) d[p][emptyAxis_] = 0;
        result.points[p] = referencePoints_[p] + d[p];
    });
    result.quality = assessMotionQuality(mesh_, result.points, referenceVolumes_, referenceCentres_,
                                         &result.faces);
    requireAcceptableQuality(result.quality, settings_.minVolumeRatio, describePose(pose));
    return result;
}

MeshMotionResult MeshMotion::pointsFor(const Tensor3& rotation, const Vec3& referenceCentre,
                                       const Vec3& centre) const
{
    return pointsFor(BodyPose{rotation, referenceCentre, centre});
}

}  // namespace keelson
