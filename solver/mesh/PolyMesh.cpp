#include "solver/mesh/PolyMesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

// cross() is declared by Eigen/Core but defined in Eigen/Geometry.
#include <Eigen/Geometry>

#include "solver/mesh/CellFaceGather.h"

namespace keelson {

const char* toString(PatchType type)
{
    switch (type) {
        case PatchType::Wall:
            return "wall";
        case PatchType::Patch:
            return "patch";
        case PatchType::Symmetry:
            return "symmetry";
        case PatchType::Empty:
            return "empty";
        case PatchType::Wedge:
            return "wedge";
    }
    return "patch";
}

std::optional<PatchType> patchTypeFromString(const std::string& name)
{
    if (name == "wall") return PatchType::Wall;
    if (name == "patch") return PatchType::Patch;
    if (name == "symmetry" || name == "symmetryPlane") return PatchType::Symmetry;
    if (name == "empty") return PatchType::Empty;
    if (name == "wedge") return PatchType::Wedge;
    return std::nullopt;
}

void polygonGeometry(const VectorList& points, PolyMesh::FaceRef face, Vec3& centre,
                     Vec3& areaVector, Scalar* warp)
{
    const std::size_t n = face.size();
    if (n == 3) {
        const Vec3& a = points[face[0]];
        const Vec3& b = points[face[1]];
        const Vec3& c = points[face[2]];
        centre = (a + b + c) / 3.0;
        areaVector = 0.5 * (b - a).cross(c - a);
        if (warp) *warp = 0;
        return;
    }
    Vec3 estimate = Vec3::Zero();
    for (Label p : face) estimate += points[p];
    estimate /= static_cast<Scalar>(n);

    // The triangles (a, b, estimate): area vectors A_i, centroids c_i, taken relative to
    // the estimate (distances of the face's size, wherever the face lies). The first pass
    // gives the face normal; the second weights the centroids by the areas projected on
    // it, so that a warped face gets a centre on its mean plane. The areas of a face of up
    // to kKeptTriangles points are kept on the stack for the second pass (a list on the
    // heap cost an allocation per face); larger faces work them out again. The next point
    // without `% n`, an integer division a triangle.
    constexpr std::size_t kKeptTriangles = 8;
    Vec3 kept[kKeptTriangles];
    const bool keep = n <= kKeptTriangles;
    const auto next = [n](std::size_t i) { return i + 1 < n ? i + 1 : 0; };
    const auto triangleArea = [&](std::size_t i) {
        const Vec3& a = points[face[i]];
        const Vec3& b = points[face[next(i)]];
        return Vec3(0.5 * (b - a).cross(estimate - a));
    };
    const auto relativeCentroid = [&](std::size_t i) {
        return Vec3((points[face[i]] + points[face[next(i)]] - 2.0 * estimate) / 3.0);
    };
    Vec3 sumArea = Vec3::Zero();
    Scalar sumMoment = 0;  // Σ (c_i − estimate)·A_i
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 area = triangleArea(i);
        if (keep) kept[i] = area;
        sumArea += area;
        sumMoment += relativeCentroid(i).dot(area);
    }
    const Scalar magSum = sumArea.norm();
    const Vec3 normal = magSum > 0 ? Vec3(sumArea / magSum) : Vec3::Zero();
    Vec3 sumWeightedCentroid = Vec3::Zero();
    Scalar sumWeight = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Scalar w = magSum > 0 ? (keep ? kept[i] : triangleArea(i)).dot(normal) : 1.0;
        sumWeightedCentroid += w * relativeCentroid(i);
        sumWeight += w;
    }
    const Vec3 offset =
        std::abs(sumWeight) > 0 ? Vec3(sumWeightedCentroid / sumWeight) : Vec3::Zero();
    centre = estimate + offset;
    areaVector = sumArea;
    // Σ (c_i − centre)·A_i = Σ (c_i − estimate)·A_i − (centre − estimate)·Σ A_i.
    if (warp) *warp = sumMoment - offset.dot(sumArea);
}

PolyMesh::PolyMesh(VectorList points, const std::vector<Face>& faces, LabelList owner,
                   LabelList neighbour, std::vector<Patch> patches)
    : PolyMesh(std::move(points), LabelRows::fromLists(faces), std::move(owner),
               std::move(neighbour), std::move(patches))
{
}

