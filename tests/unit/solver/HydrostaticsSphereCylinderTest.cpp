// Hydrostatics of a sphere and a horizontal cylinder.
//  1. Against the exact values of the same polyhedron, computed independently: both
//     bodies are convex, so the submerged solid is the polyhedron cut by a half-space,
//     rebuilt here face by face (Sutherland–Hodgman on each triangle) and closed with
//     the waterplane section, which for a convex body is the convex polygon of the cut
//     points sorted by angle. Volume and centroid then come from tetrahedra on an
//     interior point, the section's area and second moments from its fan triangles:
//     another construction than HydrostaticHull's apex-in-the-plane tetrahedra and
//     Green's theorem, so agreement to 1e-9 checks both.
//  2. Convergence to the smooth bodies as the triangulation refines (second order: the
//     polyhedra are inscribed, chords deviate from arcs by O(h²)).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/geometry/ClosedFormBodies.h"
#include "solver/geometry/HydrostaticHull.h"

using namespace keelson;

namespace {

constexpr Scalar kDegree = std::numbers::pi / 180.0;
constexpr Scalar kRelative = 1e-9;  // the tolerance on exact triangulations

struct Reference {
    Scalar volume = 0.0;
    Vec3 buoyancy = Vec3::Zero();
    Scalar wetted = 0.0;
    Scalar waterplaneArea = 0.0;
    Vec3 flotation = Vec3::Zero();
    Scalar inertiaT = 0.0;  // about the axis along u through F
    Scalar inertiaL = 0.0;
};

Reference clipConvexPolyhedron(const TriSurface& surface, const Vec3& n, const Vec3& p0,
                               const Vec3& u, const Vec3& v)
{
    std::vector<VectorList> faces;
    VectorList cut;
    for (const auto& tri : surface.triangles()) {
        VectorList kept;
        for (int k = 0; k < 3; ++k) {
            const Vec3& a = surface.points()[tri[k]];
            const Vec3& b = surface.points()[tri[(k + 1) % 3]];
            const Scalar da = n.dot(a - p0);
            const Scalar db = n.dot(b - p0);
            if (da <= 0.0) {
                kept.push_back(a);
            }
            if ((da < 0.0) != (db < 0.0) && da != 0.0 && db != 0.0) {
                const Vec3 x = a + (da / (da - db)) * (b - a);
                kept.push_back(x);
                cut.push_back(x);
            } else if (da == 0.0) {
                cut.push_back(a);
            }
        }
        if (kept.size() >= 3) {
            faces.push_back(kept);
        }
    }
    Reference r;
    Vec3 capCentre = Vec3::Zero();
    for (const Vec3& p : cut) {
        capCentre += p;
    }
    capCentre /= static_cast<Scalar>(cut.size());
    std::sort(cut.begin(), cut.end(), [&](const Vec3& a, const Vec3& b) {
        return std::atan2((a - capCentre).dot(v), (a - capCentre).dot(u)) <
               std::atan2((b - capCentre).dot(v), (b - capCentre).dot(u));
    });
    faces.push_back(cut);  // counter-clockwise about +n: outward for the submerged solid

    Vec3 interior = Vec3::Zero();
    Scalar count = 0.0;
    for (const auto& f : faces) {
        for (const Vec3& p : f) {
            interior += p;
            count += 1.0;
        }
    }
    interior /= count;
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const VectorList& f = faces[i];
        for (std::size_t k = 1; k + 1 < f.size(); ++k) {
            const Vec3 a = f[0] - interior;
            const Vec3 b = f[k] - interior;
            const Vec3 c = f[k + 1] - interior;
            const Scalar tet = a.dot(b.cross(c)) / 6.0;
            r.volume += tet;
            r.buoyancy += tet * (interior + 0.25 * (a + b + c));
            const Scalar area = 0.5 * (f[k] - f[0]).cross(f[k + 1] - f[0]).norm();
            if (i + 1 < faces.size()) {
                r.wetted += area;
            } else {
                r.waterplaneArea += area;
                r.flotation += area * (f[0] + f[k] + f[k + 1]) / 3.0;
            }
        }
    }
    r.buoyancy /= r.volume;
    r.flotation /= r.waterplaneArea;
    // ∫ w² over a triangle = (A/6)(w_a² + w_b² + w_c² + w_a w_b + w_b w_c + w_c w_a).
    const VectorList& cap = faces.back();
    for (std::size_t k = 1; k + 1 < cap.size(); ++k) {
        const Scalar area = 0.5 * (cap[k] - cap[0]).cross(cap[k + 1] - cap[0]).norm();
        const auto second = [&](const Vec3& axis) {
            const Scalar a = (cap[0] - r.flotation).dot(axis);
            const Scalar b = (cap[k] - r.flotation).dot(axis);
            const Scalar c = (cap[k + 1] - r.flotation).dot(axis);
            return area / 6.0 * (a * a + b * b + c * c + a * b + b * c + c * a);
        };
        r.inertiaT += second(v);
        r.inertiaL += second(u);
    }
    return r;
}

