#include "io/render/SceneLayers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include <vtkArrowSource.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellDataToPointData.h>
#include <vtkContourFilter.h>
#include <vtkCutter.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkGlyph3D.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkProbeFilter.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

namespace keelson::render::layers {

namespace {

void addElevation(vtkPolyData* surface, const Vec3& up)
{
    vtkNew<vtkDoubleArray> elevation;
    elevation->SetName("elevation");
    const vtkIdType n = surface->GetNumberOfPoints();
    elevation->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) {
        double x[3];
        surface->GetPoint(i, x);
        elevation->SetValue(i, up.dot(Vec3(x[0], x[1], x[2])));
    }
    surface->GetPointData()->AddArray(elevation);
    surface->GetPointData()->SetActiveScalars("elevation");
}

// Two unit vectors spanning the plane with normal n.
std::pair<Vec3, Vec3> planeAxes(const Vec3& n)
{
    const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 a = (helper - helper.dot(n) * n).normalized();
    return {a, n.cross(a)};
}

}  // namespace

vtkDataArray* requireCellArray(vtkDataSet* data, const FieldAppearance& field)
{
    for (const std::string& name : field.arrayNames) {
        if (vtkDataArray* array = data->GetCellData()->GetArray(name.c_str())) return array;
    }
    std::string present;
    for (int i = 0; i < data->GetCellData()->GetNumberOfArrays(); ++i) {
        const char* name = data->GetCellData()->GetArrayName(i);
        present += std::string(present.empty() ? "" : ", ") + (name ? name : "?");
    }
    throw std::invalid_argument(
        "figure: the results have no field '" + field.key + "' (looked for '" +
        field.arrayNames.front() +
        "'); the cell fields written are: " + (present.empty() ? std::string("none") : present));
}

std::optional<Vec3> storedGravity(vtkDataSet* data)
{
    vtkDataArray* g = data->GetFieldData()->GetArray("gravity");
    if (g == nullptr || g->GetNumberOfComponents() != 3 || g->GetNumberOfTuples() < 1) {
        return std::nullopt;
    }
    const double* v = g->GetTuple3(0);
    const Vec3 gravity(v[0], v[1], v[2]);
    if (!(gravity.norm() > 0)) return std::nullopt;
    return gravity;
}

std::optional<Vec3> thicknessDirection(vtkPolyData* boundary)
{
    if (boundary == nullptr) return std::nullopt;
    if (vtkDataArray* stored = boundary->GetFieldData()->GetArray("thicknessDirection")) {
        if (stored->GetNumberOfComponents() == 3 && stored->GetNumberOfTuples() > 0) {
            const double* v = stored->GetTuple3(0);
            const Vec3 normal(v[0], v[1], v[2]);
            if (normal.norm() > 0) return normal.normalized();
        }
    }
    for (const PatchInfo& patch : patchInfo(boundary)) {
        if (patch.type != "empty") continue;
        vtkSmartPointer<vtkPolyData> faces = selectPatches(boundary, {patch.index});
        if (faces->GetNumberOfCells() == 0) continue;
        // Newell's formula for the first face's normal.
        vtkNew<vtkIdList> ids;
        faces->GetCellPoints(0, ids);
        Vec3 normal = Vec3::Zero();
        for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
            double a[3], b[3];
            faces->GetPoint(ids->GetId(i), a);
            faces->GetPoint(ids->GetId((i + 1) % ids->GetNumberOfIds()), b);
            normal += Vec3(a[0], a[1], a[2]).cross(Vec3(b[0], b[1], b[2]));
        }
        if (normal.norm() > 0) return normal.normalized();
    }
    return std::nullopt;
}

vtkSmartPointer<vtkDataSet> withPointData(vtkUnstructuredGrid* cells,
                                          const std::vector<std::string>& arrayNames)
{
    vtkNew<vtkCellDataToPointData> toPoints;
    toPoints->SetInputData(cells);
    toPoints->ProcessAllArraysOff();
    for (const std::string& name : arrayNames) toPoints->AddCellDataArray(name.c_str());
    toPoints->PassCellDataOn();
    toPoints->Update();
    vtkSmartPointer<vtkDataSet> result;
    result.TakeReference(toPoints->GetOutput()->NewInstance());
    result->ShallowCopy(toPoints->GetOutput());
    return result;
}

