// The Wigley hull y = (B/2)(1 − ξ²)(1 − ζ²), L/B = 10, B/T = 1.6, at its design draft:
// smooth values C_b = (2/3)(2/3) = 4/9, C_wp = 2/3 (the waterline is a parabola),
// C_m = 2/3 (so is the midship section), C_p = C_b/C_m = 2/3.
//
// Triangulation error, exactly: the waterline is the piecewise-linear interpolant of a
// parabola on nL equal intervals, whose integral falls short by h²/12 ∫|y''| dx, a relative
// 1/nL²; the midship section (x = 0 is a station) likewise by 1/(4 nT²) on nT intervals
// over the half-parabola; and because every quad is split along the same diagonal and
// y = F(x)G(z) vanishes at the ends, the triangles' volume equals the tensor-product
// trapezoidal rule, (1 − 1/nL²)(1 − 1/(4nT²)) of the smooth one. L_wl, B_wl and T are
// exact (stations at the ends and at x = 0, rows at the keel and the waterline). So
//   C_wp = (2/3)(1 − 1/nL²),  C_m = (2/3)(1 − 1/(4nT²)),  C_b = (4/9)(1 − 1/nL²)(1 − 1/(4nT²)),
// which the computed values must match to round-off, and the smooth values within the
// triangulation error 1/nL² + 1/(4nT²).
#include <cmath>

#include <gtest/gtest.h>

#include "solver/geometry/ClosedFormBodies.h"
#include "solver/geometry/HydrostaticHull.h"

using namespace keelson;

namespace {

WigleyHullParameters wigley(int nLength, int nDraft)
{
    WigleyHullParameters p;
    p.length = 4.0;
    p.beam = 0.4;    // L/B = 10
    p.draft = 0.25;  // B/T = 1.6
    p.depth = 0.4;
    p.nLength = nLength;
    p.nDraft = nDraft;
    p.nAbove = 3;
    return p;
}

}  // namespace

TEST(HydrostaticsWigley, FormCoefficientsWithinTheTriangulationError)
{
    for (const auto& [nL, nT] : {std::pair{40, 16}, std::pair{80, 32}, std::pair{160, 64}}) {
        SCOPED_TRACE(nL);
        const HydrostaticHull hull(makeWigleyHull(wigley(nL, nT)));
        const HydrostaticProperties h = hull.evaluate({0.25, 0.0, 0.0});
        const Scalar lengthError = 1.0 / (nL * nL);
        const Scalar depthError = 1.0 / (4.0 * nT * nT);

        EXPECT_NEAR(h.waterlineLength, 4.0, 1e-14);
        EXPECT_NEAR(h.waterlineBeam, 0.4, 1e-14);
        EXPECT_NEAR(h.maximumDraft, 0.25, 1e-14);
        EXPECT_NEAR(h.midshipX, 0.0, 1e-14);

        // The discrete values (round-off: sums of ~1e4 terms).
        EXPECT_NEAR(h.waterplaneCoefficient, 2.0 / 3.0 * (1.0 - lengthError), 1e-12);
        EXPECT_NEAR(h.midshipCoefficient, 2.0 / 3.0 * (1.0 - depthError), 1e-12);
        EXPECT_NEAR(h.blockCoefficient, 4.0 / 9.0 * (1.0 - lengthError) * (1.0 - depthError),
                    1e-12);
        EXPECT_NEAR(h.prismaticCoefficient, h.blockCoefficient / h.midshipCoefficient, 1e-14);

        // The smooth values, within the triangulation error stated above (the errors
        // equal these bounds, so allow round-off on top).
        const Scalar roundOff = 1e-12;
        EXPECT_NEAR(h.blockCoefficient, 4.0 / 9.0,
                    4.0 / 9.0 * (lengthError + depthError) + roundOff);
        EXPECT_NEAR(h.waterplaneCoefficient, 2.0 / 3.0, 2.0 / 3.0 * lengthError + roundOff);
        EXPECT_NEAR(h.midshipCoefficient, 2.0 / 3.0, 2.0 / 3.0 * depthError + roundOff);
        EXPECT_NEAR(h.prismaticCoefficient, 2.0 / 3.0, 2.0 / 3.0 * lengthError + roundOff);

        // Port and starboard are mirror images: B and F on the centre line. Fore and aft
        // differ by the direction of the quads' diagonals, an O(h²) asymmetry.
        EXPECT_NEAR(h.centreOfBuoyancy.y(), 0.0, 1e-14);
        EXPECT_NEAR(h.centreOfFlotation.y(), 0.0, 1e-14);
        EXPECT_LT(std::abs(h.centreOfBuoyancy.x()), 4.0 * lengthError);
    }
}

TEST(HydrostaticsWigley, HalfModelIsMirrored)
{
    WigleyHullParameters p = wigley(40, 16);
    const HydrostaticHull full(makeWigleyHull(p));
    p.halfModel = true;
    const HydrostaticHull half(makeWigleyHull(p));
    EXPECT_FALSE(full.mirroredHalfModel());
    EXPECT_TRUE(half.mirroredHalfModel());
    // Heeled, so that the mirrored side matters.
    const FloatingPosition position{0.2, 0.01, 0.1};
    const HydrostaticProperties a = full.evaluate(position);
    const HydrostaticProperties b = half.evaluate(position);
    EXPECT_NEAR(b.volume, a.volume, 1e-14);
    EXPECT_LT((b.centreOfBuoyancy - a.centreOfBuoyancy).norm(), 1e-14);
    EXPECT_NEAR(b.waterplaneArea, a.waterplaneArea, 1e-14);
    EXPECT_NEAR(b.wettedSurface, a.wettedSurface, 1e-13);
    EXPECT_NEAR(b.waterplaneInertiaTransverse, a.waterplaneInertiaTransverse, 1e-15);
    EXPECT_NEAR(b.midshipSectionArea, a.midshipSectionArea, 1e-14);
}
