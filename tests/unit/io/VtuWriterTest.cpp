// VTU/VTP writing of a PolyMesh with fields (io/results/VtuWriter.h, MeshToVtk.h).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "io/results/MeshToVtk.h"
#include "io/results/VtuWriter.h"
#include "tests/image/HexBlockMesh.h"

namespace keelson {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name)
{
    const fs::path dir =
        fs::path(KEELSON_BINARY_DIR) / "tests" / "scratch" / ("VtuWriterTest_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// A sheared, stretched block: its faces stay planar, so VTK's view of each cell must give
// exactly the mesh's volume, and a wrongly ordered hexahedron shows as a wrong volume.
PolyMesh shearedBlock()
{
    testing::HexBlock block;
    block.max = Vec3(3, 2, 1);
    block.cells = {3, 2, 2};
    const PolyMesh box = testing::buildHexBlock(block);
    VectorList points = box.points();
    Eigen::Matrix3d map;
    map << 1.0, 0.3, 0.1, 0.0, 1.5, 0.2, 0.0, 0.0, 0.7;
    for (Vec3& p : points) p = map * p;
    return PolyMesh(points, box.faces(), box.owner(), box.neighbour(), box.patches());
}

// The volume a cell's VTK faces enclose, V = 1/3 sum_f x_f . S_f (divergence theorem; any
// point x_f of a planar face will do), with the area vector S_f from the face's point order
// in VTK's convention: it comes out as the volume only if VTK's faces point outwards.
double volumeOfVtkFaces(vtkCell* cell)
{
    double volume = 0;
    for (int f = 0; f < cell->GetNumberOfFaces(); ++f) {
        vtkCell* face = cell->GetFace(f);
        vtkPoints* p = face->GetPoints();
        const vtkIdType n = face->GetNumberOfPoints();
        Vec3 area = Vec3::Zero();
        for (vtkIdType i = 0; i < n; ++i) {
            area += 0.5 * Vec3(p->GetPoint(i)).cross(Vec3(p->GetPoint((i + 1) % n)));
        }
        volume += Vec3(p->GetPoint(0)).dot(area) / 3.0;
    }
    return volume;
}

TEST(VtuWriter, HexahedraHaveVtkOrderingAndTheMeshVolumes)
{
    const PolyMesh mesh = shearedBlock();
    vtkSmartPointer<vtkUnstructuredGrid> grid = results::cellsToVtk(mesh);
    ASSERT_EQ(grid->GetNumberOfCells(), mesh.nCells());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        EXPECT_EQ(grid->GetCellType(c), VTK_HEXAHEDRON) << "cell " << c;
        // Round-off of sums of O(1) terms.
        EXPECT_NEAR(volumeOfVtkFaces(grid->GetCell(c)), mesh.cellVolumes()[c], 1e-12)
            << "cell " << c;
    }
}

TEST(VtuWriter, OtherCellsBecomePolyhedraWithOutwardFaces)
{
    // A hexahedron whose top is split into two triangles: seven faces, so no VTK_HEXAHEDRON.
    const VectorList points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const std::vector<PolyMesh::Face> faces = {
        {0, 3, 2, 1}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    const PolyMesh mesh(points, faces, LabelList(7, 0), {}, {{"walls", PatchType::Wall, 0, 7}});
    ASSERT_FALSE(results::hexahedronPoints(mesh, 0).has_value());
    vtkSmartPointer<vtkUnstructuredGrid> grid = results::cellsToVtk(mesh);
    ASSERT_EQ(grid->GetCellType(0), VTK_POLYHEDRON);
    EXPECT_EQ(grid->GetCell(0)->GetNumberOfFaces(), 7);
    EXPECT_NEAR(volumeOfVtkFaces(grid->GetCell(0)), 1.0, 1e-14);
}

TEST(VtuWriter, WrittenFieldsReadBackIdentically)
{
    const PolyMesh mesh = shearedBlock();
    ScalarList alpha(mesh.nCells());
    VectorList U(mesh.nCells());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        alpha[c] = 1.0 / (c + 3.0);  // not representable in few digits
        U[c] = Vec3(std::sqrt(c + 2.0), -1e-300 * c, 1e300 / (c + 1));
    }
    const fs::path file = scratch("roundTrip") / "cells.vtu";
    results::writeVtu(mesh, {{{"alpha", &alpha}}, {{"U", &U}}}, {0.35, Vec3(0, -9.81, 0)}, file);

    // Binary, appended, zlib-compressed (not base64 or ASCII).
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(text.str().find("format=\"appended\""), std::string::npos);
    EXPECT_NE(text.str().find("encoding=\"raw\""), std::string::npos);

    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    vtkUnstructuredGrid* read = reader->GetOutput();
    ASSERT_EQ(read->GetNumberOfCells(), mesh.nCells());
    ASSERT_EQ(read->GetNumberOfPoints(), mesh.nPoints());
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        EXPECT_EQ(Vec3(read->GetPoint(p)), mesh.points()[p]);
    }
    vtkDataArray* readAlpha = read->GetCellData()->GetArray("alpha");
    vtkDataArray* readU = read->GetCellData()->GetArray("U");
    ASSERT_NE(readAlpha, nullptr);
    ASSERT_NE(readU, nullptr);
    ASSERT_EQ(readU->GetNumberOfComponents(), 3);
    // Bit-identical: binary doubles, lossless compression.
    for (Label c = 0; c < mesh.nCells(); ++c) {
        EXPECT_EQ(readAlpha->GetTuple1(c), alpha[c]);
        EXPECT_EQ(Vec3(readU->GetTuple3(c)), U[c]);
        EXPECT_EQ(read->GetCellType(c), VTK_HEXAHEDRON);
    }
    EXPECT_EQ(read->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 0.35);
    EXPECT_EQ(Vec3(read->GetFieldData()->GetArray("gravity")->GetTuple3(0)), Vec3(0, -9.81, 0));
}