vtkSmartPointer<vtkPolyData> isoSurface(vtkDataSet* pointData, const std::string& arrayName,
                                        double value, const Vec3& up)
{
    vtkNew<vtkContourFilter> contour;
    contour->SetInputData(pointData);
    contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                    arrayName.c_str());
    contour->SetValue(0, value);
    contour->ComputeScalarsOff();
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(contour->GetOutputPort());
    normals->SplittingOff();
    normals->ConsistencyOn();
    normals->Update();
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    surface->ShallowCopy(normals->GetOutput());
    addElevation(surface, up);
    return surface;
}

vtkSmartPointer<vtkPolyData> planeCut(vtkDataSet* data, const Vec3& origin, const Vec3& normal)
{
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(origin.data());
    plane->SetNormal(normal.data());
    vtkNew<vtkCutter> cutter;
    cutter->SetInputData(data);
    cutter->SetCutFunction(plane);
    cutter->GenerateTrianglesOff();
    cutter->Update();
    auto slice = vtkSmartPointer<vtkPolyData>::New();
    slice->ShallowCopy(cutter->GetOutput());
    return slice;
}

vtkSmartPointer<vtkPolyData> isoLines(vtkPolyData* slice, const std::string& arrayName,
                                      double value, const Vec3& up)
{
    vtkNew<vtkContourFilter> contour;
    contour->SetInputData(slice);
    contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                    arrayName.c_str());
    contour->SetValue(0, value);
    contour->ComputeScalarsOff();
    contour->Update();
    auto lines = vtkSmartPointer<vtkPolyData>::New();
    lines->ShallowCopy(contour->GetOutput());
    addElevation(lines, up);
    return lines;
}

vtkSmartPointer<vtkPolyData> velocityArrows(vtkUnstructuredGrid* cells,
                                            const std::string& arrayName, const Vec3& origin,
                                            const Vec3& normal, int arrowsAlongLongestSide)
{
    const Vec3 n = normal.normalized();
    const auto [a, b] = planeAxes(n);
    // The extent of the domain in the plane's two directions.
    double bounds[6];
    cells->GetBounds(bounds);
    double aMin = 1e300, aMax = -1e300, bMin = 1e300, bMax = -1e300;
    for (int i = 0; i < 8; ++i) {
        const Vec3 c(bounds[(i & 1) ? 1 : 0], bounds[(i & 2) ? 3 : 2], bounds[(i & 4) ? 5 : 4]);
        aMin = std::min(aMin, (c - origin).dot(a));
        aMax = std::max(aMax, (c - origin).dot(a));
        bMin = std::min(bMin, (c - origin).dot(b));
        bMax = std::max(bMax, (c - origin).dot(b));
    }
    const double longest = std::max(aMax - aMin, bMax - bMin);
    const double spacing = longest / std::max(arrowsAlongLongestSide, 2);
    const int na = std::max(1, static_cast<int>(std::floor((aMax - aMin) / spacing)));
    const int nb = std::max(1, static_cast<int>(std::floor((bMax - bMin) / spacing)));
    vtkNew<vtkPoints> samplePoints;
    for (int j = 0; j < nb; ++j) {
        for (int i = 0; i < na; ++i) {
            // Cell-centred samples: half a spacing in from the domain's edges.
            const double sa = aMin + (aMax - aMin) * (i + 0.5) / na;
            const double sb = bMin + (bMax - bMin) * (j + 0.5) / nb;
            const Vec3 x = origin + sa * a + sb * b;
            samplePoints->InsertNextPoint(x.data());
        }
    }
    vtkNew<vtkPolyData> samples;
    samples->SetPoints(samplePoints);

    vtkNew<vtkProbeFilter> probe;
    probe->SetInputData(samples);
    probe->SetSourceData(cells);
    probe->Update();
    vtkDataSet* probed = probe->GetOutput();
    vtkDataArray* sampled = probed->GetPointData()->GetArray(arrayName.c_str());
    vtkDataArray* valid = probed->GetPointData()->GetArray(probe->GetValidPointMaskArrayName());

    // Keep the points inside the mesh; project the vectors onto the plane.
    vtkNew<vtkPoints> arrowPoints;
    vtkNew<vtkDoubleArray> vectors;
    vectors->SetName("arrow");
    vectors->SetNumberOfComponents(3);
    double largest = 0;
    for (vtkIdType i = 0; sampled != nullptr && i < probed->GetNumberOfPoints(); ++i) {
        if (valid != nullptr && valid->GetTuple1(i) == 0) continue;
        const double* u = sampled->GetTuple3(i);
        Vec3 v(u[0], u[1], u[2]);
        v -= v.dot(n) * n;
        largest = std::max(largest, v.norm());
        arrowPoints->InsertNextPoint(probed->GetPoint(i));
        vectors->InsertNextTuple3(v.x(), v.y(), v.z());
    }
    vtkNew<vtkPolyData> field;
    field->SetPoints(arrowPoints);
    field->GetPointData()->SetVectors(vectors);

    vtkNew<vtkArrowSource> arrow;
    arrow->SetTipResolution(12);
    arrow->SetShaftResolution(12);
    arrow->SetTipLength(0.35);
    arrow->SetTipRadius(0.15);
    arrow->SetShaftRadius(0.05);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetInputData(field);
    glyphs->SetSourceConnection(arrow->GetOutputPort());
    glyphs->SetVectorModeToUseVector();
    glyphs->SetScaleModeToScaleByVector();
    glyphs->OrientOn();
    glyphs->SetScaleFactor(largest > 0 ? 0.9 * spacing / largest : 0.0);
    glyphs->Update();
    auto result = vtkSmartPointer<vtkPolyData>::New();
    result->ShallowCopy(glyphs->GetOutput());
    return result;
}

