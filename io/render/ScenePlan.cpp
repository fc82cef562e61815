#include "io/render/ScenePlan.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFeatureEdges.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include "io/render/DampingSurfaces.h"
#include "io/render/FieldAppearance.h"
#include "io/render/PatchColours.h"
#include "io/render/SceneLayers.h"

namespace keelson::render {

namespace {

constexpr double wallGrey = 0.55;
constexpr double tankWallOpacity = 0.3;
constexpr double lineGrey = 0.25;
// Wave damping zones: rose, apart from viridis's fields, the greys of the walls and the
// orange of the disks.
const Rgb dampingRose{0.86, 0.27, 0.47};
constexpr double dampingOpacity = 0.25;
// A free surface drawn beside the colour bar of a slice or of coloured walls
// (Planner::freeSurface), and its trace on a 2D mesh, which must read on white.
const Rgb surfacePale{0.85, 0.92, 0.98};
const Rgb traceBlue{0.15, 0.45, 0.8};

// Line widths, like fonts, follow the image height (2 px at 1000 px).
float lineWidth(double atReference, int imageHeight)
{
    return static_cast<float>(std::max(1.0, atReference * imageHeight / 1000.0));
}

std::pair<double, double> valueRange(vtkDataArray* array, bool magnitude)
{
    double range[2] = {0, 0};
    if (array != nullptr && array->GetNumberOfTuples() > 0) {
        array->GetRange(range, magnitude ? -1 : 0);
    }
    return {range[0], range[1]};
}

LayerLook plainLine(const Rgb& colour, float width)
{
    LayerLook look;
    look.colour = colour;
    look.lineWidth = width;
    look.lighting = false;
    return look;
}

struct Planner {
    vtkUnstructuredGrid* cells;
    vtkPolyData* boundary;
    const SceneOptions& options;
    ScenePlan& plan;

