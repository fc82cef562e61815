// Hydrostatics of a box at drafts, trims and heels: the triangulation of a box is exact,
// and so is its clipping by a plane, so every property must match the closed form to
// round-off. The closed form integrates the submerged height h(x, y) = z_w(x, y) − z_0
// over the box's plan view, z_w the waterplane written as a linear function (valid while
// the waterplane crosses the four vertical sides only).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/geometry/ClosedFormBodies.h"
#include "solver/geometry/HydrostaticHull.h"

using namespace keelson;

namespace {

constexpr Scalar kDegree = std::numbers::pi / 180.0;
// The requirement for exact triangulations; round-off here is ~1e-15.
constexpr Scalar kRelative = 1e-9;

// Two-point Gauss–Legendre on [a, b]: exact for cubics, and every integrand below is a
// polynomial of degree <= 2 per variable.
template <class F>
Scalar integrate1(Scalar a, Scalar b, F f)
{
    const Scalar half = 0.5 * (b - a);
    const Scalar mid = 0.5 * (a + b);
    const Scalar g = half / std::sqrt(3.0);
    return half * (f(mid - g) + f(mid + g));
}

template <class F>
Scalar integrate2(const Vec3& lo, const Vec3& hi, F f)
{
    return integrate1(lo.x(), hi.x(), [&](Scalar x) {
        return integrate1(lo.y(), hi.y(), [&](Scalar y) { return f(x, y); });
    });
}

struct BoxCase {
    Scalar draft;
    Scalar trimDegrees;
    Scalar heelDegrees;
};

class HydrostaticsBox : public ::testing::TestWithParam<BoxCase> {};

void expectRelative(Scalar actual, Scalar expected, const char* what)
{
    EXPECT_NEAR(actual, expected, kRelative * std::abs(expected)) << what;
}

}  // namespace

