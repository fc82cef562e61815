#include "solver/geometry/PointMerging.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace keelson {

namespace {

bool lexicographicLess(const Vec3& a, const Vec3& b)
{
    if (a.x() != b.x()) {
        return a.x() < b.x();
    }
    if (a.y() != b.y()) {
        return a.y() < b.y();
    }
    return a.z() < b.z();
}

struct CellHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& c) const
    {
        // Large primes of Teschner et al. (2003), spatial hashing for deformable objects.
        return static_cast<std::size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
    }
};

}  // namespace

LabelList mergeCoincidentPoints(const VectorList& points, const std::vector<std::uint8_t>& use,
                                Scalar tolerance, Label& nMerged)
{
    LabelList order;
    order.reserve(points.size());
    for (std::size_t p = 0; p < points.size(); ++p) {
        if (use[p] != 0) {
            order.push_back(static_cast<Label>(p));
        }
    }
    std::sort(order.begin(), order.end(), [&](Label a, Label b) {
        if (points[a] == points[b]) {
            return a < b;
        }
        return lexicographicLess(points[a], points[b]);
    });

    LabelList representative(points.size(), -1);
    nMerged = 0;
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i + 1;
        while (j < order.size() && points[order[j]] == points[order[i]]) {
            ++j;
        }
        // order[i] is the smallest index of this run (ties sort by index).
        for (std::size_t k = i; k < j; ++k) {
            representative[order[k]] = order[i];
        }
        nMerged += static_cast<Label>(j - i - 1);
        i = j;
    }

    if (tolerance <= 0.0) {
        return representative;
    }

    // Second pass on the distinct points, in input order, through a uniform grid.
    using Cell = std::array<std::int64_t, 3>;
    std::unordered_map<Cell, LabelList, CellHash> grid;
    const Scalar tolerance2 = tolerance * tolerance;
    const auto cellOf = [&](const Vec3& p) {
        return Cell{static_cast<std::int64_t>(std::floor(p.x() / tolerance)),
                    static_cast<std::int64_t>(std::floor(p.y() / tolerance)),
                    static_cast<std::int64_t>(std::floor(p.z() / tolerance))};
    };
    LabelList clusterOf(points.size(), -1);
    for (std::size_t p = 0; p < points.size(); ++p) {
        if (representative[p] != static_cast<Label>(p)) {
            continue;
        }
        const Cell cell = cellOf(points[p]);
        Label found = -1;
        for (std::int64_t dx = -1; dx <= 1 && found < 0; ++dx) {
            for (std::int64_t dy = -1; dy <= 1 && found < 0; ++dy) {
                for (std::int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
                    const auto it = grid.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
                    if (it == grid.end()) {
                        continue;
                    }
                    for (const Label q : it->second) {
                        if ((points[q] - points[p]).squaredNorm() <= tolerance2) {
                            found = q;
                            break;
                        }
                    }
                }
            }
        }
        if (found >= 0) {
            clusterOf[p] = found;
            ++nMerged;
        } else {
            clusterOf[p] = static_cast<Label>(p);
            grid[cell].push_back(static_cast<Label>(p));
        }
    }
    for (std::size_t p = 0; p < points.size(); ++p) {
        if (representative[p] >= 0) {
            representative[p] = clusterOf[representative[p]];
        }
    }
    return representative;
}

}  // namespace keelson