std::vector<PatchInfo> patchInfo(vtkPolyData* boundary)
{
    std::vector<PatchInfo> patches;
    if (boundary == nullptr) return patches;
    auto* names =
        vtkStringArray::SafeDownCast(boundary->GetFieldData()->GetAbstractArray("patchNames"));
    auto* types =
        vtkStringArray::SafeDownCast(boundary->GetFieldData()->GetAbstractArray("patchTypes"));
    if (names == nullptr || types == nullptr) return patches;
    for (vtkIdType p = 0; p < names->GetNumberOfValues(); ++p) {
        PatchInfo info;
        info.index = static_cast<int>(p);
        info.name = names->GetValue(p);
        info.type = p < types->GetNumberOfValues() ? types->GetValue(p) : "patch";
        patches.push_back(info);
    }
    return patches;
}

namespace {

// Whether a face lies on the box: all its points share one of the box's six planes (to
// 1e-6 of the box's diagonal).
class BoxTest {
public:
    BoxTest(vtkPolyData* boundary, const std::array<double, 6>& domain)
        : boundary_(boundary), domain_(domain)
    {
        double diagonal = 0;
        for (int d = 0; d < 3; ++d) diagonal += std::pow(domain[2 * d + 1] - domain[2 * d], 2);
        tolerance_ = 1e-6 * std::sqrt(diagonal);
    }
    bool operator()(vtkIdList* ids) const
    {
        for (int side = 0; side < 6; ++side) {
            bool all = true;
            for (vtkIdType i = 0; i < ids->GetNumberOfIds() && all; ++i) {
                double x[3];
                boundary_->GetPoint(ids->GetId(i), x);
                all = std::abs(x[side / 2] - domain_[side]) <= tolerance_;
            }
            if (all) return true;
        }
        return false;
    }

private:
    vtkPolyData* boundary_;
    std::array<double, 6> domain_;
    double tolerance_ = 0;
};

// Faces of one selection being gathered, with their patch numbers.
struct FaceSet {
    vtkNew<vtkCellArray> polygons;
    vtkNew<vtkIntArray> patch;
    // A boundary cell array whose values go along with the faces (or none).
    vtkDataArray* source = nullptr;
    vtkSmartPointer<vtkDoubleArray> values;
    void carry(vtkDataArray* array)
    {
        if (array == nullptr) return;
        source = array;
        values = vtkSmartPointer<vtkDoubleArray>::New();
        values->SetName(array->GetName());
        values->SetNumberOfComponents(array->GetNumberOfComponents());
    }
    void add(vtkIdList* ids, int p, vtkIdType face)
    {
        polygons->InsertNextCell(ids);
        patch->InsertNextValue(p);
        if (source != nullptr) values->InsertNextTuple(source->GetTuple(face));
    }
    vtkSmartPointer<vtkPolyData> polyData(vtkPoints* points)
    {
        auto data = vtkSmartPointer<vtkPolyData>::New();
        data->SetPoints(points);
        data->SetPolys(polygons);
        patch->SetName("patch");
        data->GetCellData()->AddArray(patch);
        if (values) data->GetCellData()->AddArray(values);
        return data;
    }
};

}  // namespace

