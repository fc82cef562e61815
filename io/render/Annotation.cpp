#include "io/render/Annotation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace keelson::render {

namespace {
constexpr double textGrey = 0.1;
constexpr const char* dejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* dejaVuSansBold = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
// Colour bar geometry in normalised viewport coordinates.
constexpr double barLeft = 0.885;
constexpr double barWidth = 0.03;
constexpr double barBottom = 0.08;
constexpr double barHeight = 0.72;
}  // namespace

int fontSize(TextRole role, int imageHeight)
{
    double atReference = 0;
    switch (role) {
        case TextRole::Title:
            atReference = 34;
            break;
        case TextRole::Label:
            atReference = 26;
            break;
        case TextRole::TickLabel:
            atReference = 22;
            break;
    }
    return std::max(10, static_cast<int>(std::lround(atReference * imageHeight / 1000.0)));
}

void styleText(vtkTextProperty* text, TextRole role, int imageHeight)
{
    // DejaVu Sans (Debian's fonts-dejavu-core) has the glyphs figures need (brackets of
    // units, Greek letters, superscripts); VTK's built-in Arial draws '[' as '(' and has
    // no Greek, so it is only the fallback.
    const char* fontFile = role == TextRole::Title ? dejaVuSansBold : dejaVuSans;
    if (std::filesystem::exists(fontFile)) {
        text->SetFontFamily(VTK_FONT_FILE);
        text->SetFontFile(fontFile);
    } else {
        text->SetFontFamilyToArial();
    }
    text->SetFontSize(fontSize(role, imageHeight));
    text->SetColor(textGrey, textGrey, textGrey);
    text->SetBold(role == TextRole::Title);
    text->SetItalic(false);
    text->SetShadow(false);
}

bool figureFontInstalled()
{
    return std::filesystem::exists(dejaVuSans) && std::filesystem::exists(dejaVuSansBold);
}

ViewRegion dataRegion(bool withColourBar)
{
    ViewRegion region;
    region.xMin = 0.03;
    region.xMax = withColourBar ? barLeft - 0.06 : 0.97;
    region.yMin = 0.04;
    // Below the colour bar's title, so that title may be wider than the bar's column.
    region.yMax = 0.85;
    region.alignRight = withColourBar;
    return region;
}

vtkSmartPointer<vtkTextActor> makeTitle(const std::string& text, int imageHeight)
{
    auto title = vtkSmartPointer<vtkTextActor>::New();
    title->SetInput(text.c_str());
    styleText(title->GetTextProperty(), TextRole::Title, imageHeight);
    title->GetTextProperty()->SetJustificationToCentered();
    title->GetTextProperty()->SetVerticalJustificationToTop();
    title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    title->SetPosition(0.5, 0.975);
    return title;
}

ColourBar makeColourBar(vtkScalarsToColors* colours, const std::string& title, int imageHeight)
{
    ColourBar result;
    result.bar = vtkSmartPointer<vtkScalarBarActor>::New();
    vtkScalarBarActor* bar = result.bar;
    bar->SetLookupTable(colours);
    bar->SetOrientationToVertical();
    bar->UnconstrainedFontSizeOn();
    const double* range = colours->GetRange();
    vtkNew<vtkDoubleArray> ticks;
    for (double t : niceTicks(range[0], range[1])) ticks->InsertNextValue(t);
    bar->SetCustomLabels(ticks);
    bar->UseCustomLabelsOn();
    bar->SetLabelFormat("%g");
    bar->SetTextPositionToSucceedScalarBar();
    bar->DrawFrameOff();
    bar->DrawBackgroundOff();
    styleText(bar->GetLabelTextProperty(), TextRole::TickLabel, imageHeight);
    bar->GetLabelTextProperty()->SetJustificationToLeft();
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    // The actor's box holds the bar and its labels; the bar takes barWidth of it.
    bar->SetWidth(0.97 - barLeft);
    bar->SetHeight(barHeight);
    bar->SetBarRatio(barWidth / (0.97 - barLeft));
    bar->SetMaximumWidthInPixels(100000);
    bar->SetMaximumHeightInPixels(100000);

    result.title = vtkSmartPointer<vtkTextActor>::New();
    result.title->SetInput(title.c_str());
    styleText(result.title->GetTextProperty(), TextRole::Label, imageHeight);
    result.title->GetTextProperty()->SetJustificationToRight();
    result.title->GetTextProperty()->SetVerticalJustificationToBottom();
    result.title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    placeColourBar(result, 0.0);
    return result;
}

void placeColourBar(const ColourBar& bar, double offset)
{
    bar.bar->SetPosition(barLeft + offset, barBottom);
    bar.title->SetPosition(0.985 + offset, 0.86);
}

std::string formatTime(double seconds)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", seconds);
    return text;
}

std::vector<double> niceTicks(double low, double high, int target)
{
    std::vector<double> ticks;
    if (!std::isfinite(low) || !std::isfinite(high)) return ticks;
    if (high < low) std::swap(low, high);
    if (!(high > low)) return {low};
    // Of the round steps near (high - low) / target, the one whose count of ticks is nearest
    // the target.
    const double power = std::pow(10.0, std::floor(std::log10((high - low) / std::max(target, 1))));
    const auto count = [&](double step) {
        return static_cast<int>(std::floor(high / step + 1e-9) - std::ceil(low / step - 1e-9)) + 1;
    };
    double step = power;
    for (double candidate : {0.5 * power, power, 2 * power, 5 * power, 10 * power}) {
        if (std::abs(count(candidate) - target) < std::abs(count(step) - target)) step = candidate;
    }
    const double tolerance = 1e-9 * step;
    for (double k = std::ceil((low - tolerance) / step); k * step <= high + tolerance; k += 1) {
        const double t = k * step;
        ticks.push_back(std::abs(t) < tolerance ? 0.0 : t);
    }
    return ticks;
}

}  // namespace keelson::render
