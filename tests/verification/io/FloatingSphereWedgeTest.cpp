// The floating sphere of issue 6 on the axisymmetric wedge, the small versions CI runs
// (the full runs: tests/validation/io/FloatingSphereWedgeTest): the case
// resources/cases/floatingSphereWedge with half its cells in every direction (1,020 cells),
// for its first heave period and for half a second released at its draft.
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/support/FloatingSphereWedgeRun.h"

using namespace keelson;

TEST(FloatingSphereWedgeShort, FirstHeavePeriodLiesInTheTheorysRange)
{
    const test::HeaveHistory h = test::runFloatingSphereWedge(
        "FloatingSphereWedgeShort-period", [](nlohmann::json& d) {
            test::halveTheCells(d);
            d["solver"]["endTime"] = 0.85;  // two downward crossings, at 0.16 and 0.80 s
        });
    const std::vector<Scalar> crossings = test::downwardCrossings(h);
    ASSERT_GE(crossings.size(), 2u);
    const Scalar period = crossings[1] - crossings[0];
    // ../shared/validation/analytic-checks.md: T_n = 2π √((2/3) R (1 + a)/g) with the added
    // mass a = A33/M between 0.5 and 0.83 gives 0.635-0.700 s for R = 0.1 m. Measured on
    // these 1,020 cells: 0.6431 s (0.6385 s on the full case's 4,080).
    std::printf("%ld cells: first heave period %.4f s (crossings %.4f, %.4f s)\n", h.cells,
                period, crossings[0], crossings[1]);
    EXPECT_GE(period, 0.635);
    EXPECT_LE(period, 0.700);
}

TEST(FloatingSphereWedgeShort, ReleasedAtItsDraftItStaysThere)
{
    const test::HeaveHistory h = test::runFloatingSphereWedge(
        "FloatingSphereWedgeShort-draft", [](nlohmann::json& d) {
            test::releaseAtDraft(d);
            test::halveTheCells(d);
            d["solver"]["endTime"] = 0.5;
        });
    const Scalar worst = test::largestDeparture(h);
    std::printf("%ld cells: released at its draft, within %.3f %% of R for %.2f s\n", h.cells,
                100 * worst / h.radius, h.time.back());
    // Issue 6: within 1 % of R (for 2 s in the full run).
    EXPECT_LT(worst, 0.01 * h.radius);
}