struct Attitude {
    Scalar draft;
    Scalar trimDegrees;
    Scalar heelDegrees;
};

void expectMatchesPolyhedron(const TriSurface& body, const Attitude& a)
{
    const HydrostaticHull hull(body);
    const HydrostaticProperties h =
        hull.evaluate({a.draft, a.trimDegrees * kDegree, a.heelDegrees * kDegree});
    const Reference r = clipConvexPolyhedron(body, h.waterplaneNormal, h.waterplanePoint,
                                             h.waterplaneAxisU, h.waterplaneAxisV);
    const Scalar size = hull.boundingBox().diagonal();
    EXPECT_NEAR(h.volume, r.volume, kRelative * r.volume);
    EXPECT_LT((h.centreOfBuoyancy - r.buoyancy).norm(), kRelative * size);
    EXPECT_NEAR(h.wettedSurface, r.wetted, kRelative * r.wetted);
    EXPECT_NEAR(h.waterplaneArea, r.waterplaneArea, kRelative * r.waterplaneArea);
    EXPECT_LT((h.centreOfFlotation - r.flotation).norm(), kRelative * size);
    EXPECT_NEAR(h.waterplaneInertiaTransverse, r.inertiaT, kRelative * r.inertiaT);
    EXPECT_NEAR(h.waterplaneInertiaLongitudinal, r.inertiaL, kRelative * r.inertiaL);
}

// Errors at spacings h, h/2, h/4. Chords of an arc of angle Δθ sag by R Δθ²/8, so the
// relative errors of inscribed polyhedra are O(Δθ²): measured here, the order between
// successive levels must be 2 (within ±0.3, as the waterline cuts the facets at varying
// places), and the finest errors below Δθ² (the deficit of a circle's area is Δθ²/6).
template <std::size_t N>
void expectSecondOrder(const std::vector<std::array<Scalar, N>>& errors, Scalar finestAngle)
{
    for (std::size_t q = 0; q < N; ++q) {
        SCOPED_TRACE(q);
        for (std::size_t level = 0; level + 1 < errors.size(); ++level) {
            const Scalar order = std::log2(errors[level][q] / errors[level + 1][q]);
            EXPECT_NEAR(order, 2.0, 0.3);
        }
        EXPECT_LT(errors.back()[q], finestAngle * finestAngle);
    }
}

}  // namespace

TEST(HydrostaticsSphere, MatchesThePolyhedronExactly)
{
    const TriSurface sphere = makeSphere(Vec3(0.3, 0.0, 1.0), 1.0, 12, 20);
    for (const Attitude a :
         {Attitude{0.3, 0.0, 0.0}, Attitude{1.0, 5.0, -3.0}, Attitude{1.7, 0.0, 20.0},
          Attitude{0.8, -12.0, 0.0}, Attitude{1.2, 7.0, 11.0}}) {
        SCOPED_TRACE(a.draft);
        expectMatchesPolyhedron(sphere, a);
    }
}