TEST(VtuWriter, BoundaryFacesKeepTheirPatchesAndValuesButEmptyPatchesAreLeftOut)
{
    testing::HexBlock block;
    block.cells = {4, 3, 2};
    block.sides = {
        std::pair{"inlet", PatchType::Patch},        std::pair{"outlet", PatchType::Patch},
        std::pair{"walls", PatchType::Wall},         std::pair{"walls", PatchType::Wall},
        std::pair{"frontAndBack", PatchType::Empty}, std::pair{"frontAndBack", PatchType::Empty}};
    const PolyMesh mesh = testing::buildHexBlock(block);
    const Label nBoundary = mesh.nFaces() - mesh.nInternalFaces();
    ScalarList pressure(nBoundary);
    for (Label f = 0; f < nBoundary; ++f) pressure[f] = 100.0 + f;
    const fs::path file = scratch("boundary") / "boundary.vtp";
    results::writeBoundaryVtp(mesh, {{{"p", &pressure}}, {}}, {1.5, Vec3(0, 0, -9.81)}, file);

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    vtkPolyData* read = reader->GetOutput();
    // The boundary faces of the inlet, the outlet and the walls, in mesh order: 3 x 2 on
    // each end, 4 x 2 on each of the two walls; none of the 2 x 4 x 3 on frontAndBack.
    std::vector<Label> kept;
    for (Label f = 0; f < nBoundary; ++f) {
        if (mesh.patches()[mesh.whichPatch(mesh.nInternalFaces() + f)].type != PatchType::Empty) {
            kept.push_back(f);
        }
    }
    ASSERT_EQ(kept.size(), 2u * 6u + 2u * 8u);
    EXPECT_EQ(results::boundaryFacesToVtk(mesh), kept);
    ASSERT_EQ(read->GetNumberOfCells(), static_cast<vtkIdType>(kept.size()));
    auto* names =
        vtkStringArray::SafeDownCast(read->GetFieldData()->GetAbstractArray("patchNames"));
    auto* types =
        vtkStringArray::SafeDownCast(read->GetFieldData()->GetAbstractArray("patchTypes"));
    ASSERT_NE(names, nullptr);
    ASSERT_NE(types, nullptr);
    // Every patch is named, the empty one too (with no faces).
    ASSERT_EQ(names->GetNumberOfValues(), 4);
    EXPECT_EQ(names->GetValue(2), "walls");
    EXPECT_EQ(types->GetValue(3), "empty");
    vtkDataArray* patch = read->GetCellData()->GetArray("patch");
    vtkDataArray* p = read->GetCellData()->GetArray("p");
    ASSERT_NE(patch, nullptr);
    ASSERT_NE(p, nullptr);
    for (std::size_t k = 0; k < kept.size(); ++k) {
        const Label face = mesh.nInternalFaces() + kept[k];
        const auto cell = static_cast<vtkIdType>(k);
        EXPECT_EQ(patch->GetTuple1(cell), mesh.whichPatch(face)) << "face " << face;
        EXPECT_EQ(p->GetTuple1(cell), pressure[kept[k]]);
        // The face keeps its points, in its order (outward normal).
        const PolyMesh::FaceRef loop = mesh.faces()[face];
        vtkCell* polygon = read->GetCell(cell);
        ASSERT_EQ(polygon->GetNumberOfPoints(), static_cast<vtkIdType>(loop.size()));
        for (std::size_t i = 0; i < loop.size(); ++i) {
            EXPECT_EQ(Vec3(polygon->GetPoints()->GetPoint(static_cast<vtkIdType>(i))),
                      mesh.points()[loop[i]]);
        }
    }
    // Only the points of the faces kept are stored: those on the four sides, 5 x 4 x 3
    // points less the (5-2)(4-2)(3) away from them.
    EXPECT_EQ(read->GetNumberOfPoints(), mesh.nPoints() - 3 * 2 * 3);
}

TEST(VtuWriter, FieldOfTheWrongSizeIsRefusedWithItsName)
{
    const PolyMesh mesh = shearedBlock();
    const ScalarList tooShort(static_cast<std::size_t>(mesh.nCells() - 1), 0.0);
    const fs::path file = scratch("wrongSize") / "cells.vtu";
    try {
        results::writeVtu(mesh, {{{"alpha", &tooShort}}, {}}, {}, file);
        FAIL() << "a field with one value too few was written";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'alpha'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(std::to_string(mesh.nCells())), std::string::npos);
    }
    EXPECT_FALSE(fs::exists(file));
}

}  // namespace
}  // namespace keelson