PolyMesh::PolyMesh(VectorList points, LabelRows faces, LabelList owner, LabelList neighbour,
                   std::vector<Patch> patches)
    : points_(std::move(points)),
      faces_(std::move(faces)),
      owner_(std::move(owner)),
      neighbour_(std::move(neighbour)),
      patches_(std::move(patches))
{
    nCells_ = 0;
    for (Label c : owner_) nCells_ = std::max(nCells_, c + 1);
    for (Label c : neighbour_) nCells_ = std::max(nCells_, c + 1);
    checkTopology();
    nFacesWithValues_ = nFaces();
    for (auto p = patches_.rbegin(); p != patches_.rend(); ++p) {
        if (p->size == 0) continue;
        if (p->type != PatchType::Empty || p->start + p->size != nFacesWithValues_) break;
        nFacesWithValues_ = p->start;
    }
    buildCellFaceAddressing();
    buildCellFaces();
    computeGeometry();
    computeSolutionDirections();
    computeReconstructionInverses();
}

void PolyMesh::buildCellFaceAddressing()
{
    LabelList& start = cellFaceAddressing_.start;
    LabelList& entries = cellFaceAddressing_.entries;
    std::vector<char> empty(faces_.size(), 0);
    for (const Patch& p : patches_) {
        if (p.type != PatchType::Empty) continue;
        std::fill(empty.begin() + p.start, empty.begin() + p.start + p.size, 1);
    }
    start.assign(static_cast<std::size_t>(nCells_) + 1, 0);
    for (Label f = 0; f < nFaces(); ++f) {
        if (!empty[f]) ++start[owner_[f] + 1];
    }
    for (Label f = 0; f < nInternalFaces(); ++f) ++start[neighbour_[f] + 1];
    for (Label c = 0; c < nCells_; ++c) start[c + 1] += start[c];
    entries.resize(start[nCells_]);
    // Visiting the faces in ascending order fills every row in ascending order.
    LabelList next(start.begin(), start.end() - 1);
    for (Label f = 0; f < nFaces(); ++f) {
        if (empty[f]) continue;
        entries[next[owner_[f]]++] = f;
        if (f < nInternalFaces()) entries[next[neighbour_[f]]++] = ~f;
    }
}

void PolyMesh::checkTopology() const
{
    auto fail = [](const std::string& what) { throw std::invalid_argument("mesh: " + what); };
    const LabelList& start = faces_.start;
    if (!start.empty() &&
        (start.front() != 0 || start.back() != static_cast<Label>(faces_.entries.size()))) {
        fail("the face rows do not cover their point list");
    }
    for (std::size_t f = 1; f < start.size(); ++f) {
        if (start[f] < start[f - 1]) {
            fail("face " + std::to_string(f - 1) + " ends before it starts");
        }
    }
    const auto nF = static_cast<std::size_t>(faces_.size());
    if (owner_.size() != nF) {
        std::ostringstream s;
        s << "owner has " << owner_.size() << " entries but there are " << nF << " faces";
        fail(s.str());
    }
    if (neighbour_.size() > nF) fail("more neighbours than faces");
    for (Label f = 0; f < faces_.size(); ++f) {
        if (faces_[f].size() < 3) {
            fail("face " + std::to_string(f) + " has fewer than 3 points");
        }
        for (Label p : faces_[f]) {
            if (p < 0 || p >= nPoints()) {
                fail("face " + std::to_string(f) + " refers to point " + std::to_string(p) +
                     " of " + std::to_string(nPoints()));
            }
        }
        if (owner_[f] < 0) fail("face " + std::to_string(f) + " has a negative owner");
    }
    for (std::size_t f = 0; f < neighbour_.size(); ++f) {
        if (neighbour_[f] < 0) fail("internal face " + std::to_string(f) + " has no neighbour");
        if (neighbour_[f] == owner_[f]) {
            fail("internal face " + std::to_string(f) + " has the same owner and neighbour");
        }
    }
    Label expectedStart = nInternalFaces();
    for (const Patch& patch : patches_) {
        if (patch.start != expectedStart || patch.size < 0) {
            fail("patch '" + patch.name + "' starts at face " + std::to_string(patch.start) +
                 " but the previous faces end at " + std::to_string(expectedStart));
        }
        expectedStart += patch.size;
    }
    if (expectedStart != nFaces()) {
        fail("the patches cover faces up to " + std::to_string(expectedStart) + " of " +
             std::to_string(nFaces()) + "; every boundary face must belong to a patch");
    }
}

