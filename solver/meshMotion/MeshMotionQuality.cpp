#include "solver/meshMotion/MeshMotionQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

#include "solver/core/ParallelLoops.h"
#include "solver/mesh/CellFaceGather.h"

namespace keelson {

namespace {

// The index i in [0, n) with the smallest key(i) below `bound`, the first of equal ones
// (what a serial scan with < finds), and its key; (bound, -1) when there is none. The
// combination below picks the same whatever the order, so the answer does not depend on
// the threads.
template <class Key>
std::pair<Scalar, Label> firstMinimum(Label n, Scalar bound, Key&& key)
{
    using Candidate = std::pair<Scalar, Label>;
    // The smaller key wins, and of equal keys the lower index: the same as a serial scan.
    return parallelReduce(
        n, Candidate{bound, -1},
        [&](Label i) {
            return Candidate{key(i), i};
        },
        [](const Candidate& x, const Candidate& y) {
            const bool earlierTie =
                y.first == x.first && x.second >= 0 && y.second >= 0 && y.second < x.second;
            return y.first < x.first || earlierTie ? y : x;
        });
}

std::string formatLocation(const Vec3& x)
{
    std::ostringstream s;
    s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ") m";
    return s.str();
}

}  // namespace

std::string MeshMotionQuality::summary() const
{
    std::ostringstream s;
    s << "min volume ratio " << minVolumeRatio << " (cell " << minVolumeRatioCell
      << "), min tetrahedron volume fraction " << minTetVolumeFraction << " (cell "
      << minTetVolumeCell << "), max non-orthogonality " << maxNonOrthogonality << " deg (face "
      << maxNonOrthogonalityFace << ")";
    return s.str();
}

MeshMotionQualityError::MeshMotionQualityError(const std::string& message, Label cell,
                                               const Vec3& location, std::string measure,
                                               Scalar value, Scalar limit)
    : std::runtime_error(message),
      cell_(cell),
      location_(location),
      measure_(std::move(measure)),
      value_(value),
      limit_(limit)
{
}

MeshMotionQuality assessMotionQuality(const PolyMesh& mesh, const VectorList& points,
                                      const ScalarList& referenceVolumes,
                                      const VectorList& referenceCentres,
                                      FaceGeometry* faceGeometry)
{
    const Label nFaces = mesh.nFaces();
    const Label nCells = mesh.nCells();
    const auto& faces = mesh.faces();
    const auto& owner = mesh.owner();
    const auto& neighbour = mesh.neighbour();

    // The faces as the mesh will have them if the points are taken (kept for movePoints).
    FaceGeometry geometry = mesh.faceGeometry(points);
    const VectorList& faceCentres = geometry.centres;
    const VectorList& faceAreas = geometry.areas;
    VectorList facePointAverages(nFaces);
    parallelForFaces(mesh.nInternalFaces(), nFaces, [&](Label f) {
        Vec3 average = Vec3::Zero();
        for (Label p : faces[f]) average += points[p];
        facePointAverages[f] = average / static_cast<Scalar>(faces[f].size());
    });
    // Each cell gathers over its faces in the order of cellFaces() (those it owns, then
    // those it neighbours), on all threads, with the same result for any number of them.
    const LabelRows& facesOfCell = mesh.cellFaces();
    VectorList cellCentres(nCells);
    parallelFor(nCells, [&](Label c) {
        Vec3 sum = Vec3::Zero();
        for (Label f : facesOfCell[c]) sum += faceCentres[f];
        cellCentres[c] = sum / static_cast<Scalar>(facesOfCell[c].size());
    });

    // Tetrahedra: 6 V = (a - apex) . ((b - apex) x (m - apex)) for each face triangle (a, b, m),
    // positive when the triangle's area vector points away from the apex.
    ScalarList volumes(nCells), minTet(nCells);
    parallelFor(nCells, [&](Label c) {
        const Vec3& apex = cellCentres[c];
        Scalar volume = 0;
        Scalar smallest = std::numeric_limits<Scalar>::max();
        for (Label f : facesOfCell[c]) {
            const Scalar sign = owner[f] == c ? 1.0 : -1.0;
            const auto addTet = [&](const Vec3& a, const Vec3& b, const Vec3& m) {
                const Scalar v = sign * (a - apex).dot((b - apex).cross(m - apex)) / 6.0;
                volume += v;
                smallest = std::min(smallest, v);
            };
            const PolyMesh::FaceRef face = faces[f];
            const std::size_t n = face.size();
            if (n == 3) {
                addTet(points[face[0]], points[face[1]], points[face[2]]);
                continue;
            }
            for (std::size_t i = 0; i < n; ++i) {
                addTet(points[face[i]], points[face[i + 1 < n ? i + 1 : 0]], facePointAverages[f]);
            }
        }
        volumes[c] = volume;
        minTet[c] = smallest;
    });

    MeshMotionQuality quality;
    const Scalar none = std::numeric_limits<Scalar>::max();
    const auto [minRatio, minRatioCell] =
        firstMinimum(nCells, none, [&](Label c) { return volumes[c] / referenceVolumes[c]; });
    quality.minVolumeRatio = minRatio;
    quality.minVolumeRatioCell = minRatioCell;
    if (minRatioCell >= 0) quality.minVolumeRatioLocation = referenceCentres[minRatioCell];
    const auto [minFraction, minFractionCell] =
        firstMinimum(nCells, none, [&](Label c) { return minTet[c] / referenceVolumes[c]; });
    quality.minTetVolumeFraction = minFraction;
    quality.minTetVolumeCell = minFractionCell;
    if (minFractionCell >= 0) quality.minTetVolumeLocation = referenceCentres[minFractionCell];
    // The largest 1 - cos(angle) is the worst face: the smallest of its negative, below 1
    // (faces with a zero-length d or area are left out).
    const auto [negativeDeficit, worstFace] =
        firstMinimum(mesh.nInternalFaces(), 1.0, [&](Label f) {
            const Vec3 d = cellCentres[neighbour[f]] - cellCentres[owner[f]];
            const Scalar denominator = d.norm() * faceAreas[f].norm();
            if (!(denominator > 0)) return 1.0;
            return -(1 - d.dot(faceAreas[f]) / denominator);
        });
    quality.maxNonOrthogonalityFace = worstFace;
    if (worstFace >= 0) {
        quality.maxNonOrthogonality =
            std::acos(std::clamp(1 + negativeDeficit, -1.0, 1.0)) * 180 / std::numbers::pi;
    }
    if (faceGeometry) *faceGeometry = std::move(geometry);
    return quality;
}

void requireAcceptableQuality(const MeshMotionQuality& quality, Scalar minVolumeRatio,
                              const std::string& what)
{
    if (!(quality.minTetVolumeFraction > 0)) {
        std::ostringstream message;
        message << what << ": cell " << quality.minTetVolumeCell << " (at "
                << formatLocation(quality.minTetVolumeLocation)
                << " in the reference mesh) would fold: a tetrahedron of its decomposition has the "
                   "volume "
                << quality.minTetVolumeFraction
                << " times the cell's reference volume, at or below the limit 0; the points "
                   "were not moved";
        throw MeshMotionQualityError(message.str(), quality.minTetVolumeCell,
                                     quality.minTetVolumeLocation, "tetrahedron",
                                     quality.minTetVolumeFraction, 0.0);
    }
    if (!(quality.minVolumeRatio >= minVolumeRatio)) {
        std::ostringstream message;
        message << what << ": cell " << quality.minVolumeRatioCell << " (at "
                << formatLocation(quality.minVolumeRatioLocation)
                << " in the reference mesh) would shrink to the volume ratio "
                << quality.minVolumeRatio << " of its reference volume, below the limit "
                << minVolumeRatio << "; the points were not moved";
        throw MeshMotionQualityError(message.str(), quality.minVolumeRatioCell,
                                     quality.minVolumeRatioLocation, "volume ratio",
                                     quality.minVolumeRatio, minVolumeRatio);
    }
}

}  // namespace keelson
