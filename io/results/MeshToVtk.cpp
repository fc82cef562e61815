#include "io/results/MeshToVtk.h"

#include <algorithm>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

namespace keelson::results {

namespace {

vtkSmartPointer<vtkPoints> toVtkPoints(const PolyMesh& mesh)
{
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(mesh.nPoints());
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Vec3& x = mesh.points()[p];
        points->SetPoint(p, x.x(), x.y(), x.z());
    }
    return points;
}

}  // namespace

std::optional<std::array<Label, 8>> hexahedronPoints(const PolyMesh& mesh, Label cell)
{
    const auto faces = mesh.cellFaces()[cell];
    if (faces.size() != 6) return std::nullopt;
    for (Label f : faces) {
        if (mesh.faces()[f].size() != 4) return std::nullopt;
    }
    // The owner's face normal points out of the owner, so the owner reads its first
    // face backwards to get the inward normal VTK wants for points 0-3.
    const Label baseFace = faces[0];
    std::array<Label, 4> base{};
    const PolyMesh::FaceRef baseLoop = mesh.faces()[baseFace];
    const bool owned = mesh.owner()[baseFace] == cell;
    for (int i = 0; i < 4; ++i) base[i] = owned ? baseLoop[3 - i] : baseLoop[i];

    // Each base point has exactly one edge that leaves the base face, and its far end is
    // the point above it.
    std::array<Label, 8> hex{};
    std::copy(base.begin(), base.end(), hex.begin());
    const auto inBase = [&](Label p) {
        return std::find(base.begin(), base.end(), p) != base.end();
    };
    for (int i = 0; i < 4; ++i) {
        Label above = -1;
        for (Label f : faces) {
            if (f == baseFace) continue;
            const PolyMesh::FaceRef loop = mesh.faces()[f];
            for (int k = 0; k < 4; ++k) {
                if (loop[k] != base[i]) continue;
                for (Label candidate : {loop[(k + 1) % 4], loop[(k + 3) % 4]}) {
                    if (inBase(candidate)) continue;
                    if (above != -1 && above != candidate) return std::nullopt;
                    above = candidate;
                }
            }
        }
        if (above == -1) return std::nullopt;
        hex[4 + i] = above;
    }
    std::array<Label, 8> sorted = hex;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return std::nullopt;
    return hex;
}

vtkSmartPointer<vtkUnstructuredGrid> cellsToVtk(const PolyMesh& mesh)
{
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->SetPoints(toVtkPoints(mesh));
    grid->Allocate(mesh.nCells());
    std::vector<vtkIdType> cellPoints;
    std::vector<vtkIdType> faceStream;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        if (const auto hex = hexahedronPoints(mesh, c)) {
            const vtkIdType ids[8] = {(*hex)[0], (*hex)[1], (*hex)[2], (*hex)[3],
                                      (*hex)[4], (*hex)[5], (*hex)[6], (*hex)[7]};
            grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
            continue;
        }
        // VTK_POLYHEDRON: the cell's distinct points, then each face as
        // (n, p_1 ... p_n) with its normal pointing out of the cell.
        const auto faces = mesh.cellFaces()[c];
        cellPoints.clear();
        faceStream.clear();
        for (Label f : faces) {
            const PolyMesh::FaceRef loop = mesh.faces()[f];
            faceStream.push_back(static_cast<vtkIdType>(loop.size()));
            if (mesh.owner()[f] == c) {
                faceStream.insert(faceStream.end(), loop.begin(), loop.end());
            } else {
                faceStream.insert(faceStream.end(), loop.rbegin(), loop.rend());
            }
            cellPoints.insert(cellPoints.end(), loop.begin(), loop.end());
        }
        std::sort(cellPoints.begin(), cellPoints.end());
        cellPoints.erase(std::unique(cellPoints.begin(), cellPoints.end()), cellPoints.end());
        grid->InsertNextCell(VTK_POLYHEDRON, static_cast<vtkIdType>(cellPoints.size()),
                             cellPoints.data(), static_cast<vtkIdType>(faces.size()),
                             faceStream.data());
    }
    return grid;
}

vtkSmartPointer<vtkPolyData> boundaryToVtk(const PolyMesh& mesh)
{
    // Only the points on the boundary, renumbered in the order they are first met.
    std::vector<vtkIdType> localPoint(static_cast<std::size_t>(mesh.nPoints()), -1);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkCellArray> polygons;
    vtkNew<vtkIntArray> patchIndex;
    patchIndex->SetName("patch");
    vtkIdType nKept = 0;
    for (const Patch& patch : mesh.patches()) {
        if (patch.type != PatchType::Empty) nKept += patch.size;
    }
    patchIndex->SetNumberOfValues(nKept);
    vtkIdType written = 0;
    vtkNew<vtkStringArray> names;
    names->SetName("patchNames");
    vtkNew<vtkStringArray> types;
    types->SetName("patchTypes");
    std::vector<vtkIdType> ids;
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        const Patch& patch = mesh.patches()[p];
        names->InsertNextValue(patch.name);
        types->InsertNextValue(toString(patch.type));
        if (patch.type == PatchType::Empty) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const PolyMesh::FaceRef loop = mesh.faces()[f];
            ids.clear();
            for (Label point : loop) {
                vtkIdType& local = localPoint[static_cast<std::size_t>(point)];
                if (local < 0) {
                    const Vec3& x = mesh.points()[point];
                    local = points->InsertNextPoint(x.x(), x.y(), x.z());
                }
                ids.push_back(local);
            }
            polygons->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
            patchIndex->SetValue(written++, static_cast<int>(p));
        }
    }
    surface->SetPoints(points);
    surface->SetPolys(polygons);
    surface->GetCellData()->AddArray(patchIndex);
    surface->GetFieldData()->AddArray(names);
    surface->GetFieldData()->AddArray(types);
    // The faces left out still say which way a 2D mesh is thin (the figures look along it).
    for (const Patch& patch : mesh.patches()) {
        if (patch.type != PatchType::Empty || patch.size == 0) continue;
        const Vec3 normal = mesh.faceAreas()[patch.start].normalized();
        vtkNew<vtkDoubleArray> thickness;
        thickness->SetName("thicknessDirection");
        thickness->SetNumberOfComponents(3);
        thickness->InsertNextTuple3(normal.x(), normal.y(), normal.z());
        surface->GetFieldData()->AddArray(thickness);
        break;
    }
    return surface;
}

LabelList boundaryFacesToVtk(const PolyMesh& mesh)
{
    LabelList kept;
    for (const Patch& patch : mesh.patches()) {
        if (patch.type == PatchType::Empty) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            kept.push_back(f - mesh.nInternalFaces());
        }
    }
    return kept;
}

}  // namespace keelson::results