    void colourBar(const std::string& title, std::pair<double, double> range)
    {
        if (plan.hasColourBar) return;  // one bar: the slice's when there is one (made first)
        plan.hasColourBar = true;
        plan.colourBarTitle = title;
        plan.colourRange = range;
    }
    void slice(const Vec3& origin, const Vec3& normal, const FieldAppearance& field,
               vtkDataSet* pointAlpha, const std::string& alphaName);
    // `surfaceArray`: the point array that colours it, "" for the elevation.
    void freeSurface(vtkDataSet* pointAlpha, const std::string& alphaName,
                     const std::string& surfaceArray, const Vec3& origin, const Vec3& normal);
    void context(const Vec3& origin, const Vec3& normal);
    // The wall patches coloured by options.wallField (planned first: it takes the bar).
    void walls(const Vec3& origin, const Vec3& normal);
    void dampingZones();
};

void Planner::slice(const Vec3& origin, const Vec3& normal, const FieldAppearance& field,
                    vtkDataSet* pointAlpha, const std::string& alphaName)
{
    const std::string arrayName = layers::requireCellArray(cells, field)->GetName();
    plan.slice = layers::planeCut(pointAlpha, origin, normal);
    vtkDataArray* values = plan.slice->GetCellData()->GetArray(arrayName.c_str());
    LayerLook look;
    look.colourArray = arrayName;
    look.cellColours = true;
    look.magnitude = field.magnitude;
    look.range = options.colourRange ? *options.colourRange
                 : field.fixedRange  ? *field.fixedRange
                                     : valueRange(values, field.magnitude);
    look.ambient = 1.0;  // a slice shows values, not shading
    look.diffuse = 0.0;
    plan.layers.push_back({plan.slice, look});
    colourBar(field.label, look.range);

    // The interface on the slice, drawn white so it shows on every viridis colour.
    plan.layers.push_back({layers::isoLines(plan.slice, alphaName, 0.5, plan.frame.up),
                           plainLine({1, 1, 1}, lineWidth(3, plan.imageHeight))});

    if (options.vectors) {
        // White stands out on all but the lightest end of viridis; the arrows' size says
        // the speed, the colour under them says it too.
        vtkSmartPointer<vtkPolyData> arrows = layers::velocityArrows(
            cells, layers::requireCellArray(cells, fieldAppearance("U"))->GetName(), origin, normal,
            std::clamp(plan.imageHeight / 30, 8, 40));  // an arrow per ~30 pixels
        LayerLook arrowLook;
        arrowLook.colour = {1, 1, 1};
        arrowLook.lighting = false;
        plan.layers.push_back({arrows, arrowLook});
    }
}

void Planner::freeSurface(vtkDataSet* pointAlpha, const std::string& alphaName,
                          const std::string& surfaceArray, const Vec3& origin, const Vec3& normal)
{
    plan.freeSurface = layers::isoSurface(pointAlpha, alphaName, options.isoValue, plan.frame.up);
    // The field that colours the surface; none for the elevation.
    std::optional<FieldAppearance> field;
    if (!surfaceArray.empty()) field = fieldAppearance(options.surfaceField);
    auto range = valueRange(plan.freeSurface->GetPointData()->GetArray("elevation"), false);
    if (plan.freeSurface->GetNumberOfPoints() == 0) {
        // No interface in the domain: colour the (empty) layer over the domain's height.
        const auto& b = plan.bounds;
        range = {plan.frame.up.dot(Vec3(b[0], b[2], b[4])), plan.frame.up.dot(Vec3(b[1], b[3], b[5]))};
        if (range.first > range.second) std::swap(range.first, range.second);
    }
    // A surface at rest is flat to rounding: its own range (a few 1e-9 m) would print the
    // colour bar's labels to nine digits. It gets a span of a thousandth of the domain's
    // height, centred on a multiple of that span (so on 0 for a surface at z = 0).
    const auto& b = plan.bounds;
    const double height = std::abs(plan.frame.up.dot(Vec3(b[1] - b[0], b[3] - b[2], b[5] - b[4])));
    const double leastSpan = 1e-3 * height;
    if (range.second - range.first < leastSpan && leastSpan > 0) {
        const double centre =
            leastSpan * std::round(0.5 * (range.first + range.second) / leastSpan);
        range = {centre - 0.5 * leastSpan, centre + 0.5 * leastSpan};
    }
    if (field) {
        range = field->fixedRange
                    ? *field->fixedRange
                    : valueRange(plan.freeSurface->GetPointData()->GetArray(surfaceArray.c_str()),
                                 field->magnitude);
    }
    if (options.colourRange) range = *options.colourRange;
    // With a slice (or coloured walls) the colour bar is theirs: a surface coloured by its
    // own map beside it would read as values of their field (a flat surface at rest,
    // mid-map teal, as alpha 0.5). It is drawn plain, in a pale blue that is neither on
    // viridis nor among the patch colours.
    const bool plain = plan.hasColourBar;
    LayerLook look;
    if (plain) {
        look.colour = surfacePale;
    } else {
        look.colourArray = field ? surfaceArray : std::string("elevation");
        look.magnitude = field && field->magnitude;
        look.range = range;
    }
    // Mostly ambient, so shading shows the shape without darkening the colours (which
    // carry the elevation) far from the map's.
    look.ambient = 0.45;
    look.diffuse = 0.55;
    look.specular = 0.15;
    look.specularPower = 40;
    plan.layers.push_back({plan.freeSurface, look});
    // A slice draws the alpha = 0.5 line itself.
    const bool traceOnSlice = !options.sliceField.empty() && options.isoValue == 0.5;
    if (plan.twoDimensional && !traceOnSlice) {
        // Seen along its thickness a 2D mesh's iso-surface is edge-on; its trace on the
        // mid-plane shows where it is (plain, in a blue that reads on white).
        LayerLook traceLook;
        traceLook.colour = plain ? traceBlue : look.colour;
        traceLook.colourArray = look.colourArray;
        traceLook.magnitude = look.magnitude;
        traceLook.range = look.range;
        traceLook.lineWidth = lineWidth(4, plan.imageHeight);
        traceLook.lighting = false;
        plan.layers.push_back({layers::isoLines(layers::planeCut(pointAlpha, origin, normal),
                                                alphaName, options.isoValue, plan.frame.up),
                               traceLook});
    }
    colourBar(field ? field->label : elevationLabel(), range);
}

void Planner::walls(const Vec3& origin, const Vec3& normal)
{
    const std::string& name = options.wallField;
    if (!options.sliceField.empty()) {
        throw std::invalid_argument("Scene: walls coloured by '" + name + "' and a slice of '" +
                                    options.sliceField + "' would share the one colour bar");
    }
    const bool stress = name == "wallShearStress";
    if (!stress && name != "yPlus") {
        throw std::invalid_argument("Scene: unknown wall field '" + name +
                                    "' (valid: yPlus, wallShearStress)");
    }
    if (boundary == nullptr || boundary->GetCellData()->GetArray(name.c_str()) == nullptr) {
        throw std::invalid_argument("Scene: the results' boundary has no '" + name +
                                    "' (Keelson runs write it on the wall patches)");
    }
    std::vector<int> wallPatches;
    for (const layers::PatchInfo& patch : layers::patchInfo(boundary)) {
        if (patch.type == "wall") wallPatches.push_back(patch.index);
    }
    LayerLook look;
    look.colourArray = name;
    look.cellColours = true;
    look.magnitude = stress;
    look.ambient = 0.35;
    look.diffuse = 0.65;
    std::pair<double, double> range{0.0, 0.0};
    bool first = true;
    const auto widen = [&](vtkPolyData* data) {
        vtkDataArray* values = data->GetCellData()->GetArray(name.c_str());
        if (values == nullptr || values->GetNumberOfTuples() == 0) return;
        const auto r = valueRange(values, stress);
        range =
            first ? r : std::pair{std::min(range.first, r.first), std::max(range.second, r.second)};
        first = false;
    };
    std::vector<vtkSmartPointer<vtkPolyData>> drawn;
    if (plan.twoDimensional) {
        // Edge-on in 2D: the walls' traces on the mid-plane, drawn thick.
        look.lighting = false;
        look.lineWidth = lineWidth(6, plan.imageHeight);
        drawn.push_back(layers::planeCut(
            layers::selectPatches(boundary, wallPatches, layers::FacePlacement::Any, {}, name),
            origin, normal));
    } else {
        drawn.push_back(layers::selectPatches(
            boundary, wallPatches, layers::FacePlacement::InsideDomain, plan.bounds, name));
        drawn.push_back(layers::selectPatches(
            boundary, wallPatches, layers::FacePlacement::OnDomainBox, plan.bounds, name));
    }
    for (const auto& data : drawn) widen(data);
    look.range = options.colourRange ? *options.colourRange : range;
    for (std::size_t i = 0; i < drawn.size(); ++i) {
        LayerLook layerLook = look;
        // Tank walls face outwards: culling front faces hides the near ones.
        layerLook.cullFrontFaces = !plan.twoDimensional && i == 1;
        plan.layers.push_back({drawn[i], layerLook});
    }
    colourBar(stress ? "|\u03c4_w| [Pa]" : "y+ [-]", look.range);
}

void Planner::context(const Vec3& origin, const Vec3& normal)
{
    if (options.patchColours) {
        planColouredPatches(boundary, plan.bounds, plan.twoDimensional, origin, normal, plan);
        plan.patchLegend = options.patchLegend && !plan.patches.empty();
    } else {
        std::vector<int> walls, others;
        for (const layers::PatchInfo& patch : layers::patchInfo(boundary)) {
            if (patch.type == "wall") {
                // Drawn coloured by their field instead (Planner::walls).
                if (options.wallField.empty()) walls.push_back(patch.index);
            } else if (patch.type != "empty" && patch.type != "wedge") {
                others.push_back(patch.index);
            }
        }
        if (plan.twoDimensional) {
            // The patches' traces on the mid-plane: walls dark and thick, open boundaries thin.
            for (const auto& [patches, grey, width] :
                 {std::tuple{walls, lineGrey, 3.0}, std::tuple{others, 0.6, 1.5}}) {
                if (patches.empty()) continue;
                plan.layers.push_back(
                    {layers::planeCut(layers::selectPatches(boundary, patches), origin, normal),
                     plainLine({grey, grey, grey}, lineWidth(width, plan.imageHeight))});
            }
            return;
        }
        if (!walls.empty()) {
            LayerLook tank;
            tank.colour = {wallGrey, wallGrey, wallGrey};
            tank.opacity = tankWallOpacity;
            // Tank walls face outwards: culling front faces hides the near walls, which
            // would veil the water, and keeps the far walls and the bottom behind it.
            tank.cullFrontFaces = true;
            plan.layers.push_back({layers::selectPatches(boundary, walls,
                                                         layers::FacePlacement::OnDomainBox,
                                                         plan.bounds),
                                   tank});
            LayerLook bodies;
            bodies.colour = {0.8, 0.8, 0.8};
            plan.layers.push_back({layers::selectPatches(boundary, walls,
                                                         layers::FacePlacement::InsideDomain,
                                                         plan.bounds),
                                   bodies});
        }
    }
    if (plan.twoDimensional) return;
    vtkNew<vtkOutlineSource> outline;
    outline->SetBounds(plan.bounds.data());
    outline->Update();
    LayerLook box = plainLine({lineGrey, lineGrey, lineGrey}, lineWidth(1.5, plan.imageHeight));
    box.pickable = false;
    plan.layers.push_back({outline->GetOutput(), box});
}

// Where the zones begin, translucent, with the surfaces' edges drawn as lines: a 2D mesh
// seen from the side shows a planar zone's surface edge-on, as its edge alone.
void Planner::dampingZones()
{
    plan.dampingSurfaces = dampingSurfaces(options.dampingZones, plan.bounds);
    if (plan.dampingSurfaces->GetNumberOfCells() == 0) {
        plan.dampingSurfaces = nullptr;
        return;
    }
    LayerLook surface;
    surface.colour = dampingRose;
    surface.opacity = dampingOpacity;
    surface.pickable = false;
    plan.layers.push_back({plan.dampingSurfaces, surface});
    vtkNew<vtkFeatureEdges> edges;
    edges->SetInputData(plan.dampingSurfaces);
    edges->BoundaryEdgesOn();
    edges->FeatureEdgesOff();
    edges->NonManifoldEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    LayerLook edgeLook = plainLine(dampingRose, lineWidth(2, plan.imageHeight));
    edgeLook.pickable = false;
    plan.layers.push_back({edges->GetOutput(), edgeLook});
}

}  // namespace

std::shared_ptr<const ScenePlan> planScene(vtkUnstructuredGrid* cells, vtkPolyData* boundary,
                                           const SceneOptions& options, int imageHeight)
{
    auto result = std::make_shared<ScenePlan>();
    ScenePlan& plan = *result;
    plan.imageHeight = std::max(1, imageHeight);
    const bool hasCells = cells != nullptr && cells->GetNumberOfCells() > 0;
    const std::optional<std::array<double, 6>> shipBox = shipBounds(options.ship);
    if (!hasCells && !shipBox) {
        throw std::invalid_argument("Scene: the result has no cells to draw");
    }
    if (hasCells) {
        cells->GetBounds(plan.bounds.data());
    } else {
        plan.bounds = *shipBox;
    }
    plan.viewBounds = plan.bounds;
    if (shipBox) {
        for (int i = 0; i < 3; ++i) {
            plan.viewBounds[2 * i] = std::min(plan.viewBounds[2 * i], (*shipBox)[2 * i]);
            plan.viewBounds[2 * i + 1] = std::max(plan.viewBounds[2 * i + 1], (*shipBox)[2 * i + 1]);
        }
    }
    const std::optional<Vec3> thickness =
        hasCells ? layers::thicknessDirection(boundary) : std::nullopt;
    plan.twoDimensional = thickness.has_value();
    const Vec3 gravity = options.gravity ? *options.gravity
                                         : (hasCells ? layers::storedGravity(cells) : std::nullopt)
                                               .value_or(Vec3(0, 0, -9.81));
    plan.frame = cameraFrame(gravity, thickness);

    const auto& b = plan.bounds;
    const Vec3 origin = options.sliceOrigin
                            ? *options.sliceOrigin
                            : Vec3(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    Vec3 normal = options.sliceNormal ? *options.sliceNormal : plan.frame.transverse;
    if (!(normal.norm() > 0)) throw std::invalid_argument("Scene: the slice normal is zero");
    normal.normalize();

    Planner planner{cells, boundary, options, plan};
    const bool needAlpha = hasCells && (options.freeSurface || !options.sliceField.empty());
    vtkSmartPointer<vtkDataSet> pointAlpha;
    std::string alphaName, surfaceArray;
    if (needAlpha) {
        alphaName = layers::requireCellArray(cells, fieldAppearance("alpha"))->GetName();
        std::vector<std::string> arrays{alphaName};
        // The surface's field colours it only while the colour bar is the surface's: with a
        // slice or coloured walls it is drawn plain, and its field is not interpolated.
        const bool surfaceHasTheBar = options.sliceField.empty() && options.wallField.empty();
        if (options.freeSurface && !options.surfaceField.empty() && surfaceHasTheBar) {
            surfaceArray =
                layers::requireCellArray(cells, fieldAppearance(options.surfaceField))->GetName();
            arrays.push_back(surfaceArray);
        }
        pointAlpha = layers::withPointData(cells, arrays);
    }
    if (hasCells && !options.wallField.empty()) planner.walls(origin, normal);
    if (needAlpha && !options.sliceField.empty()) {
        planner.slice(origin, normal, fieldAppearance(options.sliceField), pointAlpha, alphaName);
    }
    if (needAlpha && options.freeSurface) {
        planner.freeSurface(pointAlpha, alphaName, surfaceArray, origin, normal);
    }
    if (hasCells && options.patches) planner.context(origin, normal);
    if (hasCells && !options.dampingZones.empty()) planner.dampingZones();
    plan.ship = options.ship;
    plan.shipLineWidth = lineWidth(1.5, plan.imageHeight);
    if (!options.disks.empty()) {
        plan.disks = layers::diskAnnuli(options.disks);
    }
    plan.title = options.title;
    return result;
}

}  // namespace keelson::render
