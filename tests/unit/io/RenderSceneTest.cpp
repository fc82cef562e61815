// The 3D scene (io/render/Scene.h) built from a synthetic result, without drawing: what
// it extracts (free surface, slice, interface) and where the camera presets look.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkMassProperties.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkStringArray.h>
#include <vtkTriangleFilter.h>
#include <vtkUnstructuredGrid.h>

#include "io/render/Scene.h"
#include "io/render/SceneLayers.h"
#include "io/render/ScenePlan.h"
#include "io/results/MeshToVtk.h"
#include "io/results/ResultsReader.h"
#include "tests/image/HexBlockMesh.h"
#include "tests/image/SyntheticResults.h"

namespace keelson::render {
namespace {

namespace fs = std::filesystem;

struct Result {
    vtkSmartPointer<vtkUnstructuredGrid> cells;
    vtkSmartPointer<vtkPolyData> boundary;
};

// The synthetic dam break at t = 0.1 s on 40 x 40 cells, written and read back.
Result damBreak()
{
    // One folder per test: CTest runs the tests of this file in parallel processes.
    const fs::path dir = fs::path(KEELSON_BINARY_DIR) / "tests" / "scratch" /
                         ("RenderSceneTest_" + std::string(::testing::UnitTest::GetInstance()
                                                               ->current_test_info()
                                                               ->name()));
    fs::remove_all(dir);
    testing::writeDamBreak2D(dir, 40, 40, {0.1});
    const results::ResultsReader reader(dir);
    return {reader.readCells(0), reader.readBoundary(0)};
}

// The scene of `r` drawn with `options` (its renderer must outlive it).
void build(Scene& scene, const Result& r, const SceneOptions& options = {})
{
    scene.setData(r.cells, r.boundary);
    scene.setOptions(options);
    scene.build();
}

TEST(RenderScene, TwoDimensionalMeshIsSeenAlongItsThicknessWithUpAgainstGravity)
{
    const Result r = damBreak();
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    build(scene, r);
    EXPECT_TRUE(scene.isTwoDimensional());
    // Gravity is -y in the results, the empty patches face along z.
    EXPECT_NEAR((scene.frame().up - Vec3::UnitY()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(scene.frame().transverse.z()), 1.0, 1e-12);
    EXPECT_NEAR((scene.frame().longitudinal - Vec3::UnitX()).norm(), 0.0, 1e-12);

    scene.setCamera(CameraPreset::Side);
    vtkCamera* camera = renderer->GetActiveCamera();
    EXPECT_TRUE(camera->GetParallelProjection());
    EXPECT_NEAR(std::abs(camera->GetDirectionOfProjection()[2]), 1.0, 1e-12);
    EXPECT_NEAR(camera->GetViewUp()[1], 1.0, 1e-12);
}

TEST(RenderScene, FreeSurfaceLiesOnTheInterfaceOfTheAlphaField)
{
    const Result r = damBreak();
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    build(scene, r);
    vtkPolyData* surface = scene.freeSurface();
    ASSERT_NE(surface, nullptr);
    ASSERT_GT(surface->GetNumberOfPoints(), 40);
    // The synthetic interface is y = h(x). The cell-averaged alpha, interpolated to the
    // points, crosses 0.5 within one cell (0.584 / 40 m) of it; away from the front, where
    // the surface is steep and its trace on a cell row is ambiguous, check the height.
    testing::DamBreakShape shape;
    shape.front = shape.a * (1.0 + 4.0 * 0.1);
    const double cell = 0.584 / 40;
    int checked = 0;
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i) {
        const Vec3 x(surface->GetPoint(i));
        if (x.x() > 0.8 * shape.front) continue;
        EXPECT_NEAR(x.y(), shape.height(x.x()), 1.5 * cell) << "at x = " << x.x();
        ++checked;
    }
    EXPECT_GT(checked, 20);
    // Coloured by elevation along up (+y): the colour range is the surface's height range.
    const auto [low, high] = scene.colourRange();
    double range[2];
    surface->GetPointData()->GetArray("elevation")->GetRange(range);
    EXPECT_DOUBLE_EQ(low, range[0]);
    EXPECT_DOUBLE_EQ(high, range[1]);
    EXPECT_EQ(scene.colourBarTitle(), "elevation [m]");
}

TEST(RenderScene, SliceCarriesTheCellValuesAndItsColourRange)
{
    const Result r = damBreak();
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    SceneOptions options;
    options.freeSurface = false;
    options.sliceField = "U";
    options.vectors = true;
    build(scene, r, options);
    vtkPolyData* slice = scene.slice();
    ASSERT_NE(slice, nullptr);
    // The mid-plane of a one-cell-thick mesh cuts every cell once.
    EXPECT_EQ(slice->GetNumberOfCells(), r.cells->GetNumberOfCells());
    vtkDataArray* U = slice->GetCellData()->GetArray("U");
    ASSERT_NE(U, nullptr);
    double magnitude[2];
    U->GetRange(magnitude, -1);
    const auto [low, high] = scene.colourRange();
    EXPECT_DOUBLE_EQ(low, magnitude[0]);
    EXPECT_DOUBLE_EQ(high, magnitude[1]);
    EXPECT_EQ(scene.colourBarTitle(), "|U| [m/s]");
    // The slice also carries alpha at its points, whose 0.5 contour is the interface line
    // drawn on it.
    vtkSmartPointer<vtkPolyData> interface = layers::isoLines(slice, "alpha", 0.5, Vec3::UnitY());
    EXPECT_GT(interface->GetNumberOfCells(), 20);
}

// A case figure's colourRange and isoValue (FigureSpec's range= and iso=) reach the scene:
// the slice's colours span the given range, and the free surface lies on the given volume
// fraction: across the smeared interface alpha falls upwards, so its 0.1 contour lies
// above its 0.9 one.
TEST(RenderScene, AGivenColourRangeAndIsoValueAreDrawn)
{
    const Result r = damBreak();
    vtkNew<vtkRenderer> renderer;
    Scene slice(renderer);
    SceneOptions options;
    options.freeSurface = false;
    options.sliceField = "U";
    options.colourRange = std::make_pair(-0.5, 2.0);
    build(slice, r, options);
    EXPECT_EQ(slice.colourRange(), std::make_pair(-0.5, 2.0));

    auto meanHeight = [&](double iso) {
        vtkNew<vtkRenderer> surfaceRenderer;
        Scene scene(surfaceRenderer);
        SceneOptions surfaceOptions;
        surfaceOptions.isoValue = iso;
        surfaceOptions.colourRange = std::make_pair(0.0, 0.3);
        build(scene, r, surfaceOptions);
        EXPECT_EQ(scene.colourRange(), std::make_pair(0.0, 0.3));
        vtkPolyData* surface = scene.freeSurface();
        double sum = 0;
        for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i) sum += surface->GetPoint(i)[1];
        return surface->GetNumberOfPoints() > 0 ? sum / surface->GetNumberOfPoints() : 0.0;
    };
    EXPECT_GT(meanHeight(0.1), meanHeight(0.9));
}

TEST(RenderScene, AFieldTheResultsLackIsNamedWithThoseTheyHave)
{
    const Result r = damBreak();
    r.cells->GetCellData()->RemoveArray("p_rgh");
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.setData(r.cells, r.boundary);
    SceneOptions options;
    options.sliceField = "p_rgh";
    scene.setOptions(options);
    try {
        scene.build();
        FAIL() << "a slice of a missing field was built";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("'p_rgh'"), std::string::npos) << what;
        EXPECT_NE(what.find("alpha, p, U"), std::string::npos) << what;
    }
}

