#include "solver/meshMotion/MeshMotionQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>

namespace keelson {

namespace {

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
                                      const VectorList& referenceCentres)
{
    const Label nFaces = mesh.nFaces();
    const Label nCells = mesh.nCells();
    const auto& faces = mesh.faces();
    const auto& owner = mesh.owner();
    const auto& neighbour = mesh.neighbour();

    VectorList faceCentres(nFaces), faceAreas(nFaces), facePointAverages(nFaces);
    for (Label f = 0; f < nFaces; ++f) {
        polygonGeometry(points, faces[f], faceCentres[f], faceAreas[f]);
        Vec3 average = Vec3::Zero();
        for (Label p : faces[f]) average += points[p];
        facePointAverages[f] = average / static_cast<Scalar>(faces[f].size());
    }
    VectorList cellCentres(nCells, Vec3::Zero());
    std::vector<int> nCellFaces(nCells, 0);
    for (Label f = 0; f < nFaces; ++f) {
        cellCentres[owner[f]] += faceCentres[f];
        ++nCellFaces[owner[f]];
        if (f < mesh.nInternalFaces()) {
            cellCentres[neighbour[f]] += faceCentres[f];
            ++nCellFaces[neighbour[f]];
        }
    }
    for (Label c = 0; c < nCells; ++c) cellCentres[c] /= nCellFaces[c];

    // Tetrahedra: 6 V = (a - apex) . ((b - apex) x (m - apex)) for each face triangle (a, b, m),
    // positive when the triangle's area vector points away from the apex.
    ScalarList volumes(nCells, 0.0);
    ScalarList minTet(nCells, std::numeric_limits<Scalar>::max());
    auto addTet = [&](Label cell, const Vec3& a, const Vec3& b, const Vec3& m, Scalar sign) {
        const Vec3& apex = cellCentres[cell];
        const Scalar v = sign * (a - apex).dot((b - apex).cross(m - apex)) / 6.0;
        volumes[cell] += v;
        minTet[cell] = std::min(minTet[cell], v);
    };
    for (Label f = 0; f < nFaces; ++f) {
        const PolyMesh::Face& face = faces[f];
        const std::size_t n = face.size();
        const bool internal = f < mesh.nInternalFaces();
        auto addTriangle = [&](const Vec3& a, const Vec3& b, const Vec3& m) {
            addTet(owner[f], a, b, m, 1.0);
            if (internal) addTet(neighbour[f], a, b, m, -1.0);
        };
        if (n == 3) {
            addTriangle(points[face[0]], points[face[1]], points[face[2]]);
            continue;
        }
        for (std::size_t i = 0; i < n; ++i) {
            addTriangle(points[face[i]], points[face[(i + 1) % n]], facePointAverages[f]);
        }
    }

    MeshMotionQuality quality;
    quality.minVolumeRatio = std::numeric_limits<Scalar>::max();
    quality.minTetVolumeFraction = std::numeric_limits<Scalar>::max();
    for (Label c = 0; c < nCells; ++c) {
        const Scalar ratio = volumes[c] / referenceVolumes[c];
        if (ratio < quality.minVolumeRatio) {
            quality.minVolumeRatio = ratio;
            quality.minVolumeRatioCell = c;
            quality.minVolumeRatioLocation = referenceCentres[c];
        }
        const Scalar tetFraction = minTet[c] / referenceVolumes[c];
        if (tetFraction < quality.minTetVolumeFraction) {
            quality.minTetVolumeFraction = tetFraction;
            quality.minTetVolumeCell = c;
            quality.minTetVolumeLocation = referenceCentres[c];
        }
    }
    Scalar maxCosineDeficit = -1;  // 1 - cos(angle); the largest is the worst face
    for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
        const Vec3 d = cellCentres[neighbour[f]] - cellCentres[owner[f]];
        const Scalar denominator = d.norm() * faceAreas[f].norm();
        if (!(denominator > 0)) continue;
        const Scalar deficit = 1 - d.dot(faceAreas[f]) / denominator;
        if (deficit > maxCosineDeficit) {
            maxCosineDeficit = deficit;
            quality.maxNonOrthogonalityFace = f;
        }
    }
    if (quality.maxNonOrthogonalityFace >= 0) {
        quality.maxNonOrthogonality =
            std::acos(std::clamp(1 - maxCosineDeficit, -1.0, 1.0)) * 180 / std::numbers::pi;
    }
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