TEST(HydrostaticsCylinder, MatchesThePolyhedronExactly)
{
    const TriSurface cylinder = makeCylinderAlongX(Vec3(-2.0, 0.0, 0.5), 0.5, 4.0, 24, 3);
    for (const Attitude a :
         {Attitude{0.2, 0.0, 0.0}, Attitude{0.5, 0.0, 8.0}, Attitude{0.7, 3.0, 0.0},
          Attitude{0.4, -4.0, 15.0}, Attitude{0.6, 2.0, -25.0}}) {
        SCOPED_TRACE(a.draft);
        expectMatchesPolyhedron(cylinder, a);
    }
}

TEST(HydrostaticsSphere, ConvergesToTheSmoothSphereAtSecondOrder)
{
    // Spherical cap of height h = R − d (d: height of the centre above the waterplane):
    // V = πh²(3R − h)/3, A_wp = π(R² − d²), S = 2πRh, centroid 3(2R − h)²/(4(3R − h))
    // below the centre.
    const Scalar radius = 1.0;
    const Vec3 centre(0.0, 0.0, radius);
    const FloatingPosition position{0.7, 4.0 * kDegree, 9.0 * kDegree};
    std::vector<std::array<Scalar, 4>> errors;
    for (const int n : {16, 32, 64}) {
        const HydrostaticHull hull(makeSphere(centre, radius, n, 2 * n));
        const HydrostaticProperties h = hull.evaluate(position);
        const Scalar d = h.waterplaneNormal.dot(centre - h.waterplanePoint);
        const Scalar cap = radius - d;
        const Scalar volume = std::numbers::pi * cap * cap * (3.0 * radius - cap) / 3.0;
        const Vec3 buoyancy = centre - h.waterplaneNormal * 3.0 * std::pow(2.0 * radius - cap, 2) /
                                           (4.0 * (3.0 * radius - cap));
        errors.push_back(
            {std::abs(h.volume / volume - 1.0),
             std::abs(h.waterplaneArea / (std::numbers::pi * (radius * radius - d * d)) - 1.0),
             std::abs(h.wettedSurface / (2.0 * std::numbers::pi * radius * cap) - 1.0),
             (h.centreOfBuoyancy - buoyancy).norm() / radius});
    }
    expectSecondOrder(errors, std::numbers::pi / 64.0);
}

TEST(HydrostaticsCylinder, ConvergesToTheSmoothCylinderAtSecondOrder)
{
    // Circular segment at distance d of the axis above the waterplane (trim 0, any heel):
    // A_s = R² acos(d/R) − d √(R² − d²), V = L A_s, A_wp = 2 L √(R² − d²),
    // S = 2 R L acos(d/R) + 2 A_s.
    const Scalar radius = 0.5;
    const Scalar length = 4.0;
    const Vec3 axis(0.0, 0.0, radius);
    const FloatingPosition position{0.35, 0.0, 13.0 * kDegree};
    std::vector<std::array<Scalar, 3>> errors;
    for (const int n : {16, 32, 64}) {
        const HydrostaticHull hull(makeCylinderAlongX(Vec3(-2.0, 0.0, radius), radius, length, n));
        const HydrostaticProperties h = hull.evaluate(position);
        const Scalar d = h.waterplaneNormal.dot(axis - h.waterplanePoint);
        const Scalar chord = std::sqrt(radius * radius - d * d);
        const Scalar segment = radius * radius * std::acos(d / radius) - d * chord;
        errors.push_back(
            {std::abs(h.volume / (length * segment) - 1.0),
             std::abs(h.waterplaneArea / (2.0 * length * chord) - 1.0),
             std::abs(h.wettedSurface /
                          (2.0 * radius * length * std::acos(d / radius) + 2.0 * segment) -
                      1.0)});
    }
    expectSecondOrder(errors, 2.0 * std::numbers::pi / 64.0);
}