FaceGeometry PolyMesh::faceGeometry(const VectorList& points) const
{
    const Label nF = nFaces();
    FaceGeometry g;
    g.centres.resize(nF);
    g.areas.resize(nF);
    g.warps.resize(nF);
    parallelForFaces(nInternalFaces(), nF, [&](Label f) {
        polygonGeometry(points, faces_[f], g.centres[f], g.areas[f], &g.warps[f]);
    });
    return g;
}

void PolyMesh::computeGeometry(FaceGeometry faces)
{
    // Every loop runs on all threads (the geometry is recomputed each step on moving
    // meshes). Each cell sums over its faces in the order of cellFaces(): the faces it
    // owns, then those it neighbours, each ascending, as a serial scatter over the faces
    // would, so the values are the same for any number of threads.
    const Label nF = nFaces();
    const auto given = static_cast<std::size_t>(nF);
    if (faces.centres.size() != given || faces.areas.size() != given ||
        faces.warps.size() != given) {
        faces = faceGeometry(points_);
    }
    faceCentres_ = std::move(faces.centres);
    faceAreas_ = std::move(faces.areas);
    const ScalarList warps = std::move(faces.warps);
    magFaceAreas_.resize(nF);
    parallelForFaces(nInternalFaces(), nF,
                     [&](Label f) { magFaceAreas_[f] = faceAreas_[f].norm(); });
    const LabelRows& facesOfCell = cellFaces_;

    // Cell centre estimate: mean of face centres; then pyramid decomposition about it.
    VectorList estimate(nCells_);
    parallelFor(nCells_, [&](Label c) {
        Vec3 sum = Vec3::Zero();
        for (Label f : facesOfCell[c]) sum += faceCentres_[f];
        const auto n = static_cast<int>(facesOfCell[c].size());
        estimate[c] = n > 0 ? Vec3(sum / n) : sum;
    });

    // The pyramid of a face from an apex is the sum of the tetrahedra of its triangles
    // (those that movePoints() sweeps, so that swept volumes match volume changes on
    // warped faces too): 3 V = Σ_i (c_i − apex)·A_i = w_f + (C_f − apex)·A_f, with the
    // triangles' centroids c_i and area vectors A_i, the face centre C_f, area vector A_f
    // = Σ_i A_i and w_f = Σ_i (c_i − C_f)·A_i (zero on a plane face) from polygonGeometry,
    // so a cell needs no triangle of its own.
    auto pyramidVolume = [&](Label f, const Vec3& apex) {
        return (warps[f] + faceAreas_[f].dot(faceCentres_[f] - apex)) / 3.0;
    };
    cellVolumes_.resize(nCells_);
    cellCentres_.resize(nCells_);
    parallelFor(nCells_, [&](Label c) {
        Scalar volume = 0;
        Vec3 weightedCentre = Vec3::Zero();
        for (Label f : facesOfCell[c]) {
            const Scalar sign = owner_[f] == c ? 1.0 : -1.0;
            const Scalar v = sign * pyramidVolume(f, estimate[c]);
            volume += v;
            weightedCentre += v * (0.75 * faceCentres_[f] + 0.25 * estimate[c]);
        }
        cellVolumes_[c] = volume;
        cellCentres_[c] = std::abs(volume) > 0 ? Vec3(weightedCentre / volume) : estimate[c];
    });

    // Kept: the two-phase step asks for it several times (continuity error, δ_N).
    totalVolume_ = std::accumulate(cellVolumes_.begin(), cellVolumes_.end(), 0.0);

    // Weights on the internal faces only; the rest on the faces that hold values (the
    // empty patches that end the face list take no part in the discretisation).
    weights_.resize(nInternalFaces());
    deltaCoeffs_.resize(nFacesWithValues_);
    correctionVectors_.resize(nFacesWithValues_);
    parallelForFaces(nInternalFaces(), nFacesWithValues_, [&](Label f) {
        const Scalar magS = magFaceAreas_[f];
        const Vec3 n = magS > 0 ? Vec3(faceAreas_[f] / magS) : Vec3::Zero();
        const Vec3& cP = cellCentres_[owner_[f]];
        Vec3 d;
        if (f < nInternalFaces()) {
            const Vec3& cN = cellCentres_[neighbour_[f]];
            const Scalar dP = n.dot(faceCentres_[f] - cP);
            const Scalar dN = n.dot(cN - faceCentres_[f]);
            weights_[f] = (dP + dN) != 0 ? dN / (dP + dN) : 0.5;
            d = cN - cP;
        } else {
            d = faceCentres_[f] - cP;
        }
        // Over-relaxed decomposition: S = |S| (d / (d·n)) + |S| k. The floor on d·n
        // keeps badly non-orthogonal faces (beyond ~87°) from producing huge coefficients.
        const Scalar dn = std::max(n.dot(d), 0.05 * d.norm());
        deltaCoeffs_[f] = dn > 0 ? 1.0 / dn : 0.0;
        correctionVectors_[f] = n - d * deltaCoeffs_[f];
    });
}

