// Floating sphere on the axisymmetric wedge (issue 6, validation): the case
// resources/cases/floatingSphereWedge (4,080 cells; the sphere's radiated waves damped from
// 10 R to the tank wall at 30 R). Released 0.2 R above its floating position it must settle
// at the half-submerged draft within 1 % of R, with a heave period in the range of
// ../shared/validation/analytic-checks.md; released at its draft it must stay within 1 % of
// R for 2 s. Long (minutes): label validation. Run it with
//   OMP_NUM_THREADS=1 BUILD/tests/validation_io_FloatingSphereWedgeTest
// (CI runs the small versions in tests/verification/io/FloatingSphereWedgeTest).
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/support/FloatingSphereWedgeRun.h"

using namespace keelson;

TEST(FloatingSphereWedge, ReleasedAboveItsDraftItSettlesHalfSubmerged)
{
    const test::HeaveHistory h = test::runFloatingSphereWedge(
        "FloatingSphereWedge-released-above", [](nlohmann::json&) {});
    const std::vector<Scalar> crossings = test::downwardCrossings(h);
    ASSERT_GE(crossings.size(), 2u);
    // The first oscillation's period: T_n = 2π √((2/3) R (1 + a)/g) with a = A33/M between
    // 0.5 and 0.83 gives 0.635-0.700 s (analytic-checks.md).
    const Scalar period = crossings[1] - crossings[0];
    // Settled: every height of the last second within 1 % of R of the still waterline (the
    // sphere's displacement lifts the water of the 3 m tank by 1e-4 R).
    const Scalar lastSecond = test::largestDeparture(h, h.time.back() - 1.0);
    std::printf("%ld cells, %zu steps to %.2f s: first heave period %.4f s; over the last "
                "second within %.3f %% of R of the waterline\n",
                h.cells, h.time.size(), h.time.back(), period, 100 * lastSecond / h.radius);
    EXPECT_GE(period, 0.635);
    EXPECT_LE(period, 0.700);
    EXPECT_LT(lastSecond, 0.01 * h.radius);
}

TEST(FloatingSphereWedge, ReleasedAtItsDraftItStaysThereFor2s)
{
    const test::HeaveHistory h = test::runFloatingSphereWedge(
        "FloatingSphereWedge-at-draft", [](nlohmann::json& d) {
            test::releaseAtDraft(d);
            d["solver"]["endTime"] = 2.0;  // the 2 s
        });
    const Scalar worst = test::largestDeparture(h);
    std::printf("%ld cells: released at its draft, within %.3f %% of R for %.2f s\n", h.cells,
                100 * worst / h.radius, h.time.back());
    EXPECT_LT(worst, 0.01 * h.radius);
}
