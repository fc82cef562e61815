#pragma once
// Mesh quality checks in the manner of OpenFOAM's checkMesh, with the same definitions
// and default thresholds, so that the numbers compare with checkMesh on the same mesh.
//
// Errors (the mesh cannot be used; ok() is false):
//  - face order: internal faces not in upper-triangular order (owner < neighbour, sorted
//    by owner, then neighbour), as PolyMesh promises;
//  - zero-area faces;
//  - open cells: openness |sum_f S_f| / sum_f |S_f| over the cell's outward area vectors
//    above 1e-6 (checkMesh's closedThreshold);
//  - non-positive cell volumes;
//  - wrong face orientation: d . S_f <= 0, with d from the owner centre to the neighbour
//    centre (internal faces) or to the face centre (boundary faces), i.e. the area
//    vector does not point out of its owner.
// Warnings (the mesh is usable but the results may suffer; ok() stays true):
//  - non-orthogonality of internal faces, the angle between d and S_f, above 70 degrees
//    (checkMesh's nonOrthThreshold). The average, as checkMesh reports it, is the angle
//    whose cosine is the mean cosine over the internal faces;
//  - skewness above 4 (checkMesh's skewThreshold): the distance from the face centre to
//    the point where the line from the owner centre along d meets the face plane,
//    divided by the face's extent in that direction (at least 0.2 |d| for internal and
//    0.4 |d| for boundary faces, where d runs along the normal to the face centre).
//
// Example:
//   const MeshCheckReport report = checkMesh(mesh);
//   std::cout << report.summary();
//   requireValidMesh(mesh, "hull mesh");  // throws std::runtime_error if !ok()

#include <cstddef>
#include <string>
#include <vector>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

// One offending (or worst) cell or face.
struct MeshDefect {
    Label cell = -1;  // the cell; for a face quantity, the face's owner
    Label face = -1;  // the face, or -1 for a cell quantity
    Vec3 location = Vec3::Zero();  // cell centre, or face centre for a face quantity
    Scalar value = 0;              // the measured quantity
};

struct MeshCheckOptions {
    Scalar opennessTolerance = 1e-6;
    Scalar nonOrthogonalityWarning = 70.0;  // degrees
    Scalar skewnessWarning = 4.0;
    std::size_t nWorst = 5;  // defects listed per check
};

struct MeshCheckReport {
    MeshCheckOptions options;
    Label nPoints = 0;
    Label nFaces = 0;
    Label nInternalFaces = 0;
    Label nCells = 0;

    Label nFacesOutOfOrder = 0;
    std::vector<MeshDefect> facesOutOfOrder;  // value: the neighbour

    Label nZeroAreaFaces = 0;
    std::vector<MeshDefect> zeroAreaFaces;  // value: |S_f|
    Scalar minFaceArea = 0;
    Scalar maxFaceArea = 0;

    Scalar maxOpenness = 0;
    Label nOpenCells = 0;
    std::vector<MeshDefect> openCells;  // the most open cells; value: openness

    Scalar minVolume = 0;
    Scalar maxVolume = 0;
    Scalar totalVolume = 0;
    Label nNonPositiveVolumes = 0;
    std::vector<MeshDefect> smallestVolumes;  // value: volume

    Label nWrongOrientation = 0;
    std::vector<MeshDefect> wrongOrientation;  // value: cosine of the angle of d and S_f

    Scalar maxNonOrthogonality = 0;      // degrees
    Scalar averageNonOrthogonality = 0;  // degrees: acos of the mean cosine (checkMesh's)
    Label nSevereNonOrthogonal = 0;
    std::vector<MeshDefect> worstNonOrthogonal;  // value: degrees

    Scalar maxSkewness = 0;
    Label nHighlySkew = 0;
    std::vector<MeshDefect> worstSkewness;  // value: skewness

    // No errors (face order, zero areas, open cells, non-positive volumes, orientation).
    bool ok() const;
    // Severe non-orthogonality or high skewness.
    bool hasWarnings() const;
    // A checkMesh-like text report, one check per line, worst cells under a failed check.
    std::string summary() const;
    // Only the failed checks with their worst cells (empty when ok()).
    std::string errors() const;
};

MeshCheckReport checkMesh(const PolyMesh& mesh, const MeshCheckOptions& options = {});

// Throws std::runtime_error naming `what` and every failed check with its worst cells
// (index, location, value) when checkMesh(mesh) finds an error.
void requireValidMesh(const PolyMesh& mesh, const std::string& what = "mesh");

}  // namespace keelson
