// Where the wave damping zones begin, as the scene draws them (io/render/DampingSurfaces.h):
// a planar zone's plane and a radial zone's cylinder, cut to the domain's box, and the case
// document's zones with those the case checks refuse left out.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include "io/render/DampingSurfaces.h"

namespace keelson::render {
namespace {

double area(vtkPolyData* surface)
{
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(surface);
    vtkNew<vtkMassProperties> mass;
    mass->SetInputConnection(triangles->GetOutputPort());
    mass->Update();
    return mass->GetSurfaceArea();
}

DampingZone planar(const Vec3& origin, const Vec3& direction, double start)
{
    DampingZone z;
    z.distance = DampingDistance::Planar;
    z.origin = origin;
    z.direction = direction;
    z.start = start;
    z.end = start + 0.1;
    z.rate = 1;
    return z;
}

DampingZone radial(const Vec3& origin, const Vec3& axis, double start)
{
    DampingZone z = planar(origin, axis, start);
    z.distance = DampingDistance::Radial;
    return z;
}

TEST(RenderDampingSurfaces, APlanarZoneIsItsPlaneAcrossTheBox)
{
    // d = (x - origin) . n with n along +x: the zone starts on the plane x = 0.5 + 0.5.
    const auto surface =
        dampingSurfaces({planar(Vec3(0.5, 0, 0), Vec3(2, 0, 0), 0.5)}, {0, 2, 0, 1, 0, 0.5});
    EXPECT_NEAR(area(surface), 1.0 * 0.5, 1e-12);
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i) {
        EXPECT_NEAR(surface->GetPoint(i)[0], 1.0, 1e-12);
    }
    // An oblique plane through the box's centre: the cut of a unit cube by x + y = 1 is a
    // rectangle sqrt(2) long and 1 high.
    const auto oblique =
        dampingSurfaces({planar(Vec3(0.5, 0.5, 0.5), Vec3(1, 1, 0), 0)}, {0, 1, 0, 1, 0, 1});
    EXPECT_NEAR(area(oblique), std::sqrt(2.0), 1e-12);
}

TEST(RenderDampingSurfaces, ARadialZoneIsItsCylinderCutToTheBox)
{
    const double pi = std::acos(-1.0);
    // The 96-gon's perimeter 96 * 2 r sin(pi / 96), r = 0.4, 1 high.
    const double perimeter = 96 * 2 * 0.4 * std::sin(pi / 96);
    const auto whole =
        dampingSurfaces({radial(Vec3(0, 0, 0), Vec3(0, 0, 1), 0.4)}, {-1, 1, -1, 1, 0, 1});
    EXPECT_NEAR(area(whole), perimeter, 1e-12);
    // The quadrilaterals share their corners (two rings of 96): only the rims are edges.
    EXPECT_EQ(whole->GetNumberOfPoints(), 2 * 96);
    // A quarter domain (symmetry planes x = 0 and y = 0) holds a quarter of it.
    const auto quarter =
        dampingSurfaces({radial(Vec3(0, 0, 0), Vec3(0, 0, 1), 0.4)}, {0, 1, 0, 1, 0, 1});
    EXPECT_NEAR(area(quarter), perimeter / 4, 1e-12);
}

TEST(RenderDampingSurfaces, ZonesOutsideTheBoxOrOnTheirAxisDrawNothing)
{
    const std::array<double, 6> box{0, 1, 0, 1, 0, 1};
    EXPECT_EQ(dampingSurfaces({planar(Vec3(0, 0, 0), Vec3(1, 0, 0), 2.0)}, box)->GetNumberOfCells(),
              0);
    EXPECT_EQ(dampingSurfaces({radial(Vec3(0, 0, 0), Vec3(0, 0, 1), 0.0)}, box)->GetNumberOfCells(),
              0);
    EXPECT_EQ(dampingSurfaces({}, box)->GetNumberOfCells(), 0);
    // Each polygon carries the index of its zone among those given.
    const auto two = dampingSurfaces(
        {planar(Vec3(0, 0, 0), Vec3(1, 0, 0), 2.0), planar(Vec3(0, 0, 0), Vec3(0, 1, 0), 0.5)},
        box);
    ASSERT_GT(two->GetNumberOfCells(), 0);
    vtkDataArray* zone = two->GetCellData()->GetArray("zone");
    ASSERT_NE(zone, nullptr);
    for (vtkIdType c = 0; c < two->GetNumberOfCells(); ++c) EXPECT_EQ(zone->GetTuple1(c), 1);
}

TEST(RenderDampingSurfaces, TheCaseDocumentsZonesLeaveOutThoseTheChecksRefuse)
{
    const nlohmann::json doc = nlohmann::json::parse(R"({"waveDamping": [
        {"name": "outlet", "type": "planar", "origin": [1, 0, 0], "direction": [1, 0, 0],
         "start": 0.5, "end": 1.5, "rate": 2},
        {"name": "backwards", "type": "radial", "origin": [0, 0, 0], "direction": [0, 0, 1],
         "start": 3, "end": 2, "rate": 2},
        {"name": "half-typed", "type": "radial", "origin": [0, 0]}]})");
    const std::vector<DampingZone> zones = caseDampingZones(doc);
    ASSERT_EQ(zones.size(), 1u);
    EXPECT_EQ(zones[0].distance, DampingDistance::Planar);
    EXPECT_DOUBLE_EQ(zones[0].start, 0.5);
    EXPECT_TRUE(caseDampingZones(nlohmann::json::parse(R"({"waveDamping": 3})")).empty());
    EXPECT_TRUE(caseDampingZones(nlohmann::json()).empty());
}

}  // namespace
}  // namespace keelson::render
