#pragma once
// A polyhedral, face-based finite-volume mesh ordered like OpenFOAM's polyMesh:
// faces are point loops; internal faces come first (each with owner < neighbour, sorted
// by owner then neighbour: upper-triangular order), then the boundary faces patch by
// patch. A face's area vector points out of its owner cell.
//
// Geometry (face centres and area vectors, cell centres and volumes, interpolation
// weights, delta coefficients) is computed on construction and after movePoints().

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "solver/core/Types.h"
#include "solver/mesh/LabelRows.h"

namespace keelson {

enum class PatchType {
    Wall,      // a solid surface (wall functions, forces)
    Patch,     // a generic inlet/outlet/open boundary
    Symmetry,  // a symmetry plane
    Empty,     // the front and back of a one-cell-thick 2D mesh
    Wedge      // a side of a wedge for axisymmetric cases
};

const char* toString(PatchType type);
std::optional<PatchType> patchTypeFromString(const std::string& name);

// The centres, area vectors and warps (polygonGeometry) of every face of a mesh for some
// positions of its points: what a mesh motion's quality check works out for the points it
// proposes, handed on to movePoints() so that the mesh need not work it out again.
struct FaceGeometry {
    VectorList centres;
    VectorList areas;
    ScalarList warps;
};

// The faces of every cell in compressed rows (cell c's entries are start[c] ... start[c+1]),
// ascending, without the faces of empty patches. An entry is f where the cell owns face f
// and ~f (= -f - 1) where it is the face's neighbour. Ascending is the order in which a loop
// over the faces (internal, then patch by patch) reaches a cell, so a sum gathered cell by
// cell over these entries adds its terms in the order of the face loop that scatters them:
// the same result to the last bit, and cells can be gathered in parallel.
struct CellFaceAddressing {
    LabelList start;    // nCells + 1 offsets
    LabelList entries;  // f (owner side) or ~f (neighbour side)
};

struct Patch {
    std::string name;
    PatchType type = PatchType::Patch;
    Label start = 0;  // index of the patch's first face
    Label size = 0;   // number of faces
};

class PolyMesh {
public:
    // A face's point loop as meshes are built; the mesh keeps its faces as compressed
    // rows (faces()), each read as a FaceRef.
    using Face = std::vector<Label>;
    using FaceRef = std::span<const Label>;

    PolyMesh() = default;
    // Takes ownership of the topology and computes the geometry. The topology is
    // checked for consistency (sizes, index ranges, patch ranges); an inconsistent
    // input throws std::invalid_argument with the reason.
    PolyMesh(VectorList points, const std::vector<Face>& faces, LabelList owner,
             LabelList neighbour, std::vector<Patch> patches);
    // The same from faces as compressed rows (another mesh's faces(), say).
    PolyMesh(VectorList points, LabelRows faces, LabelList owner, LabelList neighbour,
             std::vector<Patch> patches);

    // Topology
    Label nPoints() const { return static_cast<Label>(points_.size()); }
    Label nFaces() const { return faces_.size(); }
    Label nInternalFaces() const { return static_cast<Label>(neighbour_.size()); }
    // The faces that lists of face values hold: the internal faces and the boundary faces
    // before the empty patches that end the face list (on a 2D mesh from blockMesh, its
    // defaultFaces, half of all faces). Empty patches take no part in the discretisation,
    // so face fluxes, boundary values and matrix coefficients keep nothing for them; an
    // empty patch between others keeps its values (mirrored cells, zero fluxes).
    Label nFacesWithValues() const { return nFacesWithValues_; }
    Label nBoundaryFacesWithValues() const { return nFacesWithValues_ - nInternalFaces(); }
    // True when the patch's faces are beyond nFacesWithValues() (lists hold none of them).
    bool holdsNoValues(const Patch& patch) const { return patch.start >= nFacesWithValues_; }
    Label nCells() const { return nCells_; }
    const VectorList& points() const { return points_; }
    const LabelRows& faces() const { return faces_; }
    // The faces as one list each, for building another mesh from this one.
    std::vector<Face> faceLists() const { return faces_.toLists(); }
    const LabelList& owner() const { return owner_; }
    const LabelList& neighbour() const { return neighbour_; }
    const std::vector<Patch>& patches() const { return patches_; }
    // Index of the patch with this name, or -1.
    Label findPatch(const std::string& name) const;
    // Index of the patch that holds boundary face `face`.
    Label whichPatch(Label face) const;