// Every corner of the domain's bounding box projects into the data region of the view, and
// the box fills the region in one direction up to the 4 % margin placeCamera leaves.
void expectBoxInsideRegion(vtkCamera* camera, const double* bounds, double aspect,
                           const ViewRegion& region)
{
    vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
    const double uMiddle = 0.5 * (region.xMin + region.xMax);
    const double vMiddle = 0.5 * (region.yMin + region.yMax);
    double fill = 0;
    for (int i = 0; i < 8; ++i) {
        const double x[4] = {bounds[(i & 1) ? 1 : 0], bounds[(i & 2) ? 3 : 2],
                             bounds[(i & 4) ? 5 : 4], 1.0};
        double p[4];
        m->MultiplyPoint(x, p);
        // Normalised device coordinates [-1, 1] to viewport fractions [0, 1].
        const double u = 0.5 * (p[0] / p[3] + 1), v = 0.5 * (p[1] / p[3] + 1);
        EXPECT_GE(u, region.xMin - 1e-9) << "corner " << i;
        EXPECT_LE(u, region.xMax + 1e-9) << "corner " << i;
        EXPECT_GE(v, region.yMin - 1e-9) << "corner " << i;
        EXPECT_LE(v, region.yMax + 1e-9) << "corner " << i;
        fill = std::max({fill, std::abs(u - uMiddle) / (0.5 * (region.xMax - region.xMin)),
                         std::abs(v - vMiddle) / (0.5 * (region.yMax - region.yMin))});
    }
    EXPECT_NEAR(fill, 1.0 / 1.04, 1e-6);
}

