#pragma once
// The quality watch of the mesh motion: every cell of a proposed set of points is checked
// before the points are handed out, so that a run stops with its last good mesh instead of
// going on with an inverted one.
//
// Each cell is split into tetrahedra, one per triangle of each face (the face's own
// triangle, or a fan about its point average, as PolyMesh splits it) with the apex at the
// cell's centre estimate (the mean of its face centres). The cell is acceptable when
//  - every tetrahedron has a positive volume (seen from the cell, a face triangle that
//    has turned over means the cell is folding), and
//  - its volume (the sum of its tetrahedra, PolyMesh's cell volume) is at least
//    minVolumeRatio times its reference volume.
// The report also gives the largest non-orthogonality of the internal faces (the angle
// between the line joining the two cell centre estimates and the face's area vector) for
// the caller to log.

#include <stdexcept>
#include <string>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

struct MeshMotionQuality {
    Scalar minVolumeRatio = 1;  // min over cells of V / V_ref
    Label minVolumeRatioCell = -1;
    Vec3 minVolumeRatioLocation = Vec3::Zero();  // the cell's reference centre [m]

    // Min over tetrahedra of V_tet / V_ref of their cell (negative: a folded cell).
    Scalar minTetVolumeFraction = 1;
    Label minTetVolumeCell = -1;
    Vec3 minTetVolumeLocation = Vec3::Zero();

    Scalar maxNonOrthogonality = 0;  // degrees
    Label maxNonOrthogonalityFace = -1;

    // One line for a log, e.g. "min volume ratio 0.83 (cell 12), max non-orthogonality 21.4 deg".
    std::string summary() const;
};

// Raised when a motion would leave a cell below the limits; the points were not used.
class MeshMotionQualityError : public std::runtime_error {
public:
    MeshMotionQualityError(const std::string& message, Label cell, const Vec3& location,
                           std::string measure, Scalar value, Scalar limit);
    Label cell() const { return cell_; }
    const Vec3& location() const { return location_; }
    const std::string& measure() const { return measure_; }  // "volume ratio" or "tetrahedron"
    Scalar value() const { return value_; }
    Scalar limit() const { return limit_; }

private:
    Label cell_;
    Vec3 location_;
    std::string measure_;
    Scalar value_;
    Scalar limit_;
};

// The quality of `mesh` (its topology) with its points replaced by `points`, measured
// against the cell volumes `referenceVolumes`. Cells are located by their centres in the
// reference mesh, `referenceCentres` (a folding cell's own centre says little). With
// `faceGeometry`, also mesh.faceGeometry(points), which it works out on the way.
MeshMotionQuality assessMotionQuality(const PolyMesh& mesh, const VectorList& points,
                                      const ScalarList& referenceVolumes,
                                      const VectorList& referenceCentres,
                                      FaceGeometry* faceGeometry = nullptr);

// Throws MeshMotionQualityError for the worst cell if a tetrahedron is not positive or the
// volume ratio is below minVolumeRatio; `what` opens the message (e.g. the body's pose).
void requireAcceptableQuality(const MeshMotionQuality& quality, Scalar minVolumeRatio,
                              const std::string& what);

}  // namespace keelson
