#pragma once
// The building blocks of Scene (internal to io/render): each function makes the VTK data
// of one layer from the result, eagerly (the pipeline runs once per build).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "io/render/DiskOutline.h"
#include "io/render/FieldAppearance.h"
#include "solver/core/Types.h"

class vtkDataArray;
class vtkDataSet;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace keelson::render::layers {

// The cell array of `field` in `data` (first of its arrayNames present). Throws
// std::invalid_argument naming the arrays there are when none is.
vtkDataArray* requireCellArray(vtkDataSet* data, const FieldAppearance& field);

// The "gravity" field data of the results, if there is a non-zero one.
std::optional<Vec3> storedGravity(vtkDataSet* data);

// The direction a 2D mesh is one cell thick: the boundary's "thicknessDirection" field data
// (results::boundaryToVtk), or in results written before it was, the unit normal of the
// faces of its "empty" patches; none for a 3D mesh.
std::optional<Vec3> thicknessDirection(vtkPolyData* boundary);

// `cells` with point data interpolated from the cell arrays `arrayNames` (cell data kept).
vtkSmartPointer<vtkDataSet> withPointData(vtkUnstructuredGrid* cells,
                                          const std::vector<std::string>& arrayNames);

// The iso-surface `arrayName` = value of point data, with smooth normals and an
// "elevation" point array (x . up).
vtkSmartPointer<vtkPolyData> isoSurface(vtkDataSet* pointData, const std::string& arrayName,
                                        double value, const Vec3& up);

// The cut of `data` by a plane; carries cell and point data.
vtkSmartPointer<vtkPolyData> planeCut(vtkDataSet* data, const Vec3& origin, const Vec3& normal);

// The contour lines `arrayName` = value of a slice's point data, with "elevation".
vtkSmartPointer<vtkPolyData> isoLines(vtkPolyData* slice, const std::string& arrayName,
                                      double value, const Vec3& up);

// Velocity arrows on a regular grid of about `arrowsAlongLongestSide` points across the
// slice's extent in its plane, the vectors projected onto the plane and scaled so the
// longest is 0.9 grid spacings.
vtkSmartPointer<vtkPolyData> velocityArrows(vtkUnstructuredGrid* cells,
                                            const std::string& arrayName, const Vec3& origin,
                                            const Vec3& normal, int arrowsAlongLongestSide);

// The patches of a boundary written by results::boundaryToVtk.
struct PatchInfo {
    int index = 0;
    std::string name;
    std::string type;  // "wall", "patch", "symmetry", "empty", "wedge"
};
// The annuli of actuator disks as polygons (64 quads around each), for the scene.
vtkSmartPointer<vtkPolyData> diskAnnuli(const std::vector<DiskOutline>& disks);

std::vector<PatchInfo> patchInfo(vtkPolyData* boundary);

// Which faces of the chosen patches selectPatches keeps: all, only those lying in a plane
// of the domain's bounding box (tank walls), or only the others (a hull).
enum class FacePlacement { Any, OnDomainBox, InsideDomain };

// The faces of `patches` (indices) with the given placement, sharing the boundary's points,
// with the boundary's "patch" cell array (what a pick reads) and, when `carried` names one
// of the boundary's cell arrays, that array's values of the faces kept.
vtkSmartPointer<vtkPolyData> selectPatches(vtkPolyData* boundary, const std::vector<int>& patches,
                                           FacePlacement placement = FacePlacement::Any,
                                           const std::array<double, 6>& domain = {},
                                           const std::string& carried = {});

// Every patch's faces in one pass over the boundary: those on the domain's bounding box
// (tank walls, inlets, outlets, atmosphere, symmetry planes) and those inside (a body), each
// with the "patch" cell array; indexed by patch.
struct PatchFaces {
    vtkSmartPointer<vtkPolyData> onBox, inside;
};
std::vector<PatchFaces> facesByPatch(vtkPolyData* boundary, int patchCount,
                                     const std::array<double, 6>& domain);

}  // namespace keelson::render::layers
