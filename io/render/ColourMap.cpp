#include "io/render/ColourMap.h"

#include <algorithm>
#include <cmath>

#include <vtkLookupTable.h>

namespace keelson::render {

namespace {

// matplotlib's _viridis_data at indices 0, 16, 32, ..., 240 and 255.
constexpr int viridisSamples = 17;
constexpr double viridisTable[viridisSamples][3] = {
    {0.267004, 0.004874, 0.329415}, {0.282327, 0.094955, 0.417331}, {0.278826, 0.175490, 0.483397},
    {0.258965, 0.251537, 0.524736}, {0.229739, 0.322361, 0.545706}, {0.199430, 0.387607, 0.554642},
    {0.172719, 0.448791, 0.557885}, {0.149039, 0.508051, 0.557250}, {0.127568, 0.566949, 0.550556},
    {0.120638, 0.625828, 0.533488}, {0.157851, 0.683765, 0.501686}, {0.246070, 0.738910, 0.452024},
    {0.369214, 0.788888, 0.382914}, {0.515992, 0.831158, 0.294279}, {0.678489, 0.863742, 0.189503},
    {0.845561, 0.887322, 0.099702}, {0.993248, 0.906157, 0.143936}};

double viridisPosition(int sample)
{
    return sample == viridisSamples - 1 ? 1.0 : sample * 16.0 / 255.0;
}

// Okabe, M. & Ito, K. (2008) "Color Universal Design": blue, vermillion, bluish green,
// reddish purple, orange, sky blue, yellow.
// Ordered so the first curves have the most contrast on white; yellow comes last.
constexpr double okabeIto[7][3] = {
    {0.000, 0.447, 0.698}, {0.835, 0.369, 0.000}, {0.000, 0.620, 0.451}, {0.800, 0.475, 0.655},
    {0.902, 0.624, 0.000}, {0.337, 0.706, 0.914}, {0.941, 0.894, 0.259}};

}  // namespace

Rgb viridis(double t)
{
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    int upper = 1;
    while (upper < viridisSamples - 1 && viridisPosition(upper) < t) ++upper;
    const double t0 = viridisPosition(upper - 1);
    const double t1 = viridisPosition(upper);
    const double w = (t - t0) / (t1 - t0);
    Rgb colour{};
    for (int c = 0; c < 3; ++c) {
        colour[c] = (1 - w) * viridisTable[upper - 1][c] + w * viridisTable[upper][c];
    }
    return colour;
}

vtkSmartPointer<vtkLookupTable> makeViridisLookupTable(double minimum, double maximum)
{
    if (!(maximum > minimum)) {
        const double half = std::max(1e-12, 1e-6 * std::abs(minimum));
        minimum -= half;
        maximum += half;
    }
    auto table = vtkSmartPointer<vtkLookupTable>::New();
    constexpr int n = 256;
    table->SetNumberOfTableValues(n);
    for (int i = 0; i < n; ++i) {
        const Rgb c = viridis(i / double(n - 1));
        table->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
    table->SetTableRange(minimum, maximum);
    table->SetNanColor(0.6, 0.6, 0.6, 1.0);
    table->Build();
    return table;
}

Rgb seriesColour(int index)
{
    const int i = ((index % 7) + 7) % 7;
    return {okabeIto[i][0], okabeIto[i][1], okabeIto[i][2]};
}

}  // namespace keelson::render
