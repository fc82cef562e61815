#include "solver/geometry/ClosedFormBodies.h"

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace keelson {

namespace {

using Triangle = TriSurface::Triangle;

void requireCount(int value, int minimum, const char* what, const char* body)
{
    if (value < minimum) {
        std::ostringstream message;
        message << body << ": " << what << " = " << value << ", needs at least " << minimum;
        throw std::invalid_argument(message.str());
    }
}

void requirePositive(Scalar value, const char* what, const char* body)
{
    if (!(value > 0.0) || !std::isfinite(value)) {
        std::ostringstream message;
        message << body << ": " << what << " = " << value << ", must be positive";
        throw std::invalid_argument(message.str());
    }
}

// Two triangles of the quad a-b-c-d (counter-clockwise seen from outside), skipping
// a triangle that collapses where two corners are one point.
void addQuad(std::vector<Triangle>& triangles, Label a, Label b, Label c, Label d)
{
    const auto add = [&](Label p, Label q, Label r) {
        if (p != q && q != r && r != p) {
            triangles.push_back({p, q, r});
        }
    };
    add(a, b, c);
    add(a, c, d);
}

}  // namespace

TriSurface makeBox(const Vec3& min, const Vec3& max, int nx, int ny, int nz)
{
    requireCount(nx, 1, "nx", "makeBox");
    requireCount(ny, 1, "ny", "makeBox");
    requireCount(nz, 1, "nz", "makeBox");
    if (!(min.array() < max.array()).all()) {
        throw std::invalid_argument("makeBox: min must be below max in every coordinate");
    }
    const std::array<int, 3> n = {nx, ny, nz};
    VectorList points;
    std::map<std::array<int, 3>, Label> index;
    const auto point = [&](const std::array<int, 3>& lattice) {
        const auto [it, inserted] = index.try_emplace(lattice, static_cast<Label>(points.size()));
        if (inserted) {
            Vec3 p;
            for (int k = 0; k < 3; ++k) {
                p[k] = min[k] + (max[k] - min[k]) * lattice[k] / n[k];
            }
            points.push_back(p);
        }
        return it->second;
    };
    std::vector<Triangle> triangles;
    // Each face: fixed axis, its lattice value, and in-plane axes (u, v) with u × v along
    // the outward normal.
    struct Face {
        int fixed;
        bool upper;
        int u;
        int v;
    };
    const Face faces[6] = {{0, false, 2, 1}, {0, true, 1, 2},  {1, false, 0, 2},
                           {1, true, 2, 0},  {2, false, 1, 0}, {2, true, 0, 1}};
    for (const Face& f : faces) {
        for (int a = 0; a < n[f.u]; ++a) {
            for (int b = 0; b < n[f.v]; ++b) {
                const auto corner = [&](int da, int db) {
                    std::array<int, 3> lattice{};
                    lattice[f.fixed] = f.upper ? n[f.fixed] : 0;
                    lattice[f.u] = a + da;
                    lattice[f.v] = b + db;
                    return point(lattice);
                };
                addQuad(triangles, corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1));
            }
        }
    }
    return TriSurface(std::move(points), std::move(triangles), {}, {"box"});
}

TriSurface makeSphere(const Vec3& centre, Scalar radius, int nLatitude, int nLongitude)
{
    requireCount(nLatitude, 2, "nLatitude", "makeSphere");
    requireCount(nLongitude, 3, "nLongitude", "makeSphere");
    requirePositive(radius, "radius", "makeSphere");
    VectorList points;
    points.push_back(centre + Vec3(0.0, 0.0, radius));
    for (int j = 1; j < nLatitude; ++j) {
        const Scalar polar = std::numbers::pi * j / nLatitude;
        for (int i = 0; i < nLongitude; ++i) {
            const Scalar azimuth = 2.0 * std::numbers::pi * i / nLongitude;
            points.push_back(centre + radius * Vec3(std::sin(polar) * std::cos(azimuth),
                                                    std::sin(polar) * std::sin(azimuth),
                                                    std::cos(polar)));
        }
    }
    points.push_back(centre - Vec3(0.0, 0.0, radius));
    const Label north = 0;
    const auto south = static_cast<Label>(points.size() - 1);
    // Ring j (1 .. nLatitude-1), meridian i (periodic).
    const auto ring = [&](int j, int i) {
        return static_cast<Label>(1 + (j - 1) * nLongitude + (i % nLongitude));
    };
    std::vector<Triangle> triangles;
    triangles.reserve(static_cast<std::size_t>(2 * nLongitude * (nLatitude - 1)));
    // Order: first down the meridian (+polar), then east (+azimuth): outward normal.
    for (int i = 0; i < nLongitude; ++i) {
        triangles.push_back({north, ring(1, i), ring(1, i + 1)});
    }
    for (int j = 1; j < nLatitude - 1; ++j) {
        for (int i = 0; i < nLongitude; ++i) {
            addQuad(triangles, ring(j, i), ring(j + 1, i), ring(j + 1, i + 1), ring(j, i + 1));
        }
    }
    for (int i = 0; i < nLongitude; ++i) {
        triangles.push_back({ring(nLatitude - 1, i), south, ring(nLatitude - 1, i + 1)});
    }
    return TriSurface(std::move(points), std::move(triangles), {}, {"sphere"});
}

