// Annotation helpers of the figures (io/render/Annotation.h).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "io/render/Annotation.h"

namespace keelson::render {
namespace {

TEST(RenderAnnotation, NiceTicksAreRoundAndInsideTheRange)
{
    struct Case {
        double low, high;
    };
    for (const Case& c : {Case{0.0, 6270.0}, Case{-0.0799, 0.0799}, Case{0.00539, 2.44},
                          Case{1e-7, 3e-7}, Case{-35.2, -12.1}, Case{0.0, 1.0}}) {
        const std::vector<double> ticks = niceTicks(c.low, c.high);
        SCOPED_TRACE(std::to_string(c.low) + " .. " + std::to_string(c.high));
        ASSERT_GE(ticks.size(), 3u);
        EXPECT_LE(ticks.size(), 11u);
        const double step = ticks[1] - ticks[0];
        // The step is 1, 2 or 5 times a power of ten.
        const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
        EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                    std::abs(mantissa - 5) < 1e-9)
            << "step " << step;
        for (std::size_t i = 0; i < ticks.size(); ++i) {
            EXPECT_GE(ticks[i], c.low - 1e-9 * step);
            EXPECT_LE(ticks[i], c.high + 1e-9 * step);
            EXPECT_NEAR(ticks[i] / step, std::round(ticks[i] / step), 1e-9);
            if (i > 0) {
                EXPECT_NEAR(ticks[i] - ticks[i - 1], step, 1e-9 * step);
            }
        }
    }
    // Zero is exactly zero, not -1e-17.
    const std::vector<double> symmetric = niceTicks(-0.3, 0.3);
    EXPECT_NE(std::find(symmetric.begin(), symmetric.end(), 0.0), symmetric.end());
    EXPECT_EQ(niceTicks(2.0, 2.0), std::vector<double>{2.0});
}

TEST(RenderAnnotation, FontsScaleWithTheImageButStayLegible)
{
    EXPECT_EQ(fontSize(TextRole::Title, 1000), 34);
    EXPECT_EQ(fontSize(TextRole::Title, 2000), 68);
    EXPECT_GT(fontSize(TextRole::Title, 1000), fontSize(TextRole::Label, 1000));
    EXPECT_GT(fontSize(TextRole::Label, 1000), fontSize(TextRole::TickLabel, 1000));
    EXPECT_EQ(fontSize(TextRole::TickLabel, 100), 10);  // the floor
}

TEST(RenderAnnotation, TimesAreShortAndExact)
{
    EXPECT_EQ(formatTime(0.35), "0.35");
    EXPECT_EQ(formatTime(1.0), "1");
    EXPECT_EQ(formatTime(1.25e-5), "1.25e-05");
    EXPECT_EQ(formatTime(12.3456789), "12.35");
}

}  // namespace
}  // namespace keelson::render
