#include "solver/geometry/PointMerging.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace keelson {

namespace {

// A hash of the bit patterns, equal for equal points (−0 is folded onto +0, the one pair
// of equal doubles with different bits; finite coordinates only).
std::uint64_t bitHash(const Vec3& p)
{
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (int k = 0; k < 3; ++k) {
        const double value = p[k] == 0.0 ? 0.0 : p[k];
        std::uint64_t bits = 0;
        std::memcpy(&bits, &value, sizeof(bits));
        // splitmix64 finaliser on the running hash (Steele, Lea and Flood 2014).
        h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
        h ^= h >> 30;
        h *= 0xbf58476d1ce4e5b9ULL;
        h ^= h >> 27;
        h *= 0x94d049bb133111ebULL;
        h ^= h >> 31;
    }
    return h;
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
    // Sort (hash of the coordinates' bits, index) pairs, then resolve equal points within
    // runs of equal hashes: contiguous integer sorting instead of comparing scattered
    // points, which matters for the 3 million corners of a million-facet STL.
    struct Keyed {
        std::uint64_t hash;
        Label index;
    };
    std::vector<Keyed> keyed;
    keyed.reserve(points.size());
    for (std::size_t p = 0; p < points.size(); ++p) {
        if (use[p] != 0) {
            keyed.push_back({bitHash(points[p]), static_cast<Label>(p)});
        }
    }
    std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
        return a.hash < b.hash || (a.hash == b.hash && a.index < b.index);
    });

    LabelList representative(points.size(), -1);
    nMerged = 0;
    for (std::size_t i = 0; i < keyed.size();) {
        std::size_t j = i + 1;
        while (j < keyed.size() && keyed[j].hash == keyed[i].hash) {
            ++j;
        }
        // Runs are as long as the number of facets around a point (about six); within one,
        // the first equal point (the smallest index, as runs are sorted by index) represents.
        for (std::size_t k = i; k < j; ++k) {
            const Label p = keyed[k].index;
            representative[p] = p;
            for (std::size_t m = i; m < k; ++m) {
                const Label q = keyed[m].index;
                if (representative[q] == q && points[q] == points[p]) {
                    representative[p] = q;
                    ++nMerged;
                    break;
                }
            }
        }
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