void PolyMesh::computeSolutionDirections()
{
    solutionDirections_ = Vec3::Ones();
    nSolvedDimensions_ = 3;
    Vec3 emptyNormal = Vec3::Zero();
    for (const Patch& patch : patches_) {
        if (patch.type != PatchType::Empty) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            emptyNormal += faceAreas_[f].cwiseAbs();
        }
    }
    if (emptyNormal.squaredNorm() > 0) {
        Eigen::Index direction = 0;
        emptyNormal.maxCoeff(&direction);
        solutionDirections_[direction] = 0.0;
        nSolvedDimensions_ = 2;
    }
}

void PolyMesh::computeReconstructionInverses()
{
    // In 2D the face projections span only the solved plane; the unit diagonal in the
    // empty direction makes the tensor invertible (and reconstruct zeroes that component).
    const Vec3 emptyDirections = Vec3::Ones() - solutionDirections_;
    reconstructionInverses_.resize(static_cast<std::size_t>(nCells_));
    parallelFor(nCells_, [&](Label c) {
        Tensor3 t = Tensor3::Zero();
        // Both sides of a face add the same term (S Sᵀ is even in the sign of S).
        auto add = [&](Label f) {
            if (magFaceAreas_[f] > 0)
                t += faceAreas_[f] * faceAreas_[f].transpose() / magFaceAreas_[f];
        };
        forEachCellFace(cellFaceAddressing_, c, add, add);
        for (int k = 0; k < 3; ++k) t(k, k) += emptyDirections[k];
        // A cell whose faces span fewer directions than the mesh solves (a row of cells
        // between empty patches on two sides) has no inverse: it reconstructs zero
        // instead of dividing by a zero determinant.
        const Scalar scale = t.trace();
        const bool invertible =
            scale > 0 && std::abs(t.determinant()) > 1e-12 * scale * scale * scale;
        reconstructionInverses_[c] = invertible ? Tensor3(t.inverse()) : Tensor3::Zero();
    });
}

Label PolyMesh::findPatch(const std::string& name) const
{
    for (std::size_t i = 0; i < patches_.size(); ++i) {
        if (patches_[i].name == name) return static_cast<Label>(i);
    }
    return -1;
}

Label PolyMesh::whichPatch(Label face) const
{
    for (std::size_t i = 0; i < patches_.size(); ++i) {
        if (face >= patches_[i].start && face < patches_[i].start + patches_[i].size) {
            return static_cast<Label>(i);
        }
    }
    return -1;
}

void PolyMesh::buildCellFaces()
{
    LabelList& start = cellFaces_.start;
    start.assign(static_cast<std::size_t>(nCells_) + 1, 0);
    for (Label f = 0; f < nFaces(); ++f) ++start[owner_[f] + 1];
    for (Label f = 0; f < nInternalFaces(); ++f) ++start[neighbour_[f] + 1];
    for (Label c = 0; c < nCells_; ++c) start[c + 1] += start[c];
    cellFaces_.entries.resize(start[nCells_]);
    LabelList next(start.begin(), start.end() - 1);
    for (Label f = 0; f < nFaces(); ++f) cellFaces_.entries[next[owner_[f]]++] = f;
    for (Label f = 0; f < nInternalFaces(); ++f) cellFaces_.entries[next[neighbour_[f]]++] = f;
}

const LabelRows& PolyMesh::pointCells() const
{
    if (pointCells_.empty() && nPoints() > 0) {
        // Two passes over the cells, each finding a cell's points once: the first counts
        // the cells of each point, the second fills them in, ascending as the cells are.
        LabelList cellPoints;
        const auto forEachCellPoint = [&](auto&& visit) {
            for (Label c = 0; c < nCells_; ++c) {
                cellPoints.clear();
                for (Label f : cellFaces_[c]) {
                    cellPoints.insert(cellPoints.end(), faces_[f].begin(), faces_[f].end());
                }
                std::sort(cellPoints.begin(), cellPoints.end());
                cellPoints.erase(std::unique(cellPoints.begin(), cellPoints.end()),
                                 cellPoints.end());
                for (Label p : cellPoints) visit(p, c);
            }
        };
        LabelList& start = pointCells_.start;
        start.assign(static_cast<std::size_t>(nPoints()) + 1, 0);
        forEachCellPoint([&](Label p, Label) { ++start[p + 1]; });
        for (Label p = 0; p < nPoints(); ++p) start[p + 1] += start[p];
        pointCells_.entries.resize(start[nPoints()]);
        LabelList next(start.begin(), start.end() - 1);
        forEachCellPoint([&](Label p, Label c) { pointCells_.entries[next[p]++] = c; });
    }
    return pointCells_;
}

