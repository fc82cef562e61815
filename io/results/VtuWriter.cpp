#include "io/results/VtuWriter.h"

#include <stdexcept>

#include <vtkCellData.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "io/results/MeshToVtk.h"

namespace keelson::results {

namespace {

void checkField(const std::string& name, std::size_t size, std::size_t expected, const char* where,
                const std::filesystem::path& file)
{
    if (name.empty()) {
        throw std::invalid_argument("writing " + file.string() + ": a " + where +
                                    " field has no name");
    }
    if (size != expected) {
        throw std::invalid_argument("writing " + file.string() + ": " + where + " field '" + name +
                                    "' has " + std::to_string(size) + " values but there are " +
                                    std::to_string(expected));
    }
}

// Fields of `expected` values each, as cell data: all of them, or (with `rows`) the values
// rows[0], rows[1], ... in that order.
void addFields(vtkDataSet* data, const FieldSet& fields, std::size_t expected, const char* where,
               const std::filesystem::path& file, const LabelList* rows = nullptr)
{
    const std::size_t count = rows ? rows->size() : expected;
    const auto row = [&](std::size_t i) {
        return rows ? static_cast<std::size_t>((*rows)[i]) : i;
    };
    for (const auto& [name, values] : fields.scalars) {
        checkField(name, values ? values->size() : 0, expected, where, file);
        vtkNew<vtkDoubleArray> array;
        array->SetName(name.c_str());
        array->SetNumberOfValues(static_cast<vtkIdType>(count));
        for (std::size_t i = 0; i < count; ++i) {
            array->SetValue(static_cast<vtkIdType>(i), (*values)[row(i)]);
        }
        data->GetCellData()->AddArray(array);
    }
    for (const auto& [name, values] : fields.vectors) {
        checkField(name, values ? values->size() : 0, expected, where, file);
        vtkNew<vtkDoubleArray> array;
        array->SetName(name.c_str());
        array->SetNumberOfComponents(3);
        array->SetNumberOfTuples(static_cast<vtkIdType>(count));
        for (std::size_t i = 0; i < count; ++i) {
            const Vec3& v = (*values)[row(i)];
            array->SetTuple3(static_cast<vtkIdType>(i), v.x(), v.y(), v.z());
        }
        data->GetCellData()->AddArray(array);
    }
}

void addSnapshotInfo(vtkDataSet* data, const SnapshotInfo& info)
{
    vtkNew<vtkDoubleArray> time;
    time->SetName("TimeValue");
    time->InsertNextValue(info.time);
    data->GetFieldData()->AddArray(time);
    vtkNew<vtkDoubleArray> gravity;
    gravity->SetName("gravity");
    gravity->SetNumberOfComponents(3);
    gravity->InsertNextTuple3(info.gravity.x(), info.gravity.y(), info.gravity.z());
    data->GetFieldData()->AddArray(gravity);
}

template <class Writer>
void writeCompressed(Writer* writer, const std::filesystem::path& file)
{
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    writer->SetFileName(file.string().c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();  // raw binary, not base64
    writer->SetCompressorTypeToZLib();
    // The fastest level: double-precision fields hardly compress further at higher levels
    // (measured on the 36,288-cell dam break, 11 snapshots: 48 MB at level 1, 47 MB at
    // VTK's default), and a write takes about half the CPU time (0.13 s against 0.24 s).
    writer->SetCompressionLevel(1);
    writer->SetHeaderTypeToUInt64();  // blocks above 4 GiB stay addressable
    if (writer->Write() != 1) {
        throw std::runtime_error("cannot write " + file.string() +
                                 " (is the folder writable and the disk not full?)");
    }
}

}  // namespace

void writeVtu(const PolyMesh& mesh, const FieldSet& cellFields, const SnapshotInfo& info,
              const std::filesystem::path& file)
{
    vtkSmartPointer<vtkUnstructuredGrid> grid = cellsToVtk(mesh);
    addFields(grid, cellFields, static_cast<std::size_t>(mesh.nCells()), "cell", file);
    addSnapshotInfo(grid, info);
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    writeCompressed(writer.Get(), file);
}

void writeBoundaryVtp(const PolyMesh& mesh, const FieldSet& boundaryFaceFields,
                      const SnapshotInfo& info, const std::filesystem::path& file)
{
    vtkSmartPointer<vtkPolyData> boundary = boundaryToVtk(mesh);
    const LabelList kept = boundaryFacesToVtk(mesh);
    addFields(boundary, boundaryFaceFields,
              static_cast<std::size_t>(mesh.nFaces() - mesh.nInternalFaces()), "boundary face",
              file, &kept);
    addSnapshotInfo(boundary, info);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(boundary);
    writeCompressed(writer.Get(), file);
}

}  // namespace keelson::results
