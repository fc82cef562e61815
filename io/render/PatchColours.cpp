#include "io/render/PatchColours.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include "io/render/Annotation.h"
#include "io/render/ScenePlan.h"
#include "io/render/SceneLayers.h"

namespace keelson::render {

namespace {

// Tol's muted scheme, reordered so that neighbouring patches of a small case (the first
// three or four) differ in lightness as well as in hue.
constexpr Rgb muted[patchPaletteSize] = {
    {0.800, 0.400, 0.467},  // rose    #CC6677
    {0.200, 0.133, 0.533},  // indigo  #332288
    {0.867, 0.800, 0.467},  // sand    #DDCC77
    {0.067, 0.467, 0.200},  // green   #117733
    {0.533, 0.800, 0.933},  // cyan    #88CCEE
    {0.533, 0.133, 0.333},  // wine    #882255
    {0.267, 0.667, 0.600},  // teal    #44AA99
    {0.600, 0.600, 0.200},  // olive   #999933
    {0.667, 0.267, 0.600},  // purple  #AA4499
};

constexpr double boxOpacity = 0.3;  // as the figures' tank walls: the water shows through
constexpr Rgb notDrawnGrey{0.75, 0.75, 0.75};

float lineWidth(double atReference, int imageHeight)
{
    return static_cast<float>(std::max(1.0, atReference * imageHeight / 1000.0));
}

// A unit square coloured `colour` by its cell scalars (the legend draws symbols by their
// scalars, its text in the text property's colour).
vtkSmartPointer<vtkPolyData> square(const Rgb& colour)
{
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(1, 1, 0);
    points->InsertNextPoint(0, 1, 0);
    vtkNew<vtkCellArray> polygon;
    const vtkIdType ids[4] = {0, 1, 2, 3};
    polygon->InsertNextCell(4, ids);
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetName("colour");
    rgb->SetNumberOfComponents(3);
    const double c[3] = {std::round(255.0 * colour[0]), std::round(255.0 * colour[1]),
                         std::round(255.0 * colour[2])};
    rgb->InsertNextTuple(c);
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetPolys(polygon);
    data->GetCellData()->SetScalars(rgb);
    return data;
}

}  // namespace

Rgb patchColour(int patchIndex)
{
    const int i = ((patchIndex % patchPaletteSize) + patchPaletteSize) % patchPaletteSize;
    return muted[i];
}

void planColouredPatches(vtkPolyData* boundary, const std::array<double, 6>& domain,
                         bool twoDimensional, const Vec3& origin, const Vec3& normal,
                         ScenePlan& plan)
{
    const std::vector<layers::PatchInfo> patches = layers::patchInfo(boundary);
    const std::vector<layers::PatchFaces> faces =
        layers::facesByPatch(boundary, static_cast<int>(patches.size()), domain);
    for (const layers::PatchInfo& patch : patches) {
        // Empty patches are the plane of a 2D mesh, wedge patches the sides of an
        // axisymmetric one: drawn, they would cover what the view is for.
        const bool drawn = patch.type != "empty" && patch.type != "wedge";
        const Rgb colour = patchColour(patch.index);
        plan.patches.push_back({patch.name, patch.type, drawn ? colour : notDrawnGrey, drawn});
        if (!drawn) continue;
        const layers::PatchFaces& f = faces[static_cast<std::size_t>(patch.index)];
        if (twoDimensional) {
            LayerLook look;
            look.colour = colour;
            look.lighting = false;
            look.lineWidth = lineWidth(patch.type == "wall" ? 4.0 : 3.0, plan.imageHeight);
            vtkSmartPointer<vtkPolyData> trace = layers::planeCut(f.onBox, origin, normal);
            if (trace->GetNumberOfCells() > 0) plan.layers.push_back({trace, look});
            vtkSmartPointer<vtkPolyData> body = layers::planeCut(f.inside, origin, normal);
            if (body->GetNumberOfCells() > 0) plan.layers.push_back({body, look});
            continue;
        }
        if (f.onBox->GetNumberOfCells() > 0) {
            LayerLook look;
            look.colour = colour;
            look.opacity = boxOpacity;
            // The box faces face outwards: culling front faces hides the near sides, which
            // would veil the water, and keeps the far sides and the bottom behind it.
            look.cullFrontFaces = true;
            look.ambient = 0.3;
            look.diffuse = 0.7;
            plan.layers.push_back({f.onBox, look});
        }
        if (f.inside->GetNumberOfCells() > 0) {
            LayerLook look;
            look.colour = colour;
            look.ambient = 0.3;
            look.diffuse = 0.7;
            plan.layers.push_back({f.inside, look});
        }
    }
}

vtkSmartPointer<vtkLegendBoxActor> makePatchLegend(const std::vector<PatchSwatch>& patches,
                                                   int imageHeight)
{
    auto legend = vtkSmartPointer<vtkLegendBoxActor>::New();
    legend->SetNumberOfEntries(static_cast<int>(patches.size()));
    std::size_t longest = 0;
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const PatchSwatch& p = patches[i];
        const std::string text = p.drawn ? p.name : p.name + " (" + p.type + ")";  // not drawn
        longest = std::max(longest, text.size());
        // The entry colour is the text's: dark, readable whatever the patch's colour.
        double textColour[3] = {0.15, 0.15, 0.15};
        legend->SetEntry(static_cast<int>(i), square(p.colour), text.c_str(), textColour);
    }
    legend->ScalarVisibilityOn();
    styleText(legend->GetEntryTextProperty(), TextRole::Label, imageHeight);
    // No background box: VTK 9.1 draws it away from the entries in a normalised-viewport
    // placement; the dark text reads on the white view and on the slice's light colours.
    legend->BorderOff();
    legend->PickableOff();
    // Sized for the label font: a line per entry, the width of the longest name (a glyph
    // is about 0.6 of the font size; the width is a fraction of a 16:10 viewport), at the
    // top left, below the title.
    const double line = 1.5 * fontSize(TextRole::Label, imageHeight) / imageHeight;
    const double height = std::min(0.8, line * static_cast<double>(patches.size()));
    const double width =
        std::min(0.45, (0.6 * static_cast<double>(longest) + 3.0) * line / 1.5 / 1.6);
    legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->SetPosition(0.01, 0.9 - height);
    legend->SetPosition2(width, height);
    return legend;
}

}  // namespace keelson::render