TEST(RenderScene, EveryCameraPresetFitsTheDomainIntoTheRegionLeftForData)
{
    const Vec3 gravity(0, 0, -9.81);
    const CameraFrame frame = cameraFrame(gravity, std::nullopt);
    const std::array<double, 6> bounds{-1.0, 3.0, -0.5, 0.5, -0.6, 0.2};
    const ViewRegion region{0.03, 0.8, 0.04, 0.88};
    for (CameraPreset preset : {CameraPreset::Side, CameraPreset::Top, CameraPreset::Bow,
                                CameraPreset::Stern, CameraPreset::Iso, CameraPreset::Fit}) {
        vtkNew<vtkCamera> camera;
        for (double aspect : {1.6, 0.5}) {
            placeCamera(camera, preset, frame, bounds, aspect, region);
            SCOPED_TRACE(std::string(toString(preset)) + " at aspect " + std::to_string(aspect));
            expectBoxInsideRegion(camera, bounds.data(), aspect, region);
        }
    }
    // The axis views look along the frame's axes, bow (+x) to the right in side and top.
    vtkNew<vtkCamera> side;
    placeCamera(side, CameraPreset::Side, frame, bounds, 1.6, region);
    EXPECT_NEAR(side->GetDirectionOfProjection()[1], 1.0, 1e-12);  // from starboard to port
    vtkNew<vtkCamera> top;
    placeCamera(top, CameraPreset::Top, frame, bounds, 1.6, region);
    EXPECT_NEAR(top->GetDirectionOfProjection()[2], -1.0, 1e-12);
    const Vec3 topRight = Vec3(top->GetDirectionOfProjection()).cross(Vec3(top->GetViewUp()));
    EXPECT_NEAR(topRight.x(), 1.0, 1e-12);
    vtkNew<vtkCamera> bow;
    placeCamera(bow, CameraPreset::Bow, frame, bounds, 1.6, region);
    EXPECT_NEAR(bow->GetDirectionOfProjection()[0], -1.0, 1e-12);
}

// The viewport fractions [0, 1] that `bounds` spans across the view.
std::pair<double, double> horizontalExtent(vtkCamera* camera, const double* bounds, double aspect)
{
    vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
    double low = 1e300, high = -1e300;
    for (int i = 0; i < 8; ++i) {
        const double x[4] = {bounds[(i & 1) ? 1 : 0], bounds[(i & 2) ? 3 : 2],
                             bounds[(i & 4) ? 5 : 4], 1.0};
        double p[4];
        m->MultiplyPoint(x, p);
        const double u = 0.5 * (p[0] / p[3] + 1);
        low = std::min(low, u);
        high = std::max(high, u);
    }
    return {low, high};
}

