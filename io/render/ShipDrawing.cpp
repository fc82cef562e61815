#include "io/render/ShipDrawing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkContourTriangulator.h>
#include <vtkCutter.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPlane.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkStripper.h>

#include "solver/geometry/TowingTankDomain.h"
#include "solver/geometry/TriSurface.h"

namespace keelson::render {

bool ShipDrawing::empty() const
{
    return surfaces.empty() && !waterplane && !water && !domain;
}

vtkSmartPointer<vtkPolyData> triSurfaceToVtk(const TriSurface& surface)
{
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(surface.nPoints());
    for (Label i = 0; i < surface.nPoints(); ++i) {
        const Vec3& p = surface.points()[static_cast<std::size_t>(i)];
        points->SetPoint(i, p.x(), p.y(), p.z());
    }
    vtkNew<vtkCellArray> triangles;
    triangles->AllocateExact(surface.nTriangles(), 3 * surface.nTriangles());
    for (const TriSurface::Triangle& t : surface.triangles()) {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        triangles->InsertNextCell(3, ids);
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetPolys(triangles);
    return data;
}

vtkSmartPointer<vtkPolyData> waterplaneSection(vtkPolyData* closedSurface, const Vec3& point,
                                               const Vec3& normal)
{
    auto section = vtkSmartPointer<vtkPolyData>::New();
    if (closedSurface == nullptr || closedSurface->GetNumberOfPolys() == 0) return section;
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(point.x(), point.y(), point.z());
    plane->SetNormal(normal.x(), normal.y(), normal.z());
    // A copy sharing the arrays: the cut builds the cell links of its input, which must not
    // touch a surface that another thread may be drawing.
    vtkNew<vtkPolyData> input;
    input->ShallowCopy(closedSurface);
    vtkNew<vtkCutter> cutter;
    cutter->SetInputData(input);
    cutter->SetCutFunction(plane);
    cutter->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    // The cut segments joined into closed loops, the waterline.
    vtkNew<vtkStripper> loops;
    loops->SetInputConnection(cutter->GetOutputPort());
    loops->JoinContiguousSegmentsOn();
    loops->Update();
    if (loops->GetOutput()->GetNumberOfLines() == 0) return section;
    // The loops bound the section; nested loops (a hull with a moon pool) become holes.
    vtkNew<vtkContourTriangulator> fill;
    fill->SetInputConnection(loops->GetOutputPort());
    vtkNew<vtkAppendPolyData> both;
    both->AddInputConnection(fill->GetOutputPort());
    both->AddInputConnection(loops->GetOutputPort());
    both->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    both->Update();
    section->ShallowCopy(both->GetOutput());
    return section;
}

vtkSmartPointer<vtkPolyData> waterRectangle(const Vec3& point, const Vec3& normal, double xMin,
                                            double xMax, double yMin, double yMax)
{
    if (!(std::abs(normal.z()) > 0)) throw std::invalid_argument("waterRectangle: the plane is vertical");
    // z on the plane n.(x - p) = 0.
    const auto height = [&](double x, double y) {
        return point.z() - (normal.x() * (x - point.x()) + normal.y() * (y - point.y())) / normal.z();
    };
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const auto& [x, y] : {std::pair{xMin, yMin}, {xMax, yMin}, {xMax, yMax}, {xMin, yMax}}) {
        points->InsertNextPoint(x, y, height(x, y));
    }
    vtkNew<vtkCellArray> quad;
    const vtkIdType ids[4] = {0, 1, 2, 3};
    quad->InsertNextCell(4, ids);
    auto rectangle = vtkSmartPointer<vtkPolyData>::New();
    rectangle->SetPoints(points);
    rectangle->SetPolys(quad);
    return rectangle;
}

DomainOutline domainOutline(const TowingTankDomain& domain, bool halfDomain)
{
    DomainOutline outline;
    outline.halfDomain = halfDomain;
    outline.min = domain.min;
    outline.max = domain.max;
    for (const RefinementRegion& r : domain.refinements) {
        outline.refinements.push_back({r.name, r.min, r.max});
    }
    return outline;
}

namespace {

constexpr double hullColour[3] = {0.50, 0.60, 0.74};     // grey-blue
constexpr double surfaceColour[3] = {0.78, 0.78, 0.80};  // propeller, rudder, appendages
constexpr double waterColour[3] = {0.16, 0.47, 0.86};
constexpr double waterlineColour[3] = {0.04, 0.20, 0.55};
constexpr double waterplaneOpacity = 0.45;
constexpr double waterOpacity = 0.3;  // the hull below the water stays visible
constexpr double domainColour[3] = {0.20, 0.27, 0.38};
// One colour per refinement region, in the order the domain proposes them.
constexpr double refinementColours[][3] = {
    {0.00, 0.62, 0.60}, {0.80, 0.20, 0.55}, {0.90, 0.55, 0.05}, {0.45, 0.30, 0.75}};

vtkSmartPointer<vtkActor> actorOf(vtkPolyData* data)
{
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

vtkSmartPointer<vtkActor> boxOutline(const Vec3& min, const Vec3& max, const double colour[3],
                                     float width)
{
    vtkNew<vtkOutlineSource> outline;
    const double bounds[6] = {min.x(), max.x(), min.y(), max.y(), min.z(), max.z()};
    outline->SetBounds(bounds);
    outline->Update();
    vtkSmartPointer<vtkActor> actor = actorOf(outline->GetOutput());
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetLineWidth(width);
    actor->GetProperty()->SetLighting(false);
    actor->PickableOff();
    return actor;
}

// The lines or the polygons of a polydata alone, sharing its points.
vtkSmartPointer<vtkPolyData> cellsOf(vtkPolyData* data, bool lines)
{
    auto part = vtkSmartPointer<vtkPolyData>::New();
    part->SetPoints(data->GetPoints());
    if (lines)
        part->SetLines(data->GetLines());
    else
        part->SetPolys(data->GetPolys());
    return part;
}

}  // namespace

std::vector<vtkSmartPointer<vtkProp>> shipActors(const ShipDrawing& ship, float lineWidth)
{
    std::vector<vtkSmartPointer<vtkProp>> props;
    for (const SceneSurface& s : ship.surfaces) {
        if (!s.surface) continue;
        vtkSmartPointer<vtkActor> actor = actorOf(s.surface);
        const double* colour = s.hull ? hullColour : surfaceColour;
        actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
        // Ambient enough that faces seen at a grazing angle keep their colour.
        actor->GetProperty()->SetAmbient(0.4);
        actor->GetProperty()->SetDiffuse(0.6);
        actor->GetProperty()->SetSpecular(0.2);
        actor->GetProperty()->SetSpecularPower(30);
        // CAD exports are not always oriented; both sides lit alike.
        actor->GetProperty()->BackfaceCullingOff();
        props.emplace_back(actor);
    }
    if (ship.waterplane && ship.waterplane->GetNumberOfPoints() > 0) {
        vtkSmartPointer<vtkActor> area = actorOf(cellsOf(ship.waterplane, false));
        area->GetProperty()->SetColor(waterColour[0], waterColour[1], waterColour[2]);
        area->GetProperty()->SetOpacity(waterplaneOpacity);
        area->GetProperty()->SetLighting(false);
        area->PickableOff();
        props.emplace_back(area);
        vtkSmartPointer<vtkActor> line = actorOf(cellsOf(ship.waterplane, true));
        line->GetProperty()->SetColor(waterlineColour[0], waterlineColour[1], waterlineColour[2]);
        line->GetProperty()->SetLineWidth(1.5f * lineWidth);
        line->GetProperty()->SetLighting(false);
        line->PickableOff();
        props.emplace_back(line);
    }
    if (ship.water && ship.water->GetNumberOfPoints() > 0) {
        vtkSmartPointer<vtkActor> water = actorOf(ship.water);
        water->GetProperty()->SetColor(waterColour[0], waterColour[1], waterColour[2]);
        water->GetProperty()->SetOpacity(waterOpacity);
        water->GetProperty()->SetLighting(false);
        water->PickableOff();
        props.emplace_back(water);
    }
    if (ship.domain) {
        props.emplace_back(boxOutline(ship.domain->min, ship.domain->max, domainColour,
                                      1.5f * lineWidth));
        std::size_t k = 0;
        for (const DomainOutline::Region& r : ship.domain->refinements) {
            props.emplace_back(boxOutline(r.min, r.max, refinementColours[k++ % 4], lineWidth));
        }
    }
    return props;
}

std::optional<std::array<double, 6>> shipBounds(const ShipDrawing& ship)
{
    std::optional<std::array<double, 6>> bounds;
    const auto include = [&bounds](const double b[6]) {
        if (!(b[0] <= b[1])) return;  // VTK's uninitialised bounds of empty data
        if (!bounds) {
            bounds = std::array<double, 6>{b[0], b[1], b[2], b[3], b[4], b[5]};
            return;
        }
        for (int i = 0; i < 3; ++i) {
            (*bounds)[2 * i] = std::min((*bounds)[2 * i], b[2 * i]);
            (*bounds)[2 * i + 1] = std::max((*bounds)[2 * i + 1], b[2 * i + 1]);
        }
    };
    for (const SceneSurface& s : ship.surfaces) {
        if (s.surface && s.surface->GetNumberOfPoints() > 0) include(s.surface->GetBounds());
    }
    for (vtkPolyData* data : {ship.waterplane.Get(), ship.water.Get()}) {
        if (data != nullptr && data->GetNumberOfPoints() > 0) include(data->GetBounds());
    }
    if (ship.domain) {
        const double b[6] = {ship.domain->min.x(), ship.domain->max.x(), ship.domain->min.y(),
                             ship.domain->max.y(), ship.domain->min.z(), ship.domain->max.z()};
        include(b);
    }
    return bounds;
}

double polygonArea(vtkPolyData* data)
{
    if (data == nullptr || data->GetPolys() == nullptr) return 0;
    double area = 0;
    vtkNew<vtkIdList> ids;
    vtkCellArray* polys = data->GetPolys();
    polys->InitTraversal();
    while (polys->GetNextCell(ids)) {
        // Newell's vector area, exact for a planar polygon: A n = (1/2) sum p_i x p_i+1.
        // Taken about the polygon's first corner, which keeps the round-off of the cross
        // products to the polygon's size rather than its distance from the origin.
        Vec3 vectorArea = Vec3::Zero();
        const vtkIdType n = ids->GetNumberOfIds();
        double origin[3];
        data->GetPoint(ids->GetId(0), origin);
        const Vec3 o(origin[0], origin[1], origin[2]);
        for (vtkIdType i = 1; i + 1 < n; ++i) {
            double a[3], b[3];
            data->GetPoint(ids->GetId(i), a);
            data->GetPoint(ids->GetId(i + 1), b);
            vectorArea += (Vec3(a[0], a[1], a[2]) - o).cross(Vec3(b[0], b[1], b[2]) - o);
        }
        area += 0.5 * vectorArea.norm();
    }
    return area;
}

}  // namespace keelson::render