    // Faces of each cell, those it owns then those it neighbours, each ascending (built
    // with the topology).
    const LabelRows& cellFaces() const { return cellFaces_; }
    // Cells around each point, ascending (lazily built).
    const LabelRows& pointCells() const;
    // Faces of each cell for gathers (built with the topology, so safe to share between
    // threads).
    const CellFaceAddressing& cellFaceAddressing() const { return cellFaceAddressing_; }

    // Geometry
    const VectorList& faceCentres() const { return faceCentres_; }
    const VectorList& faceAreas() const { return faceAreas_; }  // area vectors S_f
    const ScalarList& faceAreaMagnitudes() const { return magFaceAreas_; }
    const VectorList& cellCentres() const { return cellCentres_; }
    const ScalarList& cellVolumes() const { return cellVolumes_; }
    // Linear interpolation weight of the owner on each internal face (w; 1-w for the
    // neighbour).
    const ScalarList& weights() const { return weights_; }
    // 1 / (d · n) for internal faces, d = C_N - C_P (orthogonal part of the Laplacian);
    // for boundary faces 1 / (d · n) with d from the owner centre to the face centre. On
    // the faces up to nFacesWithValues(), as are the correction vectors.
    const ScalarList& deltaCoeffs() const { return deltaCoeffs_; }
    // Non-orthogonal correction vectors k = n - d / (d · n) per face (zero on an
    // orthogonal mesh), used by the over-relaxed Laplacian correction.
    const VectorList& nonOrthCorrectionVectors() const { return correctionVectors_; }
    // Number of dimensions that are solved (3, or 2 with empty patches).
    int nSolvedDimensions() const { return nSolvedDimensions_; }
    // Unit vector with 1 in the solved directions, 0 in the empty direction.
    const Vec3& solutionDirections() const { return solutionDirections_; }
    // Per cell (Σ_f S_f S_fᵀ / |S_f| + the empty directions' unit diagonal)⁻¹ over its
    // faces but those of empty patches: the inverse that turns face fluxes into a cell
    // vector (reconstruct, FaceInterpolation.h). It depends on the geometry alone, so it
    // is formed with it instead of in each of a step's reconstructions.
    const std::vector<Tensor3>& reconstructionInverses() const { return reconstructionInverses_; }

    // Moves the points and recomputes the geometry. Returns the volume swept by each
    // face on the way (positive along the old area vector), from which mesh fluxes
    // that satisfy space conservation are formed (flux = swept volume / Δt).
    // `newFaces`, when it holds every face, is faceGeometry(newPoints), taken over as it is.
    ScalarList movePoints(const VectorList& newPoints, FaceGeometry newFaces = {});

    // The faces' geometry with the points at `points` (on all threads).
    FaceGeometry faceGeometry(const VectorList& points) const;

    // Total volume of the mesh [m³].
    Scalar totalVolume() const { return totalVolume_; }

private:
    void checkTopology() const;
    void buildCellFaceAddressing();
    void buildCellFaces();
    // From the faces' geometry when it is given (faceGeometry(points_)), else worked out.
    void computeGeometry(FaceGeometry faces = {});
    void computeSolutionDirections();
    void computeReconstructionInverses();

    VectorList points_;
    LabelRows faces_;
    LabelList owner_;
    LabelList neighbour_;
    std::vector<Patch> patches_;
    Label nCells_ = 0;
    Label nFacesWithValues_ = 0;

    VectorList faceCentres_;
    VectorList faceAreas_;
    ScalarList magFaceAreas_;
    VectorList cellCentres_;
    ScalarList cellVolumes_;
    Scalar totalVolume_ = 0;
    ScalarList weights_;
    ScalarList deltaCoeffs_;
    VectorList correctionVectors_;
    int nSolvedDimensions_ = 3;
    Vec3 solutionDirections_ = Vec3::Ones();
    std::vector<Tensor3> reconstructionInverses_;

    CellFaceAddressing cellFaceAddressing_;
    LabelRows cellFaces_;
    mutable LabelRows pointCells_;
};

// Area vector and centre of a polygon (triangle fan about the point average; the
// centre is the area-weighted centroid of the triangles). With `warp`, also
// Σ_i (c_i − centre)·A_i over the triangles' centroids c_i and area vectors A_i: zero on a
// plane face, it completes the pyramid volume of the face from an apex (PolyMesh.cpp).
void polygonGeometry(const VectorList& points, PolyMesh::FaceRef face, Vec3& centre,
                     Vec3& areaVector, Scalar* warp = nullptr);

}  // namespace keelson
