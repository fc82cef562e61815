// The scene's ship layer (issue 8, item 5): the case's surfaces drawn as imported, the
// hull's waterplane section at its draft and the towing-tank outlines, with or without
// cells, as the GUI's 3D view and the headless figures draw them.
#include <gtest/gtest.h>

#include <cmath>

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include "io/render/Scene.h"
#include "io/render/ShipDrawing.h"
#include "solver/geometry/ClosedFormBodies.h"
#include "solver/geometry/HydrostaticHull.h"

using namespace keelson;
using namespace keelson::render;

namespace {

// Sum of the segment lengths of the lines of `data`.
double lineLength(vtkPolyData* data)
{
    double length = 0;
    vtkNew<vtkIdList> ids;
    vtkCellArray* lines = data->GetLines();
    lines->InitTraversal();
    while (lines->GetNextCell(ids)) {
        for (vtkIdType i = 0; i + 1 < ids->GetNumberOfIds(); ++i) {
            double a[3], b[3];
            data->GetPoint(ids->GetId(i), a);
            data->GetPoint(ids->GetId(i + 1), b);
            length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                (a[2] - b[2]) * (a[2] - b[2]));
        }
    }
    return length;
}

// A 2 m x 1 m x 1 m box hull with its keel at z = 0, two squares along its length.
constexpr double L = 2.0, B = 1.0, H = 1.0;
TriSurface boxHull()
{
    return makeBox(Vec3(-0.5 * L, -0.5 * B, 0), Vec3(0.5 * L, 0.5 * B, H), 2, 1, 1);
}

// The box's coordinates are multiples of 0.5 and its areas sums of a few such products, so
// the only round-off is in the cross products and sums: 1e-14 relative is ~50 ulp.
constexpr double exact = 1e-14;

}  // namespace

TEST(ShipSceneLayer, DrawsABoxSurfaceWithItsExactBoundsAndArea)
{
    const TriSurface box = boxHull();
    ShipDrawing ship;
    ship.surfaces.push_back({"hull", triSurfaceToVtk(box), true});
    vtkPolyData* drawn = ship.surfaces[0].surface;
    EXPECT_EQ(drawn->GetNumberOfPolys(), box.nTriangles());
    EXPECT_EQ(drawn->GetNumberOfPoints(), box.nPoints());
    // 2 (LB + LH + BH) = 2 (2 + 2 + 1) = 10 m^2.
    EXPECT_NEAR(polygonArea(drawn), 2 * (L * B + L * H + B * H), exact * 10);

    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    SceneOptions options;
    options.ship = ship;
    scene.setOptions(options);
    scene.build();  // no cells: the ship alone
    const std::array<double, 6> expected{-0.5 * L, 0.5 * L, -0.5 * B, 0.5 * B, 0, H};
    EXPECT_EQ(scene.viewBounds(), expected);
    EXPECT_EQ(scene.shipActorCount(), 1);
    EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 1);
    // Without cells the scene's frame is the ship's: z up, x to the bow.
    EXPECT_EQ(scene.frame().up, Vec3::UnitZ());
    EXPECT_EQ(scene.frame().longitudinal, Vec3::UnitX());

    // Nothing at all to draw is still an error.
    scene.setOptions({});
    EXPECT_THROW(scene.build(), std::invalid_argument);
    EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 0);
}

TEST(ShipSceneLayer, TheWaterplaneOfABoxHullAtADraftIsItsLengthTimesItsBeam)
{
    const TriSurface box = boxHull();
    const HydrostaticHull hull(box);
    ShipDrawing ship;
    ship.surfaces.push_back({"hull", triSurfaceToVtk(hull.surface()), true});
    for (const double draft : {0.1, 0.4, 0.75}) {
        const HydrostaticProperties p = hull.evaluate({draft});
        vtkSmartPointer<vtkPolyData> section =
            waterplaneSection(ship.surfaces[0].surface, p.waterplanePoint, p.waterplaneNormal);
        EXPECT_NEAR(polygonArea(section), L * B, exact * L * B) << "draft " << draft;
        // The same area as the hydrostatics' Green's-theorem waterplane.
        EXPECT_NEAR(polygonArea(section), p.waterplaneArea, exact * L * B);
        // The waterline around it: 2 (L + B).
        EXPECT_NEAR(lineLength(section), 2 * (L + B), exact * 2 * (L + B));
        double b[6];
        section->GetBounds(b);
        EXPECT_NEAR(b[0], -0.5 * L, exact);
        EXPECT_NEAR(b[1], 0.5 * L, exact);
        EXPECT_NEAR(b[2], -0.5 * B, exact);
        EXPECT_NEAR(b[3], 0.5 * B, exact);
        EXPECT_NEAR(b[4], draft, exact);
        EXPECT_NEAR(b[5], draft, exact);
    }
    // A plane above the deck misses the hull: nothing to fill.
    EXPECT_EQ(waterplaneSection(ship.surfaces[0].surface, Vec3(0, 0, 2 * H), Vec3::UnitZ())
                  ->GetNumberOfPoints(),
              0);

    // In the scene: the surface, the filled waterplane and the waterline, the tank box and
    // one outline per refinement region; the camera fits the tank.
    ship.waterplane = waterplaneSection(ship.surfaces[0].surface, Vec3(0, 0, 0.4), Vec3::UnitZ());
    DomainOutline tank;
    tank.min = Vec3(-7, 0, -3);
    tank.max = Vec3(4, 3, 1.4);
    tank.refinements.push_back({"freeSurface", Vec3(-7, 0, 0.2), Vec3(4, 3, 0.6)});
    tank.refinements.push_back({"kelvinWake", Vec3(-7, 0, 0.2), Vec3(1, 2, 0.6)});
    ship.domain = tank;
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    SceneOptions options;
    options.ship = ship;
    scene.setOptions(options);
    scene.build();
    EXPECT_EQ(scene.shipActorCount(), 1 + 2 + 1 + 2);
    const std::array<double, 6> expected{-7, 4, -0.5 * B, 3, -3, 1.4};
    EXPECT_EQ(scene.viewBounds(), expected);
}
