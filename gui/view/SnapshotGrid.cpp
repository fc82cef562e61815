#include "gui/view/SnapshotGrid.h"

#include <stdexcept>
#include <string>

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include "io/results/ResultsLayout.h"

namespace keelson::gui {

namespace {

void checkSize(std::size_t size, vtkIdType cells, const char* name)
{
    if (static_cast<vtkIdType>(size) != cells) {
        throw std::invalid_argument(std::string("snapshot field '") + name + "' has " + std::to_string(size) +
                                    " values for " + std::to_string(cells) + " cells");
    }
}

void addScalars(vtkUnstructuredGrid* grid, const char* name, const ScalarList& values)
{
    checkSize(values.size(), grid->GetNumberOfCells(), name);
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
    grid->GetCellData()->AddArray(array);
}

void addVectors(vtkUnstructuredGrid* grid, const char* name, const VectorList& values)
{
    checkSize(values.size(), grid->GetNumberOfCells(), name);
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double v[3] = {values[i].x(), values[i].y(), values[i].z()};
        array->SetTypedTuple(static_cast<vtkIdType>(i), v);
    }
    grid->GetCellData()->AddArray(array);
}

}  // namespace

vtkSmartPointer<vtkUnstructuredGrid> gridWithFields(const MeshSnapshot& mesh, const FieldSnapshot& fields)
{
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->ShallowCopy(mesh.cells);
    if (!fields.points.empty()) {
        // A moving mesh: the same cells on the points of this moment (the snapshot's own
        // vtkPoints, so the shared mesh keeps its own).
        if (static_cast<vtkIdType>(fields.points.size()) != mesh.cells->GetNumberOfPoints()) {
            throw std::invalid_argument("snapshot has " + std::to_string(fields.points.size()) +
                                        " points for a mesh of " +
                                        std::to_string(mesh.cells->GetNumberOfPoints()));
        }
        vtkNew<vtkPoints> points;
        points->SetNumberOfPoints(static_cast<vtkIdType>(fields.points.size()));
        for (std::size_t i = 0; i < fields.points.size(); ++i) {
            const Vec3& x = fields.points[i];
            points->SetPoint(static_cast<vtkIdType>(i), x.x(), x.y(), x.z());
        }
        grid->SetPoints(points);
    }
    addScalars(grid, results::fieldNames::alpha, fields.alpha);
    addScalars(grid, results::fieldNames::pressure, fields.p);
    addScalars(grid, results::fieldNames::pressureRgh, fields.pRgh);
    addVectors(grid, results::fieldNames::velocity, fields.U);
    return grid;
}

}  // namespace keelson::gui