TEST(RenderScene, AViewAlignedRightTellsTheWidthItLeavesEmpty)
{
    const CameraFrame frame = cameraFrame(Vec3(0, 0, -9.81), std::nullopt);
    // Square in the side view (x-z), in a region twice as wide as high.
    const std::array<double, 6> bounds{0.0, 1.0, -0.1, 0.1, 0.0, 1.0};
    ViewRegion region{0.1, 0.9, 0.1, 0.9};
    region.alignRight = true;
    vtkNew<vtkCamera> camera;
    const double emptyLeft = placeCamera(camera, CameraPreset::Side, frame, bounds, 2.0, region);
    const auto [left, right] = horizontalExtent(camera, bounds.data(), 2.0);
    // The square is 0.8 / 1.04 of the height high, so half of that wide, at the right.
    EXPECT_NEAR(right - left, 0.4 / 1.04, 1e-9);
    EXPECT_NEAR(0.9 - right, 0.02 * (right - left), 1e-9);
    EXPECT_NEAR(emptyLeft, left - 0.02 * (right - left) - 0.1, 1e-9);
    // Filling the region's width, or centred in it: nothing to tell.
    EXPECT_NEAR(placeCamera(camera, CameraPreset::Side, frame, bounds, 0.5, region), 0.0, 1e-12);
    region.alignRight = false;
    EXPECT_EQ(placeCamera(camera, CameraPreset::Side, frame, bounds, 2.0, region), 0.0);
}

// A slice narrower than the room beside its colour bar: the view and the bar move left
// together, so the image has as much white on the left of the data as on the right of the
// bar's labels (within the 4 % margin), not the whole slack on the left.
TEST(RenderScene, ANarrowViewAndItsColourBarSitInTheMiddleTogether)
{
    const Result r = damBreak();
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    SceneOptions options;
    options.freeSurface = false;
    options.sliceField = "alpha";
    build(scene, r, options);
    scene.setCamera(CameraPreset::Side);
    vtkScalarBarActor* bar = nullptr;
    vtkPropCollection* props = renderer->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
        if (auto* b = vtkScalarBarActor::SafeDownCast(prop)) bar = b;
    ASSERT_NE(bar, nullptr);
    const auto [left, right] =
        horizontalExtent(renderer->GetActiveCamera(), r.cells->GetBounds(), 1.6);
    const double barRight = bar->GetPosition()[0] + bar->GetWidth();
    EXPECT_GT(left, 0.15);  // a square domain in a 16:10 image leaves room
    EXPECT_NEAR(left, 1.0 - barRight, 0.02 * (right - left) + 1e-9);
    EXPECT_LT(right, bar->GetPosition()[0]);
}

TEST(RenderScene, TheThicknessOfA2DMeshIsKnownWithoutItsEmptyFaces)
{
    testing::HexBlock block;
    block.cells = {4, 3, 1};
    block.sides[4] = {"frontAndBack", PatchType::Empty};
    block.sides[5] = {"frontAndBack", PatchType::Empty};
    const PolyMesh mesh = testing::buildHexBlock(block);
    // Written now: no empty faces, the direction in the field data.
    vtkSmartPointer<vtkPolyData> boundary = results::boundaryToVtk(mesh);
    const std::optional<Vec3> now = layers::thicknessDirection(boundary);
    ASSERT_TRUE(now.has_value());
    EXPECT_NEAR(std::abs(now->z()), 1.0, 1e-12);
    // A 3D mesh has none.
    testing::HexBlock solid;
    solid.cells = {2, 2, 2};
    EXPECT_FALSE(layers::thicknessDirection(results::boundaryToVtk(testing::buildHexBlock(solid))));

    // Written by an earlier version: the empty faces themselves, no field data.
    vtkNew<vtkPoints> points;
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}) {
        points->InsertNextPoint(x, y, 0.5);
    }
    vtkNew<vtkCellArray> quads;
    const vtkIdType quad[4] = {0, 1, 2, 3};
    quads->InsertNextCell(4, quad);
    vtkNew<vtkIntArray> patch;
    patch->SetName("patch");
    patch->InsertNextValue(0);
    vtkNew<vtkStringArray> names, types;
    names->SetName("patchNames");
    names->InsertNextValue("frontAndBack");
    types->SetName("patchTypes");
    types->InsertNextValue("empty");
    vtkNew<vtkPolyData> older;
    older->SetPoints(points);
    older->SetPolys(quads);
    older->GetCellData()->AddArray(patch);
    older->GetFieldData()->AddArray(names);
    older->GetFieldData()->AddArray(types);
    const std::optional<Vec3> before = layers::thicknessDirection(older);
    ASSERT_TRUE(before.has_value());
    EXPECT_NEAR(std::abs(before->z()), 1.0, 1e-12);
}