TEST_P(HydrostaticsBox, MatchesTheClosedFormExactly)
{
    const BoxCase c = GetParam();
    const Vec3 lo(-2.0, -0.6, 0.1);  // keel at z = 0.1, not 0
    const Vec3 hi(3.0, 0.6, 1.1);
    HydrostaticHullOptions options;
    options.waterDensity = 998.8;
    for (const int cells : {1, 3}) {
        const HydrostaticHull hull(makeBox(lo, hi, 2 * cells, cells, cells), options);
        EXPECT_DOUBLE_EQ(hull.keelHeight(), 0.1);
        EXPECT_DOUBLE_EQ(hull.referenceX(), 0.5);
        const FloatingPosition position{c.draft, c.trimDegrees * kDegree, c.heelDegrees * kDegree};
        const HydrostaticProperties h = hull.evaluate(position, 0.45);

        // Waterplane z_w(x, y) = z_ref − (n_x (x − x_ref) + n_y y)/n_z.
        const Vec3 n = waterplaneNormal(position.trim, position.heel);
        const Vec3 ref(0.5, 0.0, 0.1 + c.draft);
        const auto waterZ = [&](Scalar x, Scalar y) {
            return ref.z() - (n.x() * (x - ref.x()) + n.y() * y) / n.z();
        };
        const auto height = [&](Scalar x, Scalar y) { return waterZ(x, y) - lo.z(); };
        const Scalar volume = integrate2(lo, hi, height);
        const Vec3 buoyancy(
            integrate2(lo, hi, [&](Scalar x, Scalar y) { return x * height(x, y); }) / volume,
            integrate2(lo, hi, [&](Scalar x, Scalar y) { return y * height(x, y); }) / volume,
            lo.z() + integrate2(lo, hi, [&](Scalar x, Scalar y) {
                         return 0.5 * height(x, y) * height(x, y);
                     }) / volume);
        const Scalar plan = (hi.x() - lo.x()) * (hi.y() - lo.y());
        const Scalar sides =
            integrate1(lo.y(), hi.y(),
                       [&](Scalar y) { return height(lo.x(), y) + height(hi.x(), y); }) +
            integrate1(lo.x(), hi.x(),
                       [&](Scalar x) { return height(x, lo.y()) + height(x, hi.y()); });

        expectRelative(h.volume, volume, "volume");
        expectRelative(h.displacement, 998.8 * volume, "displacement");
        EXPECT_LT((h.centreOfBuoyancy - buoyancy).norm(), kRelative) << "centre of buoyancy";
        expectRelative(h.wettedSurface, plan + sides, "wetted surface");
        // The waterplane is a parallelogram over the plan: area plan/|n_z|, centroid above
        // the plan's centre; its second moments from the same quadrature.
        const Vec3 planCentre(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.0);
        const Vec3 flotation(planCentre.x(), planCentre.y(),
                             waterZ(planCentre.x(), planCentre.y()));
        expectRelative(h.waterplaneArea, plan / n.z(), "waterplane area");
        EXPECT_LT((h.centreOfFlotation - flotation).norm(), kRelative) << "centre of flotation";
        const auto along = [&](const Vec3& axis, Scalar x, Scalar y) {
            return (Vec3(x, y, waterZ(x, y)) - flotation).dot(axis);
        };
        const Vec3& u = h.waterplaneAxisU;
        const Vec3& v = h.waterplaneAxisV;
        const Scalar inertiaT =
            integrate2(lo, hi, [&](Scalar x, Scalar y) { return std::pow(along(v, x, y), 2); }) /
            n.z();
        const Scalar inertiaL =
            integrate2(lo, hi, [&](Scalar x, Scalar y) { return std::pow(along(u, x, y), 2); }) /
            n.z();
        expectRelative(h.waterplaneInertiaTransverse, inertiaT, "I_T");
        expectRelative(h.waterplaneInertiaLongitudinal, inertiaL, "I_L");
        expectRelative(h.metacentricRadiusTransverse, inertiaT / volume, "BM_T");
        expectRelative(h.metacentricRadiusLongitudinal, inertiaL / volume, "BM_L");
        expectRelative(h.keelToMetacentreTransverse, buoyancy.z() - 0.1 + inertiaT / volume,
                       "KM_T");
        expectRelative(*h.metacentricHeightTransverse,
                       buoyancy.z() - 0.1 + inertiaT / volume - 0.45, "GM_T");

        // Principal dimensions from the waterplane's corners and the bottom's corners.
        std::array<Scalar, 4> s{};
        std::array<Scalar, 4> t{};
        Scalar deepest = 0.0;
        int k = 0;
        for (const Scalar x : {lo.x(), hi.x()}) {
            for (const Scalar y : {lo.y(), hi.y()}) {
                s[k] = (Vec3(x, y, waterZ(x, y)) - ref).dot(u);
                t[k] = (Vec3(x, y, waterZ(x, y)) - ref).dot(v);
                deepest = std::max(deepest, -n.dot(Vec3(x, y, lo.z()) - ref));
                ++k;
            }
        }
        const auto [sMin, sMax] = std::minmax_element(s.begin(), s.end());
        const auto [tMin, tMax] = std::minmax_element(t.begin(), t.end());
        expectRelative(h.waterlineLength, *sMax - *sMin, "L_wl");
        expectRelative(h.waterlineBeam, *tMax - *tMin, "B_wl");
        expectRelative(h.maximumDraft, deepest, "T_max");
        const Scalar midX = ref.x() + 0.5 * (*sMin + *sMax) * u.x();
        const Scalar section =
            integrate1(lo.y(), hi.y(), [&](Scalar y) { return height(midX, y); });
        expectRelative(h.midshipX, midX, "x_M");
        expectRelative(h.midshipSectionArea, section, "A_M");
        expectRelative(h.blockCoefficient, volume / ((*sMax - *sMin) * (*tMax - *tMin) * deepest),
                       "C_b");
        expectRelative(h.prismaticCoefficient, h.blockCoefficient / h.midshipCoefficient, "C_p");
        if (c.trimDegrees == 0.0 && c.heelDegrees == 0.0) {
            // Upright: the textbook box, every coefficient 1, KB = T/2, BM_T = B²/(12 T).
            for (const Scalar coefficient : {h.blockCoefficient, h.prismaticCoefficient,
                                             h.midshipCoefficient, h.waterplaneCoefficient}) {
                EXPECT_NEAR(coefficient, 1.0, 1e-14);
            }
            EXPECT_NEAR(h.keelToBuoyancy, 0.5 * c.draft, 1e-14);
            EXPECT_NEAR(h.metacentricRadiusTransverse, 1.2 * 1.2 / (12.0 * c.draft), 1e-13);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(DraftsTrimsHeels, HydrostaticsBox,
                         ::testing::Values(BoxCase{0.3, 0.0, 0.0}, BoxCase{0.75, 0.0, 0.0},
                                           BoxCase{0.5, 2.0, 0.0}, BoxCase{0.5, -3.0, 0.0},
                                           BoxCase{0.5, 0.0, 10.0}, BoxCase{0.4, 0.0, -15.0},
                                           BoxCase{0.6, -1.5, 7.0}, BoxCase{0.45, 2.5, -12.0}));

TEST(HydrostaticsBoxCurves, TableFollowsTheDrafts)
{
    const HydrostaticHull hull(makeBox(Vec3(0.0, -1.0, 0.0), Vec3(10.0, 1.0, 2.0)));
    const auto table = hull.curves({0.25, 0.5, 1.0, 1.5});
    ASSERT_EQ(table.size(), 4u);
    for (const auto& row : table) {
        EXPECT_NEAR(row.volume, 20.0 * row.position.draft, 1e-12);
        EXPECT_NEAR(row.waterplaneArea, 20.0, 1e-12);
        EXPECT_NEAR(row.displacement, 1025.0 * row.volume, 1e-9);
    }
}

TEST(HydrostaticsBoxErrors, RejectsPositionsThatFloatNothing)
{
    const HydrostaticHull hull(makeBox(Vec3(0.0, -1.0, 0.0), Vec3(10.0, 1.0, 2.0)));
    EXPECT_THROW(hull.evaluate({-0.1, 0.0, 0.0}), std::domain_error);
    EXPECT_THROW(hull.evaluate({0.5, 0.0, 95.0 * kDegree}), std::invalid_argument);
    EXPECT_THROW(hull.evaluate({std::numeric_limits<Scalar>::infinity(), 0.0, 0.0}),
                 std::invalid_argument);
    // Fully submerged: volume of the whole box, no waterplane, coefficients zero.
    const HydrostaticProperties deep = hull.evaluate({3.0, 0.0, 0.0});
    EXPECT_NEAR(deep.volume, 40.0, 1e-12);
    EXPECT_EQ(deep.waterplaneArea, 0.0);
    EXPECT_EQ(deep.blockCoefficient, 0.0);
}

TEST(HydrostaticsBoxErrors, RefusesAnOpenSurfaceWithAClearMessage)
{
    const TriSurface box = makeBox(Vec3(0.0, -1.0, 0.0), Vec3(10.0, 1.0, 2.0));
    auto triangles = box.triangles();
    triangles.erase(triangles.begin());  // a hole in the x = 0 end, off the centre plane
    HydrostaticHullOptions options;
    options.name = "barge";
    try {
        const HydrostaticHull hull(TriSurface(box.points(), triangles), options);
        FAIL() << "an open surface has no displaced volume";
    } catch (const std::invalid_argument& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("'barge' need a closed surface"), std::string::npos) << message;
        EXPECT_NE(message.find("3 open edges"), std::string::npos) << message;
        EXPECT_NE(message.find("centre plane y = 0"), std::string::npos) << message;
    }
}