vtkSmartPointer<vtkPolyData> selectPatches(vtkPolyData* boundary, const std::vector<int>& patches,
                                           FacePlacement placement,
                                           const std::array<double, 6>& domain,
                                           const std::string& carried)
{
    FaceSet selected;
    if (!carried.empty()) selected.carry(boundary->GetCellData()->GetArray(carried.c_str()));
    vtkDataArray* index = boundary->GetCellData()->GetArray("patch");
    const BoxTest onBox(boundary, domain);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; index != nullptr && c < boundary->GetNumberOfCells(); ++c) {
        const int p = static_cast<int>(index->GetTuple1(c));
        if (std::find(patches.begin(), patches.end(), p) == patches.end()) continue;
        boundary->GetCellPoints(c, ids);
        if (placement != FacePlacement::Any &&
            onBox(ids) != (placement == FacePlacement::OnDomainBox)) {
            continue;
        }
        selected.add(ids, p, c);
    }
    return selected.polyData(boundary->GetPoints());
}

std::vector<PatchFaces> facesByPatch(vtkPolyData* boundary, int patchCount,
                                     const std::array<double, 6>& domain)
{
    const auto n = static_cast<std::size_t>(std::max(0, patchCount));
    std::vector<FaceSet> onBoxFaces(n), insideFaces(n);
    vtkDataArray* index = boundary->GetCellData()->GetArray("patch");
    const BoxTest onBox(boundary, domain);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; index != nullptr && c < boundary->GetNumberOfCells(); ++c) {
        const int p = static_cast<int>(index->GetTuple1(c));
        if (p < 0 || p >= patchCount) continue;
        boundary->GetCellPoints(c, ids);
        (onBox(ids) ? onBoxFaces : insideFaces)[static_cast<std::size_t>(p)].add(ids, p, c);
    }
    std::vector<PatchFaces> faces(n);
    for (std::size_t p = 0; p < n; ++p) {
        faces[p].onBox = onBoxFaces[p].polyData(boundary->GetPoints());
        faces[p].inside = insideFaces[p].polyData(boundary->GetPoints());
    }
    return faces;
}

vtkSmartPointer<vtkPolyData> diskAnnuli(const std::vector<DiskOutline>& disks)
{
    constexpr int segments = 64;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> quads;
    for (const DiskOutline& d : disks) {
        const Vec3 n = d.axis.normalized();
        // Two unit vectors spanning the disk's plane.
        const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
        const Vec3 e1 = n.cross(helper).normalized();
        const Vec3 e2 = n.cross(e1);
        const vtkIdType first = points->GetNumberOfPoints();
        for (int i = 0; i < segments; ++i) {
            const double angle = 2 * 3.14159265358979323846 * i / segments;
            const Vec3 radial = std::cos(angle) * e1 + std::sin(angle) * e2;
            const Vec3 inner = d.centre + d.hubRadius * radial;
            const Vec3 outer = d.centre + d.tipRadius * radial;
            points->InsertNextPoint(inner.x(), inner.y(), inner.z());
            points->InsertNextPoint(outer.x(), outer.y(), outer.z());
        }
        for (int i = 0; i < segments; ++i) {
            const vtkIdType a = first + 2 * i, b = first + 2 * ((i + 1) % segments);
            const vtkIdType quad[4] = {a, a + 1, b + 1, b};
            quads->InsertNextCell(4, quad);
        }
    }
    auto annuli = vtkSmartPointer<vtkPolyData>::New();
    annuli->SetPoints(points);
    annuli->SetPolys(quads);
    return annuli;
}

}  // namespace keelson::render::layers