TEST(RenderScene, TankWallsAreToldApartFromWallsInsideTheDomain)
{
    const fs::path dir = fs::path(KEELSON_BINARY_DIR) / "tests" / "scratch" / "RenderSceneTankTest";
    fs::remove_all(dir);
    testing::writeTank3D(dir, 5, 4, 3);
    const results::ResultsReader reader(dir);
    vtkSmartPointer<vtkPolyData> boundary = reader.readBoundary(0);
    const std::array<double, 6> box{-1.0, 1.0, -0.5, 0.5, -0.6, 0.2};
    std::vector<int> all;
    for (const layers::PatchInfo& p : layers::patchInfo(boundary)) all.push_back(p.index);
    EXPECT_EQ(layers::selectPatches(boundary, all, layers::FacePlacement::OnDomainBox, box)
                  ->GetNumberOfCells(),
              boundary->GetNumberOfCells());
    EXPECT_EQ(layers::selectPatches(boundary, all, layers::FacePlacement::InsideDomain, box)
                  ->GetNumberOfCells(),
              0);
    // In a box 10 % larger the same faces are all inside (a hull in a tank).
    const std::array<double, 6> larger{-1.1, 1.1, -0.55, 0.55, -0.66, 0.22};
    EXPECT_EQ(layers::selectPatches(boundary, all, layers::FacePlacement::InsideDomain, larger)
                  ->GetNumberOfCells(),
              boundary->GetNumberOfCells());
}

}  // namespace
}  // namespace keelson::render