TriSurface makeCylinderAlongX(const Vec3& firstEndCentre, Scalar radius, Scalar length, int nAround,
                              int nAlong)
{
    requireCount(nAround, 3, "nAround", "makeCylinderAlongX");
    requireCount(nAlong, 1, "nAlong", "makeCylinderAlongX");
    requirePositive(radius, "radius", "makeCylinderAlongX");
    requirePositive(length, "length", "makeCylinderAlongX");
    VectorList points;
    for (int m = 0; m <= nAlong; ++m) {
        for (int k = 0; k < nAround; ++k) {
            const Scalar angle = 2.0 * std::numbers::pi * k / nAround;
            points.push_back(firstEndCentre + Vec3(length * m / nAlong, radius * std::cos(angle),
                                                   radius * std::sin(angle)));
        }
    }
    const auto firstCentre = static_cast<Label>(points.size());
    points.push_back(firstEndCentre);
    const auto secondCentre = static_cast<Label>(points.size());
    points.push_back(firstEndCentre + Vec3(length, 0.0, 0.0));
    const auto at = [&](int m, int k) { return static_cast<Label>(m * nAround + k % nAround); };
    std::vector<Triangle> triangles;
    // Around first, then along: (∂/∂angle) × (∂/∂x) points outward.
    for (int m = 0; m < nAlong; ++m) {
        for (int k = 0; k < nAround; ++k) {
            addQuad(triangles, at(m, k), at(m, k + 1), at(m + 1, k + 1), at(m + 1, k));
        }
    }
    for (int k = 0; k < nAround; ++k) {
        triangles.push_back({firstCentre, at(0, k + 1), at(0, k)});
        triangles.push_back({secondCentre, at(nAlong, k), at(nAlong, k + 1)});
    }
    return TriSurface(std::move(points), std::move(triangles), {}, {"cylinder"});
}

TriSurface makeWigleyHull(const WigleyHullParameters& h)
{
    requirePositive(h.length, "length", "makeWigleyHull");
    requirePositive(h.beam, "beam", "makeWigleyHull");
    requirePositive(h.draft, "draft", "makeWigleyHull");
    requireCount(h.nLength, 2, "nLength", "makeWigleyHull");
    requireCount(h.nDraft, 1, "nDraft", "makeWigleyHull");
    requireCount(h.nAbove, 1, "nAbove", "makeWigleyHull");
    if (!(h.depth > h.draft)) {
        throw std::invalid_argument("makeWigleyHull: the depth must exceed the draft");
    }
    const int nx = h.nLength;
    const int nz = h.nDraft + h.nAbove;
    const auto stationX = [&](int i) { return h.length * (static_cast<Scalar>(i) / nx - 0.5); };
    const auto rowZ = [&](int j) {
        return j <= h.nDraft ? h.draft * j / h.nDraft
                             : h.draft + (h.depth - h.draft) * (j - h.nDraft) / h.nAbove;
    };
    const auto halfBreadth = [&](int i, int j) {
        const Scalar xi = 2.0 * stationX(i) / h.length;
        const Scalar zeta = j <= h.nDraft ? (rowZ(j) - h.draft) / h.draft : 0.0;
        return 0.5 * h.beam * (1.0 - xi * xi) * (1.0 - zeta * zeta);
    };
    // The ends (i = 0, nx) and the keel (j = 0) lie on the centre plane: one point there.
    const auto onCentrePlane = [&](int i, int j) { return i == 0 || i == nx || j == 0; };

    VectorList points;
    std::vector<std::vector<Label>> port(nx + 1, std::vector<Label>(nz + 1));
    std::vector<std::vector<Label>> starboard(nx + 1, std::vector<Label>(nz + 1));
    for (int i = 0; i <= nx; ++i) {
        for (int j = 0; j <= nz; ++j) {
            const Scalar y = onCentrePlane(i, j) ? 0.0 : halfBreadth(i, j);
            port[i][j] = static_cast<Label>(points.size());
            points.emplace_back(stationX(i), y, rowZ(j));
            if (onCentrePlane(i, j)) {
                starboard[i][j] = port[i][j];
            } else if (!h.halfModel) {
                starboard[i][j] = static_cast<Label>(points.size());
                points.emplace_back(stationX(i), -y, rowZ(j));
            }
        }
    }
    std::vector<Triangle> triangles;
    // A triangle with all three corners on the centre plane (at the forward end of the
    // keel, where the quad's diagonal runs along the centre plane) encloses nothing and
    // would make the keel edge non-manifold: leave it out.
    const auto addSideQuad = [&](Label a, Label b, Label c, Label d) {
        std::vector<Triangle> quad;
        addQuad(quad, a, b, c, d);
        for (const Triangle& t : quad) {
            if (points[t[0]].y() != 0.0 || points[t[1]].y() != 0.0 || points[t[2]].y() != 0.0) {
                triangles.push_back(t);
            }
        }
    };
    for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < nz; ++j) {
            // Port: up (+z) first, then forward (+x): (∂/∂z) × (∂/∂x) = +y, outward.
            addSideQuad(port[i][j], port[i][j + 1], port[i + 1][j + 1], port[i + 1][j]);
            if (!h.halfModel) {
                addSideQuad(starboard[i][j], starboard[i + 1][j], starboard[i + 1][j + 1],
                            starboard[i][j + 1]);
            }
        }
    }
    // Deck (outward +z): from the starboard edge (or the centre line) to the port edge.
    std::vector<Label> deckInner(nx + 1);
    for (int i = 0; i <= nx; ++i) {
        if (!h.halfModel || i == 0 || i == nx) {
            deckInner[i] = h.halfModel ? port[i][nz] : starboard[i][nz];
        } else {
            deckInner[i] = static_cast<Label>(points.size());
            points.emplace_back(stationX(i), 0.0, h.depth);
        }
    }
    for (int i = 0; i < nx; ++i) {
        addQuad(triangles, deckInner[i], deckInner[i + 1], port[i + 1][nz], port[i][nz]);
    }
    return TriSurface(std::move(points), std::move(triangles), {}, {"wigley"});
}

}  // namespace keelson
