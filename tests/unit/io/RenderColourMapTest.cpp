// The figures' colour map (io/render/ColourMap.h).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <vtkLookupTable.h>
#include <vtkMath.h>

#include "io/render/ColourMap.h"

namespace keelson::render {
namespace {

double lightness(const Rgb& c)
{
    double lab[3];
    vtkMath::RGBToLab(c[0], c[1], c[2], &lab[0], &lab[1], &lab[2]);
    return lab[0];
}

TEST(RenderColourMap, EndsAreViridisEnds)
{
    // matplotlib's _viridis_data[0] and [255].
    const Rgb low = viridis(0.0);
    const Rgb high = viridis(1.0);
    EXPECT_DOUBLE_EQ(low[0], 0.267004);
    EXPECT_DOUBLE_EQ(low[2], 0.329415);
    EXPECT_DOUBLE_EQ(high[0], 0.993248);
    EXPECT_DOUBLE_EQ(high[1], 0.906157);
    // Matplotlib's entry 128 (t = 128/255) is (0.127568, 0.566949, 0.550556).
    const Rgb middle = viridis(128.0 / 255.0);
    EXPECT_NEAR(middle[1], 0.566949, 1e-12);
}

TEST(RenderColourMap, LightnessRisesEvenly)
{
    // Perceptual uniformity: CIELAB lightness L* rises monotonically and evenly. Viridis
    // was designed for a linear lightness J' in CAM02-UCS; L* follows J' closely but not
    // exactly (its steps lie between 0.92 and 1.25 times the mean), so the bound is 35 %.
    // A rainbow map such as jet fails both checks: its L* rises and falls.
    constexpr int n = 64;
    std::vector<double> steps;
    for (int i = 0; i < n; ++i) {
        steps.push_back(lightness(viridis((i + 1.0) / n)) - lightness(viridis(double(i) / n)));
    }
    double mean = 0;
    for (double s : steps) mean += s / n;
    EXPECT_GT(mean, 0.0);
    for (int i = 0; i < n; ++i) {
        EXPECT_GT(steps[i], 0.0) << "lightness falls at t = " << double(i) / n;
        EXPECT_LT(std::abs(steps[i] - mean), 0.35 * mean) << "uneven step at t = " << double(i) / n;
    }
    // From dark (L* = 14.9) to light (L* = 90.9), sRGB with D65 white.
    EXPECT_NEAR(lightness(viridis(0)), 14.9, 0.5);
    EXPECT_NEAR(lightness(viridis(1)), 90.9, 0.5);
}

TEST(RenderColourMap, LookupTableSpansTheRangeAndSurvivesAConstantField)
{
    vtkSmartPointer<vtkLookupTable> table = makeViridisLookupTable(-2.0, 6.0);
    EXPECT_EQ(table->GetNumberOfTableValues(), 256);
    EXPECT_DOUBLE_EQ(table->GetTableRange()[0], -2.0);
    EXPECT_DOUBLE_EQ(table->GetTableRange()[1], 6.0);
    double colour[3];
    table->GetColor(6.0, colour);
    EXPECT_NEAR(colour[0], 0.993248, 0.5 / 255);  // the table holds 8-bit colours
    vtkSmartPointer<vtkLookupTable> constant = makeViridisLookupTable(3.0, 3.0);
    EXPECT_LT(constant->GetTableRange()[0], 3.0);
    EXPECT_GT(constant->GetTableRange()[1], 3.0);
}

TEST(RenderColourMap, SeriesColoursAreDistinct)
{
    for (int i = 0; i < 7; ++i) {
        for (int j = i + 1; j < 7; ++j) {
            const Rgb a = seriesColour(i), b = seriesColour(j);
            const double d = std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
            EXPECT_GT(d, 0.2) << i << " and " << j;
        }
    }
    EXPECT_EQ(seriesColour(7), seriesColour(0));
}

}  // namespace
}  // namespace keelson::render