namespace {

// (1/3)∫ x·n dA over the bilinear patch from edge (p0, p1) at the old time to (q0, q1)
// at the new time, with n = (p1 − p0) × (motion): outward from the volume a face swept
// along its area vector when the edge runs the face's way round. With x(s, t) the patch,
// ∫∫ x·(x_s × x_t) ds dt over the unit square is, integrated symbolically,
// [p0·(p1 × (q0 + q1)) − (p0 + p1)·(q0 × q1)] / 4 (two cross products where the 2×2
// Gauss points that are exact for it took four evaluations of x, x_s and x_t).
Scalar bilinearPatchFlux(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    return (p0.dot(p1.cross(q0 + q1)) - (p0 + p1).dot(q0.cross(q1))) / 12.0;
}

// (1/3)∫ x·n dA over a planar triangle with normal from the right-hand rule: the volume
// of the tetrahedron it spans with the origin, a·(b × c) / 6.
Scalar tetrahedronFromOrigin(const Vec3& a, const Vec3& b, const Vec3& c)
{
    return a.dot(b.cross(c)) / 6.0;
}

}  // namespace

ScalarList PolyMesh::movePoints(const VectorList& newPoints, FaceGeometry newFaces)
{
    if (newPoints.size() != points_.size()) {
        throw std::invalid_argument("mesh: movePoints got " + std::to_string(newPoints.size()) +
                                    " points for a mesh of " + std::to_string(points_.size()));
    }
    // The swept volume of each face is the volume enclosed by the face at the new time,
    // the face at the old time (reversed) and the bilinear surfaces its edges sweep,
    // triangulated exactly as the cell volumes are, so that the swept volumes of a
    // cell's faces add up to its change of volume (space conservation to round-off).
    // The flux of x/3 through that closed surface is its volume wherever the origin lies;
    // it is put at the face's old point average, so that the products are of distances
    // of the order of the face's size however far the mesh lies from the origin, and the
    // old face's triangles, which all touch that point, add nothing.
    ScalarList swept(faces_.size(), 0.0);
    parallelForFaces(nInternalFaces(), nFaces(), [&](Label f) {
        const FaceRef face = faces_[f];
        const std::size_t n = face.size();
        Vec3 origin = Vec3::Zero();
        for (Label p : face) origin += points_[p];
        origin /= static_cast<Scalar>(n);
        const auto oldPoint = [&](std::size_t i) { return Vec3(points_[face[i]] - origin); };
        const auto newPoint = [&](std::size_t i) { return Vec3(newPoints[face[i]] - origin); };
        Scalar v = 0;
        if (n == 3) {
            v += tetrahedronFromOrigin(newPoint(0), newPoint(1), newPoint(2)) -
                 tetrahedronFromOrigin(oldPoint(0), oldPoint(1), oldPoint(2));
            for (std::size_t i = 0; i < 3; ++i) {
                const std::size_t j = i + 1 < 3 ? i + 1 : 0;
                v += bilinearPatchFlux(oldPoint(i), oldPoint(j), newPoint(i), newPoint(j));
            }
        } else {
            Vec3 newCentre = Vec3::Zero();
            for (Label p : face) newCentre += newPoints[p];
            newCentre = newCentre / static_cast<Scalar>(n) - origin;
            Vec3 a0 = oldPoint(n - 1), a1 = newPoint(n - 1);
            for (std::size_t i = 0; i < n; ++i) {
                const Vec3 b0 = oldPoint(i), b1 = newPoint(i);
                v += tetrahedronFromOrigin(a1, b1, newCentre) + bilinearPatchFlux(a0, b0, a1, b1);
                a0 = b0;
                a1 = b1;
            }
        }
        swept[f] = v;
    });
    points_ = newPoints;
    computeGeometry(std::move(newFaces));
    computeReconstructionInverses();
    return swept;
}

}  // namespace keelson
