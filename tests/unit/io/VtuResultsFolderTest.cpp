// The results folder: ResultsWriter's .vtu/.vtp/.pvd files, PvdCollection and ResultsReader
// (io/results/ResultsWriter.h, PvdCollection.h, ResultsReader.h, ResultsLayout.h).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include "io/results/PvdCollection.h"
#include "io/results/ResultsLayout.h"
#include "io/results/ResultsReader.h"
#include "io/results/ResultsWriter.h"
#include "tests/image/HexBlockMesh.h"

namespace keelson {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name)
{
    const fs::path dir =
        fs::path(KEELSON_BINARY_DIR) / "tests" / "scratch" / ("VtuResultsFolderTest_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

PolyMesh smallBlock()
{
    testing::HexBlock block;
    block.cells = {3, 2, 2};
    return testing::buildHexBlock(block);
}

TEST(VtuResultsFolder, EveryWriteIsListedInBothCollections)
{
    const fs::path dir = scratch("writes");
    const PolyMesh mesh = smallBlock();
    ScalarList alpha(mesh.nCells(), 0.0);
    results::ResultsWriter writer(dir, "box", Vec3(0, 0, -9.81));
    const std::vector<double> times = {0.1, 0.2, 0.30000000000000004};
    for (std::size_t i = 0; i < times.size(); ++i) {
        std::fill(alpha.begin(), alpha.end(), double(i));
        writer.write(times[i], mesh, {{{"alpha", &alpha}}, {}});
    }
    const std::vector<results::PvdEntry> cells =
        results::readPvd(results::cellCollectionFile(dir, "box"));
    const std::vector<results::PvdEntry> boundary =
        results::readPvd(results::boundaryCollectionFile(dir, "box"));
    ASSERT_EQ(cells.size(), times.size());
    ASSERT_EQ(boundary.size(), times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        // Times are written with round-trip precision, so they read back exactly.
        EXPECT_EQ(cells[i].time, times[i]);
        EXPECT_EQ(cells[i].file, results::cellFileName("box", static_cast<int>(i)));
        EXPECT_TRUE(fs::exists(results::fieldsDirectory(dir) / cells[i].file));
        EXPECT_TRUE(fs::exists(results::fieldsDirectory(dir) / boundary[i].file));
    }
    // The atomic rewrite leaves no temporary file behind.
    for (const auto& entry : fs::directory_iterator(results::fieldsDirectory(dir))) {
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
    }

    const results::ResultsReader reader(dir);
    EXPECT_EQ(reader.caseName(), "box");
    EXPECT_EQ(reader.times(), times);
    EXPECT_EQ(reader.nearestTimeIndex(0.26), 2u);
    EXPECT_EQ(reader.nearestTimeIndex(-5.0), 0u);
    EXPECT_EQ(reader.latestTimeIndex(), 2u);
    vtkSmartPointer<vtkUnstructuredGrid> second = reader.readCells(1);
    ASSERT_EQ(second->GetNumberOfCells(), mesh.nCells());
    EXPECT_EQ(second->GetCellData()->GetArray("alpha")->GetTuple1(0), 1.0);
    vtkSmartPointer<vtkPolyData> patches = reader.readBoundary(1);
    ASSERT_TRUE(patches);
    EXPECT_EQ(patches->GetNumberOfCells(), mesh.nFaces() - mesh.nInternalFaces());
}

TEST(VtuResultsFolder, ContinuedRunReplacesWhatFollowedTheRestartTime)
{
    const fs::path dir = scratch("restart");
    const PolyMesh mesh = smallBlock();
    {
        results::ResultsWriter first(dir, "box", Vec3(0, 0, -9.81));
        for (double t : {0.1, 0.2, 0.3}) first.write(t, mesh, {});
    }
    results::ResultsWriter restarted(dir, "box", Vec3(0, 0, -9.81),
                                     results::ResultsWriter::Mode::Continue);
    restarted.write(0.25, mesh, {});
    const std::vector<results::PvdEntry> cells =
        results::readPvd(results::cellCollectionFile(dir, "box"));
    ASSERT_EQ(cells.size(), 3u);
    EXPECT_EQ(cells[0].time, 0.1);
    EXPECT_EQ(cells[1].time, 0.2);
    EXPECT_EQ(cells[2].time, 0.25);
    // A new file number, so the files still listed are never overwritten.
    EXPECT_EQ(cells[2].file, results::cellFileName("box", 3));
}

TEST(VtuResultsFolder, PvdWithSpecialCharactersReadsBack)
{
    const fs::path dir = scratch("escape");
    results::PvdCollection collection(dir / "a.pvd");
    collection.add(1e-7, "R&D <\"1\">.vtu");
    const std::vector<results::PvdEntry> read = results::readPvd(dir / "a.pvd");
    ASSERT_EQ(read.size(), 1u);
    EXPECT_EQ(read[0].time, 1e-7);
    EXPECT_EQ(read[0].file, "R&D <\"1\">.vtu");
}

TEST(VtuResultsFolder, MalformedOrMissingFoldersAreClearErrors)
{
    const fs::path dir = scratch("errors");
    EXPECT_THROW(results::ResultsReader{dir}, std::runtime_error);  // no fields/
    fs::create_directories(results::fieldsDirectory(dir));
    std::ofstream(results::fieldsDirectory(dir) / "box.pvd")
        << "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"x\" file=\"a.vtu\"/>"
           "</Collection></VTKFile>";
    try {
        results::ResultsReader reader(dir);
        FAIL() << "a timestep that is no number was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("'x' is not a number"), std::string::npos) << e.what();
    }
    std::ofstream(results::fieldsDirectory(dir) / "other.pvd") << "";
    EXPECT_THROW(results::findCaseName(dir), std::runtime_error);  // two cases
}

}  // namespace
}  // namespace keelson
