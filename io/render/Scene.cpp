#include "io/render/Scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkUnstructuredGrid.h>

#include "io/render/Annotation.h"
#include "io/render/ColourMap.h"
#include "io/render/FieldAppearance.h"
#include "io/render/SceneLayers.h"

namespace keelson::render {

namespace {

constexpr double wallGrey = 0.55;
constexpr double tankWallOpacity = 0.3;
constexpr double lineGrey = 0.25;

// Line widths, like fonts, follow the image height (2 px at 1000 px).
float lineWidth(double atReference, int imageHeight)
{
    return static_cast<float>(std::max(1.0, atReference * imageHeight / 1000.0));
}

vtkSmartPointer<vtkActor> surfaceActor(vtkPolyData* data)
{
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

vtkSmartPointer<vtkActor> colouredActor(vtkPolyData* data, vtkLookupTable* colours,
                                        const std::string& arrayName, bool cellData, bool magnitude)
{
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->ScalarVisibilityOn();
    mapper->SetScalarMode(cellData ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA
                                   : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
    mapper->SelectColorArray(arrayName.c_str());
    if (magnitude) colours->SetVectorModeToMagnitude();
    mapper->SetLookupTable(colours);
    mapper->UseLookupTableScalarRangeOn();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

std::pair<double, double> valueRange(vtkDataArray* array, bool magnitude)
{
    double range[2] = {0, 0};
    if (array != nullptr && array->GetNumberOfTuples() > 0) {
        array->GetRange(range, magnitude ? -1 : 0);
    }
    return {range[0], range[1]};
}

}  // namespace

struct Scene::Impl {
    vtkSmartPointer<vtkRenderer> renderer;
    vtkSmartPointer<vtkUnstructuredGrid> cells;
    vtkSmartPointer<vtkPolyData> boundary;
    SceneOptions options;
    int imageHeight = 1000;

    std::vector<vtkSmartPointer<vtkProp>> props;
    vtkSmartPointer<vtkPolyData> freeSurface;
    vtkSmartPointer<vtkPolyData> slice;
    vtkSmartPointer<vtkPolyData> disks;
    CameraFrame frame;
    bool twoDimensional = false;
    bool hasColourBar = false;
    std::string barTitle;
    std::pair<double, double> barRange{0, 0};
    std::array<double, 6> bounds{0, 1, 0, 1, 0, 1};      // the cells'
    std::array<double, 6> viewBounds{0, 1, 0, 1, 0, 1};  // with the ship geometry
    int shipActors = 0;

    void add(vtkProp* prop)
    {
        renderer->AddViewProp(prop);
        props.emplace_back(prop);
    }

    void clear()
    {
        for (const auto& prop : props) renderer->RemoveViewProp(prop);
        props.clear();
        freeSurface = nullptr;
        slice = nullptr;
        disks = nullptr;
        shipActors = 0;
        hasColourBar = false;
        barTitle.clear();
        barRange = {0, 0};
    }

    void addColourBar(vtkLookupTable* colours, const std::string& title)
    {
        if (hasColourBar) return;  // one bar: the slice's when there is one (built first)
        ColourBar bar = makeColourBar(colours, title, imageHeight);
        add(bar.bar);
        add(bar.title);
        hasColourBar = true;
        barTitle = title;
        barRange = {colours->GetTableRange()[0], colours->GetTableRange()[1]};
    }

    void buildSlice(const Vec3& origin, const Vec3& normal, const FieldAppearance& field,
                    vtkDataSet* pointAlpha, const std::string& alphaName);
    void buildFreeSurface(vtkDataSet* pointAlpha, const std::string& alphaName, const Vec3& origin,
                          const Vec3& normal);
    void buildContext(const Vec3& origin, const Vec3& normal);
};

void Scene::Impl::buildSlice(const Vec3& origin, const Vec3& normal, const FieldAppearance& field,
                             vtkDataSet* pointAlpha, const std::string& alphaName)
{
    const std::string arrayName = layers::requireCellArray(cells, field)->GetName();
    slice = layers::planeCut(pointAlpha, origin, normal);
    vtkDataArray* values = slice->GetCellData()->GetArray(arrayName.c_str());
    const auto range = field.fixedRange ? *field.fixedRange : valueRange(values, field.magnitude);
    vtkSmartPointer<vtkLookupTable> colours = makeViridisLookupTable(range.first, range.second);
    vtkSmartPointer<vtkActor> actor =
        colouredActor(slice, colours, arrayName, true, field.magnitude);
    actor->GetProperty()->SetAmbient(1.0);  // a slice shows values, not shading
    actor->GetProperty()->SetDiffuse(0.0);
    add(actor);
    addColourBar(colours, field.label);

    // The interface on the slice, drawn white so it shows on every viridis colour.
    vtkSmartPointer<vtkPolyData> interface = layers::isoLines(slice, alphaName, 0.5, frame.up);
    vtkSmartPointer<vtkActor> line = surfaceActor(interface);
    line->GetProperty()->SetColor(1, 1, 1);
    line->GetProperty()->SetLineWidth(lineWidth(3, imageHeight));
    line->GetProperty()->SetLighting(false);
    add(line);

    if (options.vectors) {
        // White stands out on all but the lightest end of viridis; the arrows' size says
        // the speed, the colour under them says it too.
        vtkSmartPointer<vtkPolyData> arrows = layers::velocityArrows(
            cells, layers::requireCellArray(cells, fieldAppearance("U"))->GetName(), origin, normal,
            std::clamp(imageHeight / 30, 8, 40));  // an arrow per ~30 pixels
        vtkSmartPointer<vtkActor> arrowActor = surfaceActor(arrows);
        arrowActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
        arrowActor->GetProperty()->SetLighting(false);
        add(arrowActor);
    }
}

void Scene::Impl::buildFreeSurface(vtkDataSet* pointAlpha, const std::string& alphaName,
                                   const Vec3& origin, const Vec3& normal)
{
    freeSurface = layers::isoSurface(pointAlpha, alphaName, 0.5, frame.up);
    vtkSmartPointer<vtkPolyData> trace;
    if (twoDimensional) {
        // Seen along its thickness a 2D mesh's iso-surface is edge-on; its trace on the
        // mid-plane shows where it is.
        trace = layers::isoLines(layers::planeCut(pointAlpha, origin, normal), alphaName, 0.5,
                                 frame.up);
    }
    auto range = valueRange(freeSurface->GetPointData()->GetArray("elevation"), false);
    if (freeSurface->GetNumberOfPoints() == 0) {
        // No interface in the domain: colour the (empty) layer over the domain's height.
        range = {frame.up.dot(Vec3(bounds[0], bounds[2], bounds[4])),
                 frame.up.dot(Vec3(bounds[1], bounds[3], bounds[5]))};
        if (range.first > range.second) std::swap(range.first, range.second);
    }
    vtkSmartPointer<vtkLookupTable> colours = makeViridisLookupTable(range.first, range.second);
    vtkSmartPointer<vtkActor> actor =
        colouredActor(freeSurface, colours, "elevation", false, false);
    // Mostly ambient, so shading shows the shape without darkening the colours (which
    // carry the elevation) far from the map's.
    actor->GetProperty()->SetAmbient(0.45);
    actor->GetProperty()->SetDiffuse(0.55);
    actor->GetProperty()->SetSpecular(0.15);
    actor->GetProperty()->SetSpecularPower(40);
    add(actor);
    if (trace) {
        vtkSmartPointer<vtkActor> line = colouredActor(trace, colours, "elevation", false, false);
        line->GetProperty()->SetLineWidth(lineWidth(4, imageHeight));
        line->GetProperty()->SetLighting(false);
        add(line);
    }
    addColourBar(colours, elevationLabel());
}

void Scene::Impl::buildContext(const Vec3& origin, const Vec3& normal)
{
    std::vector<int> walls, others;
    for (const layers::PatchInfo& patch : layers::patchInfo(boundary)) {
        if (patch.type == "wall")
            walls.push_back(patch.index);
        else if (patch.type != "empty" && patch.type != "wedge")
            others.push_back(patch.index);
    }
    if (twoDimensional) {
        // The patches' traces on the mid-plane: walls dark and thick, open boundaries thin.
        for (const auto& [patches, grey, width] :
             {std::tuple{walls, lineGrey, 3.0}, std::tuple{others, 0.6, 1.5}}) {
            if (patches.empty()) continue;
            vtkSmartPointer<vtkPolyData> trace =
                layers::planeCut(layers::selectPatches(boundary, patches), origin, normal);
            vtkSmartPointer<vtkActor> actor = surfaceActor(trace);
            actor->GetProperty()->SetColor(grey, grey, grey);
            actor->GetProperty()->SetLineWidth(lineWidth(width, imageHeight));
            actor->GetProperty()->SetLighting(false);
            add(actor);
        }
        return;
    }
    if (!walls.empty()) {
        vtkSmartPointer<vtkActor> tank = surfaceActor(
            layers::selectPatches(boundary, walls, layers::FacePlacement::OnDomainBox, bounds));
        tank->GetProperty()->SetColor(wallGrey, wallGrey, wallGrey);
        tank->GetProperty()->SetOpacity(tankWallOpacity);
        // Tank walls face outwards: culling front faces hides the near walls, which would
        // veil the water, and keeps the far walls and the bottom behind it.
        tank->GetProperty()->FrontfaceCullingOn();
        add(tank);
        vtkSmartPointer<vtkActor> bodies = surfaceActor(
            layers::selectPatches(boundary, walls, layers::FacePlacement::InsideDomain, bounds));
        bodies->GetProperty()->SetColor(0.8, 0.8, 0.8);
        add(bodies);
    }
    vtkNew<vtkOutlineSource> outline;
    outline->SetBounds(bounds.data());
    outline->Update();
    vtkSmartPointer<vtkActor> box = surfaceActor(outline->GetOutput());
    box->GetProperty()->SetColor(lineGrey, lineGrey, lineGrey);
    box->GetProperty()->SetLineWidth(lineWidth(1.5, imageHeight));
    box->GetProperty()->SetLighting(false);
    add(box);
}

Scene::Scene(vtkRenderer* renderer) : impl_(std::make_unique<Impl>())
{
    if (renderer == nullptr) throw std::invalid_argument("Scene: the renderer is null");
    impl_->renderer = renderer;
    // Lines drawn on a slice lie in its plane; polygon offset pushes the polygons back so
    // the lines win the depth test (VTK's global setting; ParaView uses the same).
    vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
}

Scene::~Scene()
{
    impl_->clear();
}

void Scene::setData(vtkUnstructuredGrid* cells, vtkPolyData* boundary)
{
    impl_->cells = cells;
    impl_->boundary = boundary;
}

void Scene::setOptions(SceneOptions options)
{
    impl_->options = std::move(options);
}

void Scene::setImageHeight(int pixels)
{
    impl_->imageHeight = std::max(1, pixels);
}

void Scene::build()
{
    Impl& s = *impl_;
    s.clear();
    const bool hasCells = s.cells && s.cells->GetNumberOfCells() > 0;
    const std::optional<std::array<double, 6>> shipBox = shipBounds(s.options.ship);
    if (!hasCells && !shipBox) {
        throw std::invalid_argument("Scene: the result has no cells to draw");
    }
    if (hasCells) {
        s.cells->GetBounds(s.bounds.data());
    } else {
        s.bounds = *shipBox;
    }
    s.viewBounds = s.bounds;
    if (shipBox) {
        for (int i = 0; i < 3; ++i) {
            s.viewBounds[2 * i] = std::min(s.viewBounds[2 * i], (*shipBox)[2 * i]);
            s.viewBounds[2 * i + 1] = std::max(s.viewBounds[2 * i + 1], (*shipBox)[2 * i + 1]);
        }
    }
    const std::optional<Vec3> thickness =
        hasCells ? layers::thicknessDirection(s.boundary) : std::nullopt;
    s.twoDimensional = thickness.has_value();
    const Vec3 gravity =
        s.options.gravity ? *s.options.gravity
                          : (hasCells ? layers::storedGravity(s.cells) : std::nullopt)
                                .value_or(Vec3(0, 0, -9.81));
    s.frame = cameraFrame(gravity, thickness);

    const Vec3 origin = s.options.sliceOrigin ? *s.options.sliceOrigin
                                              : Vec3(0.5 * (s.bounds[0] + s.bounds[1]),
                                                     0.5 * (s.bounds[2] + s.bounds[3]),
                                                     0.5 * (s.bounds[4] + s.bounds[5]));
    Vec3 normal = s.options.sliceNormal ? *s.options.sliceNormal : s.frame.transverse;
    if (!(normal.norm() > 0)) throw std::invalid_argument("Scene: the slice normal is zero");
    normal.normalize();

    const bool needAlpha = hasCells && (s.options.freeSurface || !s.options.sliceField.empty());
    vtkSmartPointer<vtkDataSet> pointAlpha;
    std::string alphaName;
    if (needAlpha) {
        alphaName = layers::requireCellArray(s.cells, fieldAppearance("alpha"))->GetName();
        pointAlpha = layers::withPointData(s.cells, alphaName);
    }
    if (needAlpha && !s.options.sliceField.empty()) {
        s.buildSlice(origin, normal, fieldAppearance(s.options.sliceField), pointAlpha, alphaName);
    }
    if (needAlpha && s.options.freeSurface) {
        s.buildFreeSurface(pointAlpha, alphaName, origin, normal);
    }
    if (hasCells && s.options.patches) s.buildContext(origin, normal);
    for (const vtkSmartPointer<vtkProp>& prop :
         shipActors(s.options.ship, lineWidth(1.5, s.imageHeight))) {
        s.add(prop);
        ++s.shipActors;
    }
    if (!s.options.disks.empty()) {
        s.disks = layers::diskAnnuli(s.options.disks);
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(s.disks);
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        actor->GetProperty()->SetColor(0.93, 0.49, 0.13);
        actor->GetProperty()->SetOpacity(0.8);
        s.add(actor);
    }
    if (!s.options.title.empty()) s.add(makeTitle(s.options.title, s.imageHeight));
}

void Scene::setCamera(CameraPreset preset)
{
    Impl& s = *impl_;
    double aspect = 1.6;
    if (s.renderer->GetRenderWindow() != nullptr) {
        const int* size = s.renderer->GetSize();
        if (size[0] > 0 && size[1] > 0) aspect = double(size[0]) / size[1];
    }
    placeCamera(s.renderer->GetActiveCamera(), preset, s.frame, s.viewBounds, aspect,
                dataRegion(s.hasColourBar));
}

bool Scene::isTwoDimensional() const
{
    return impl_->twoDimensional;
}
const CameraFrame& Scene::frame() const
{
    return impl_->frame;
}
vtkPolyData* Scene::freeSurface() const
{
    return impl_->freeSurface;
}
vtkPolyData* Scene::slice() const
{
    return impl_->slice;
}
vtkPolyData* Scene::disks() const
{
    return impl_->disks;
}
const std::array<double, 6>& Scene::viewBounds() const
{
    return impl_->viewBounds;
}
int Scene::shipActorCount() const
{
    return impl_->shipActors;
}
const std::string& Scene::colourBarTitle() const
{
    return impl_->barTitle;
}
std::pair<double, double> Scene::colourRange() const
{
    return impl_->barRange;
}

}  // namespace keelson::render
