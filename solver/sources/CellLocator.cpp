#include "solver/sources/CellLocator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/mesh/PolyMesh.h"

namespace keelson {

namespace {

constexpr Scalar relativeTolerance = 1e-9;
constexpr Scalar infinity = std::numeric_limits<Scalar>::infinity();

// num / den, or +-infinity where the quotient would exceed 1e300 (den zero or denormal):
// segment parameters that large mean "never" and must not raise an overflow trap.
Scalar safeRatio(Scalar num, Scalar den)
{
    if (std::abs(num) / 1e300 >= std::abs(den)) {
        return (num >= 0) == (den >= 0) ? infinity : -infinity;
    }
    return num / den;
}

bool lexicographicallyPositive(const Vec3& v)
{
    if (v.x() != 0) return v.x() > 0;
    if (v.y() != 0) return v.y() > 0;
    return v.z() > 0;
}

}  // namespace

bool BoundingBox::intersects(const BoundingBox& other) const
{
    return (min.array() <= other.max.array()).all() && (other.min.array() <= max.array()).all();
}

bool BoundingBox::contains(const Vec3& point) const
{
    return (min.array() <= point.array()).all() && (point.array() <= max.array()).all();
}

CellLocator::CellLocator(const PolyMesh& mesh, const BoundingBox& region) : region_(region)
{
    const auto& cellFaces = mesh.cellFaces();
    const auto& faces = mesh.faces();
    const VectorList& points = mesh.points();
    faceStart_.push_back(0);
    for (Label c = 0; c < mesh.nCells(); ++c) {
        BoundingBox box;
        box.min = Vec3::Constant(std::numeric_limits<Scalar>::max());
        box.max = Vec3::Constant(std::numeric_limits<Scalar>::lowest());
        for (Label f : cellFaces[c]) {
            for (Label p : faces[f]) {
                box.min = box.min.cwiseMin(points[p]);
                box.max = box.max.cwiseMax(points[p]);
            }
        }
        if (cellFaces[c].empty() || !box.intersects(region)) continue;
        const Scalar size = (box.max - box.min).norm();
        if (!(size > 0)) continue;  // a collapsed cell holds no volume
        cells_.push_back(c);
        cellBoxes_.push_back(box);
        cellSizes_.push_back(size);
        for (Label f : cellFaces[c]) {
            const Scalar magArea = mesh.faceAreaMagnitudes()[f];
            if (!(magArea > 0)) continue;  // a degenerate face bounds nothing
            // Negating the owner's normal exactly gives the neighbour the same plane.
            const Vec3 normal = mesh.faceAreas()[f] / magArea;
            faceCentres_.push_back(mesh.faceCentres()[f]);
            faceNormals_.push_back(mesh.owner()[f] == c ? normal : Vec3(-normal));
        }
        faceStart_.push_back(faceCentres_.size());
    }
    if (cells_.empty()) return;

    // About one cell per bin: bins of the mean cell-box extent, capped so that a region
    // much larger than its cells does not allocate an unbounded grid.
    Vec3 meanExtent = Vec3::Zero();
    for (const BoundingBox& box : cellBoxes_) meanExtent += box.max - box.min;
    meanExtent /= static_cast<Scalar>(cellBoxes_.size());
    const Vec3 extent = region_.max - region_.min;
    constexpr Scalar maxBinsPerDirection = 256;
    for (int d = 0; d < 3; ++d) {
        const Scalar wanted = meanExtent[d] > 0 ? std::ceil(extent[d] / meanExtent[d]) : 1.0;
        nBins_[d] = static_cast<int>(std::clamp(wanted, 1.0, maxBinsPerDirection));
        binSize_[d] = extent[d] > 0 ? extent[d] / nBins_[d] : 1.0;
    }
    bins_.assign(static_cast<std::size_t>(nBins_[0]) * nBins_[1] * nBins_[2], {});
    for (std::size_t i = 0; i < cells_.size(); ++i) {
        const std::array<int, 3> lo = binOf(cellBoxes_[i].min);
        const std::array<int, 3> hi = binOf(cellBoxes_[i].max);
        for (int k = lo[2]; k <= hi[2]; ++k) {
            for (int j = lo[1]; j <= hi[1]; ++j) {
                for (int l = lo[0]; l <= hi[0]; ++l) bins_[binIndex({l, j, k})].push_back(i);
            }
        }
    }
}

std::array<int, 3> CellLocator::binOf(const Vec3& point) const
{
    std::array<int, 3> bin{};
    for (int d = 0; d < 3; ++d) {
        const Scalar i = std::floor((point[d] - region_.min[d]) / binSize_[d]);
        bin[d] = static_cast<int>(std::clamp(i, 0.0, Scalar(nBins_[d] - 1)));
    }
    return bin;
}

Scalar CellLocator::largestFaceDistance(std::size_t i, const Vec3& point, Scalar bound) const
{
    Scalar largest = std::numeric_limits<Scalar>::lowest();
    for (std::size_t f = faceStart_[i]; f < faceStart_[i + 1]; ++f) {
        largest = std::max(largest, (point - faceCentres_[f]).dot(faceNormals_[f]));
        if (largest > bound) break;
    }
    return largest;
}

Label CellLocator::locate(const Vec3& point) const
{
    if (cells_.empty() || !region_.contains(point)) return -1;
    Label best = -1;
    Scalar bestDistance = infinity;
    for (std::size_t i : bins_[binIndex(binOf(point))]) {
        const BoundingBox& box = cellBoxes_[i];
        const Scalar slack = relativeTolerance * cellSizes_[i];
        if ((point.array() < box.min.array() - slack).any() ||
            (point.array() > box.max.array() + slack).any()) {
            continue;
        }
        // In units of the cell size, so that cells of different sizes compare fairly.
        const Scalar bound = std::min(bestDistance, relativeTolerance) * cellSizes_[i];
        const Scalar distance = largestFaceDistance(i, point, bound) / cellSizes_[i];
        if (distance < bestDistance && distance <= relativeTolerance) {
            bestDistance = distance;
            best = cells_[i];
            // Strictly inside a convex cell: no other cell of a valid mesh holds the point.
            if (distance < -relativeTolerance) break;
        }
    }
    return best;
}

void CellLocator::clipSegment(const Vec3& start, const Vec3& end,
                              std::vector<SegmentPiece>& pieces) const
{
    pieces.clear();
    if (cells_.empty()) return;
    const Vec3 direction = end - start;

    // Clip the segment to the region, then walk the bins from entry to exit.
    Scalar tEnter = 0;
    Scalar tExit = 1;
    for (int d = 0; d < 3; ++d) {
        if (direction[d] == 0) {
            if (start[d] < region_.min[d] || start[d] > region_.max[d]) return;
            continue;
        }
        Scalar a = safeRatio(region_.min[d] - start[d], direction[d]);
        Scalar b = safeRatio(region_.max[d] - start[d], direction[d]);
        if (a > b) std::swap(a, b);
        tEnter = std::max(tEnter, a);
        tExit = std::min(tExit, b);
    }
    if (tEnter > tExit) return;

    std::vector<std::size_t> candidates;
    std::array<int, 3> bin = binOf(start + tEnter * direction);
    std::array<int, 3> step{};
    Vec3 tNext;
    Vec3 tDelta;
    for (int d = 0; d < 3; ++d) {
        if (direction[d] == 0) {
            tNext[d] = infinity;
            tDelta[d] = infinity;
            continue;
        }
        step[d] = direction[d] > 0 ? 1 : -1;
        const Scalar boundary = region_.min[d] + (bin[d] + (step[d] > 0 ? 1 : 0)) * binSize_[d];
        tNext[d] = safeRatio(boundary - start[d], direction[d]);
        tDelta[d] = safeRatio(binSize_[d], std::abs(direction[d]));
    }
    while (true) {
        const auto& cellsInBin = bins_[binIndex(bin)];
        candidates.insert(candidates.end(), cellsInBin.begin(), cellsInBin.end());
        Eigen::Index axis = 0;
        const Scalar t = tNext.minCoeff(&axis);
        if (t > tExit) break;
        bin[axis] += step[axis];
        if (bin[axis] < 0 || bin[axis] >= nBins_[axis]) break;
        tNext[axis] += tDelta[axis];
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

    // Each candidate cell keeps the t-interval on the inner side of all its face planes.
    for (std::size_t i : candidates) {
        Scalar t0 = 0;
        Scalar t1 = 1;
        for (std::size_t f = faceStart_[i]; f < faceStart_[i + 1] && t0 < t1; ++f) {
            const Scalar height = (start - faceCentres_[f]).dot(faceNormals_[f]);
            const Scalar rate = direction.dot(faceNormals_[f]);
            if (rate == 0) {
                // Parallel to the plane: outside it, or exactly on it, where of the two cells
                // sharing the plane only the one whose normal is lexicographically negative
                // takes the segment, so that it is counted once.
                if (height > 0 || (height == 0 && lexicographicallyPositive(faceNormals_[f]))) {
                    t1 = t0;
                }
                continue;
            }
            const Scalar crossing = safeRatio(-height, rate);
            if (rate > 0) {
                t1 = std::min(t1, crossing);
            } else {
                t0 = std::max(t0, crossing);
            }
        }
        if (t1 > t0) pieces.push_back({cells_[i], t0, t1});
    }
    std::sort(pieces.begin(), pieces.end(),
              [](const SegmentPiece& a, const SegmentPiece& b) { return a.t0 < b.t0; });
}

}  // namespace keelson
