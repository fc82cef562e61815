// The live view's grid of a snapshot (gui/view/SnapshotGrid.h): the fields go onto the
// run's cells, and on a moving mesh the cells sit on the snapshot's points, while the
// mesh shared by every snapshot keeps its own.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkUnstructuredGrid.h>

#include "gui/run/RunSnapshot.h"
#include "gui/view/SnapshotGrid.h"
#include "io/results/MeshToVtk.h"
#include "tests/support/UnitSquareMesh.h"

using namespace keelson;
using namespace keelson::gui;

namespace {

FieldSnapshot fieldsFor(const PolyMesh& mesh)
{
    FieldSnapshot f;
    f.alpha.assign(mesh.nCells(), 0.5);
    f.p.assign(mesh.nCells(), 1.0);
    f.pRgh.assign(mesh.nCells(), 2.0);
    f.U.assign(mesh.nCells(), Vec3(1, 0, 0));
    return f;
}

}  // namespace

TEST(SnapshotGrid, FixedMeshKeepsTheRunsPoints)
{
    const PolyMesh mesh = test::unitSquareMesh(4);
    MeshSnapshot snapshot;
    snapshot.cells = results::cellsToVtk(mesh);
    const auto grid = gridWithFields(snapshot, fieldsFor(mesh));
    EXPECT_EQ(grid->GetPoints(), snapshot.cells->GetPoints());  // shared, not copied
    EXPECT_NE(grid->GetCellData()->GetArray("alpha"), nullptr);
}

TEST(SnapshotGrid, MovingMeshShowsTheSnapshotsPointsAndLeavesTheMeshAlone)
{
    const PolyMesh mesh = test::unitSquareMesh(4);
    MeshSnapshot snapshot;
    snapshot.cells = results::cellsToVtk(mesh);
    FieldSnapshot fields = fieldsFor(mesh);
    fields.points = mesh.points();
    for (Vec3& x : fields.points) x += Vec3(0, 0.25, 0);  // the mesh moved up 0.25 m
    const auto grid = gridWithFields(snapshot, fields);
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
        EXPECT_DOUBLE_EQ(grid->GetPoint(i)[1], mesh.points()[i].y() + 0.25);
        EXPECT_DOUBLE_EQ(snapshot.cells->GetPoint(i)[1], mesh.points()[i].y());
    }
    fields.points.pop_back();
    EXPECT_THROW(gridWithFields(snapshot, fields), std::invalid_argument);
}
