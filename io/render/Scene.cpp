#include "io/render/Scene.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkNew.h>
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
#include "io/render/PatchColours.h"
#include "io/render/ScenePlan.h"

namespace keelson::render {

namespace {

vtkSmartPointer<vtkActor> layerActor(const PlannedLayer& layer)
{
    const LayerLook& look = layer.look;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(layer.data);
    if (look.colourArray.empty()) {
        mapper->ScalarVisibilityOff();
    } else {
        vtkSmartPointer<vtkLookupTable> colours =
            makeViridisLookupTable(look.range.first, look.range.second);
        if (look.magnitude) colours->SetVectorModeToMagnitude();
        mapper->ScalarVisibilityOn();
        mapper->SetScalarMode(look.cellColours ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA
                                               : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
        mapper->SelectColorArray(look.colourArray.c_str());
        mapper->SetLookupTable(colours);
        mapper->UseLookupTableScalarRangeOn();
    }
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    if (look.colourArray.empty()) p->SetColor(look.colour[0], look.colour[1], look.colour[2]);
    if (look.opacity < 1.0) p->SetOpacity(look.opacity);
    if (look.lineWidth != 1.0f) p->SetLineWidth(look.lineWidth);
    if (!look.lighting) p->SetLighting(false);
    if (look.ambient != 0.0) p->SetAmbient(look.ambient);
    if (look.diffuse != 1.0) p->SetDiffuse(look.diffuse);
    if (look.specular != 0.0) {
        p->SetSpecular(look.specular);
        p->SetSpecularPower(look.specularPower);
    }
    if (look.cullFrontFaces) p->FrontfaceCullingOn();
    if (!look.pickable) actor->PickableOff();
    return actor;
}

}  // namespace

struct Scene::Impl {
    vtkSmartPointer<vtkRenderer> renderer;
    vtkSmartPointer<vtkUnstructuredGrid> cells;
    vtkSmartPointer<vtkPolyData> boundary;
    SceneOptions options;
    int imageHeight = 1000;

    std::vector<vtkSmartPointer<vtkProp>> props;
    std::shared_ptr<const ScenePlan> plan;
    int shipActors = 0;
    vtkSmartPointer<vtkLegendBoxActor> legend;
    ColourBar colourBar;

    void add(vtkProp* prop)
    {
        renderer->AddViewProp(prop);
        props.emplace_back(prop);
    }

    void clear()
    {
        for (const auto& prop : props) renderer->RemoveViewProp(prop);
        props.clear();
        shipActors = 0;
        legend = nullptr;
        colourBar = {};
    }
};

Scene::Scene(vtkRenderer* renderer) : impl_(std::make_unique<Impl>())
{
    if (renderer == nullptr) throw std::invalid_argument("Scene: the renderer is null");
    impl_->renderer = renderer;
    impl_->plan = std::make_shared<const ScenePlan>();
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

std::shared_ptr<const ScenePlan> Scene::plan() const
{
    return planScene(impl_->cells, impl_->boundary, impl_->options, impl_->imageHeight);
}

void Scene::build()
{
    std::shared_ptr<const ScenePlan> next;
    try {
        next = plan();
    } catch (...) {
        // A failed build leaves no actors of the last one behind.
        impl_->clear();
        impl_->plan = std::make_shared<const ScenePlan>();
        throw;
    }
    show(std::move(next));
}

void Scene::show(std::shared_ptr<const ScenePlan> plan)
{
    if (!plan) throw std::invalid_argument("Scene::show: no plan");
    Impl& s = *impl_;
    s.clear();
    s.plan = std::move(plan);
    const ScenePlan& p = *s.plan;
    for (const PlannedLayer& layer : p.layers) s.add(layerActor(layer));
    if (p.hasColourBar) {
        ColourBar bar = makeColourBar(
            makeViridisLookupTable(p.colourRange.first, p.colourRange.second), p.colourBarTitle,
            p.imageHeight);
        s.add(bar.bar);
        s.add(bar.title);
        s.colourBar = bar;
    }
    for (const vtkSmartPointer<vtkProp>& prop : shipActors(p.ship, p.shipLineWidth)) {
        s.add(prop);
        ++s.shipActors;
    }
    if (p.disks) {
        PlannedLayer disks{p.disks, {}};
        disks.look.colour = {0.93, 0.49, 0.13};
        disks.look.opacity = 0.8;
        s.add(layerActor(disks));
    }
    if (p.patchLegend) {
        s.legend = makePatchLegend(p.patches, p.imageHeight);
        s.add(s.legend);
    }
    if (!p.title.empty()) s.add(makeTitle(p.title, p.imageHeight));
}

void Scene::setCamera(CameraPreset preset)
{
    Impl& s = *impl_;
    double aspect = 1.6;
    if (s.renderer->GetRenderWindow() != nullptr) {
        const int* size = s.renderer->GetSize();
        if (size[0] > 0 && size[1] > 0) aspect = double(size[0]) / size[1];
    }
    ViewRegion region = dataRegion(s.plan->hasColourBar);
    vtkCamera* camera = s.renderer->GetActiveCamera();
    const double emptyLeft =
        placeCamera(camera, preset, s.plan->frame, s.plan->viewBounds, aspect, region);
    // A view narrower than the room beside the colour bar would leave the image's left
    // empty: the view and the bar move left together by half that room, so the pair sits
    // in the middle. Not with a patch legend, which takes the top left.
    double shift = 0;
    if (emptyLeft > 1e-6 && !s.legend) {
        shift = 0.5 * emptyLeft;
        region.xMax -= shift;
        placeCamera(camera, preset, s.plan->frame, s.plan->viewBounds, aspect, region);
    }
    if (s.colourBar.bar) placeColourBar(s.colourBar, -shift);
}

bool Scene::isTwoDimensional() const
{
    return impl_->plan->twoDimensional;
}
const CameraFrame& Scene::frame() const
{
    return impl_->plan->frame;
}
vtkPolyData* Scene::freeSurface() const
{
    return impl_->plan->freeSurface;
}
vtkPolyData* Scene::slice() const
{
    return impl_->plan->slice;
}
vtkPolyData* Scene::disks() const
{
    return impl_->plan->disks;
}
vtkPolyData* Scene::dampingSurfaces() const
{
    return impl_->plan->dampingSurfaces;
}
const std::array<double, 6>& Scene::viewBounds() const
{
    return impl_->plan->viewBounds;
}
int Scene::shipActorCount() const
{
    return impl_->shipActors;
}
const std::string& Scene::colourBarTitle() const
{
    return impl_->plan->colourBarTitle;
}
std::pair<double, double> Scene::colourRange() const
{
    return impl_->plan->colourRange;
}
const std::vector<PatchSwatch>& Scene::patchSwatches() const
{
    return impl_->plan->patches;
}
vtkLegendBoxActor* Scene::patchLegend() const
{
    return impl_->legend;
}

}  // namespace keelson::render