namespace keelson::render {
namespace {

TEST(RenderScene, ActuatorDisksAreDrawnAsTheirAnnuli)
{
    const Result r = damBreak();
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    SceneOptions options;
    const DiskOutline disk{Vec3(0.2, 0.3, 0.0), Vec3(1, 1, 0), 0.02, 0.1};
    options.disks = {disk};
    build(scene, r, options);
    ASSERT_NE(scene.disks(), nullptr);
    vtkNew<vtkMassProperties> mass;
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(scene.disks());
    mass->SetInputConnection(triangles->GetOutputPort());
    mass->Update();
    // A 64-gon annulus: π (R_P² − R_H²) times (64 / 2π) sin(2π / 64).
    const double pi = std::acos(-1.0);
    const double exact = pi * (0.1 * 0.1 - 0.02 * 0.02) * 64 / (2 * pi) * std::sin(2 * pi / 64);
    EXPECT_NEAR(mass->GetSurfaceArea(), exact, 1e-12);
    // Every point lies in the disk's plane.
    const Vec3 n = disk.axis.normalized();
    for (vtkIdType i = 0; i < scene.disks()->GetNumberOfPoints(); ++i) {
        const Vec3 x(scene.disks()->GetPoint(i));
        EXPECT_NEAR((x - disk.centre).dot(n), 0.0, 1e-15);
    }
    SceneOptions none;
    scene.setOptions(none);
    scene.build();
    EXPECT_EQ(scene.disks(), nullptr);
}

TEST(RenderScene, AFlatSurfaceAtRestIsColouredOverAThousandthOfTheDomainsHeight)
{
    // A tank 0.8 m high, water up to z = 0 on a cell face: the iso-surface is flat to
    // rounding, and its own elevation range would print the colour bar to nine digits.
    testing::HexBlock block;
    block.min = Vec3(-1.0, -0.5, -0.6);
    block.max = Vec3(1.0, 0.5, 0.2);
    block.cells = {8, 4, 8};
    block.sides = {std::pair{"walls", PatchType::Wall},  std::pair{"walls", PatchType::Wall},
                   std::pair{"walls", PatchType::Wall},  std::pair{"walls", PatchType::Wall},
                   std::pair{"bottom", PatchType::Wall}, std::pair{"atmosphere", PatchType::Patch}};
    const PolyMesh mesh = testing::buildHexBlock(block);
    ScalarList alpha(mesh.nCells());
    for (Label c = 0; c < mesh.nCells(); ++c) alpha[c] = mesh.cellCentres()[c].z() < 0 ? 1 : 0;
    const fs::path dir =
        fs::path(KEELSON_BINARY_DIR) / "tests" / "scratch" / "RenderSceneTest_flat";
    fs::remove_all(dir);
    results::ResultsWriter(dir, "flat", Vec3(0, 0, -9.81))
        .write(0.0, mesh, {{{"alpha", &alpha}}, {}});
    const results::ResultsReader reader(dir);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    build(scene, {reader.readCells(0), reader.readBoundary(0)});
    ASSERT_GT(scene.freeSurface()->GetNumberOfPoints(), 0);
    const auto [low, high] = scene.colourRange();
    EXPECT_NEAR(low, -0.0004, 1e-15);
    EXPECT_NEAR(high, 0.0004, 1e-15);
}

TEST(RenderScene, AFreeSurfaceCanBeColouredByAField)
{
    const Result r = damBreak();
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    SceneOptions options;
    options.surfaceField = "p";
    build(scene, r, options);
    // The cells' pressure interpolated to the surface's points colours it, over its range.
    vtkDataArray* p = scene.freeSurface()->GetPointData()->GetArray("p");
    ASSERT_NE(p, nullptr);
    double range[2];
    p->GetRange(range);
    EXPECT_LT(range[0], range[1]);
    EXPECT_EQ(scene.colourRange(), std::make_pair(range[0], range[1]));
    EXPECT_EQ(scene.colourBarTitle(), "p [Pa]");
    options.surfaceField = "U";
    build(scene, r, options);
    EXPECT_EQ(scene.colourBarTitle(), "|U| [m/s]");
    options.surfaceField = "T";
    EXPECT_THROW(build(scene, r, options), std::invalid_argument);
}

// Beside a slice the colour bar is the slice's: the free surface is drawn plain (a map of
// its own would read as the slice's values), and on a 2D mesh its trace is left to the
// slice's white alpha = 0.5 line. Without a slice the surface has the bar.
TEST(RenderScene, BesideASliceTheFreeSurfaceIsPlain)
{
    const Result r = damBreak();
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    SceneOptions options;
    options.sliceField = "alpha";
    options.surfaceField = "p";  // as the GUI's list may hold: not used beside a slice
    build(scene, r, options);
    const std::shared_ptr<const ScenePlan> plan = scene.plan();  // planned anew, as build() does
    const ScenePlan& withSlice = *plan;
    ASSERT_NE(withSlice.freeSurface, nullptr);
    // Nor interpolated to the surface for nothing.
    EXPECT_EQ(withSlice.freeSurface->GetPointData()->GetArray("p"), nullptr);
    EXPECT_EQ(scene.colourBarTitle(), "α (water) [-]");
    int surfaceLayers = 0, colouredBySurface = 0;
    for (const PlannedLayer& layer : withSlice.layers) {
        if (layer.data == withSlice.freeSurface) {
            ++surfaceLayers;
            EXPECT_TRUE(layer.look.colourArray.empty());
        }
        if (layer.look.colourArray == "elevation") ++colouredBySurface;
    }
    EXPECT_EQ(surfaceLayers, 1);
    EXPECT_EQ(colouredBySurface, 0);  // nor its trace on the mid-plane

    options.sliceField = "";
    options.surfaceField = "";
    build(scene, r, options);
    EXPECT_EQ(scene.colourBarTitle(), "elevation [m]");
    int byElevation = 0;
    for (const PlannedLayer& layer : scene.plan()->layers) {  // the plan lives to the loop's end
        if (layer.look.colourArray == "elevation") ++byElevation;
    }
    EXPECT_EQ(byElevation, 2);  // the surface and its trace
}

// Walls coloured by a field of the boundary files (here y+ = the face's index on the wall
// faces, zero elsewhere): the wall traces of the 2D mesh carry it, the colour bar is its,
// over the walls' values, and the free surface is drawn plain, its trace in blue. A slice
// would share the one bar, and results without the field are told so.
TEST(RenderScene, WallsAreColouredByTheirYPlusWithTheColourBar)
{
    Result r = damBreak();
    vtkNew<vtkDoubleArray> yPlus;
    yPlus->SetName("yPlus");
    vtkDataArray* patch = r.boundary->GetCellData()->GetArray("patch");
    const std::vector<layers::PatchInfo> patches = layers::patchInfo(r.boundary);
    double low = 1e300, high = -1e300;
    for (vtkIdType c = 0; c < r.boundary->GetNumberOfCells(); ++c) {
        const auto p = static_cast<std::size_t>(patch->GetTuple1(c));
        const bool wall = patches.at(p).type == "wall";
        yPlus->InsertNextValue(wall ? double(c) : 0.0);
        if (wall) {
            low = std::min(low, double(c));
            high = std::max(high, double(c));
        }
    }
    r.boundary->GetCellData()->AddArray(yPlus);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    SceneOptions options;
    options.wallField = "yPlus";
    build(scene, r, options);
    EXPECT_EQ(scene.colourBarTitle(), "y+ [-]");
    EXPECT_EQ(scene.colourRange(), std::make_pair(low, high));
    const std::shared_ptr<const ScenePlan> plan = scene.plan();
    int coloured = 0, plainTraces = 0;
    for (const PlannedLayer& layer : plan->layers) {
        if (layer.look.colourArray == "yPlus") {
            ++coloured;
            EXPECT_GT(layer.data->GetNumberOfCells(), 0);
        }
        if (layer.look.colourArray.empty() && layer.data != plan->freeSurface &&
            layer.look.colour[2] == 0.8) {
            ++plainTraces;  // the free surface's trace, blue
        }
        if (layer.data == plan->freeSurface) {
            EXPECT_TRUE(layer.look.colourArray.empty());
        }
    }
    EXPECT_EQ(coloured, 1);
    EXPECT_EQ(plainTraces, 1);

    options.sliceField = "alpha";
    EXPECT_THROW(build(scene, r, options), std::invalid_argument);
    options.sliceField = "";
    options.wallField = "wallShearStress";
    try {
        build(scene, r, options);
        FAIL() << "walls were coloured by a field the results lack";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("no 'wallShearStress'"), std::string::npos)
            << e.what();
    }
}

TEST(RenderScene, DampingZonesAreDrawnWhereTheyBeginInsideTheCells)
{
    const Result r = damBreak();
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    SceneOptions options;
    DampingZone outlet;
    outlet.distance = DampingDistance::Planar;
    outlet.origin = Vec3(0.3, 0, 0);
    outlet.direction = Vec3::UnitX();
    outlet.end = 0.1;
    options.dampingZones = {outlet};
    build(scene, r, options);
    ASSERT_NE(scene.dampingSurfaces(), nullptr);
    double bounds[6];
    scene.dampingSurfaces()->GetBounds(bounds);
    EXPECT_NEAR(bounds[0], 0.3, 1e-12);
    EXPECT_NEAR(bounds[1], 0.3, 1e-12);
    // Across the cells' box, no further.
    double cells[6];
    r.cells->GetBounds(cells);
    for (int i = 2; i < 6; ++i) EXPECT_NEAR(bounds[i], cells[i], 1e-12);
    // A zone beyond the cells draws nothing.
    outlet.origin = Vec3(5, 0, 0);
    options.dampingZones = {outlet};
    build(scene, r, options);
    EXPECT_EQ(scene.dampingSurfaces(), nullptr);
}

}  // namespace
}  // namespace keelson::render
