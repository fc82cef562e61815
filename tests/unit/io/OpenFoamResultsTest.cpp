// importOpenFoamResults (io/results/OpenFoamResults.h): the time folders of an OpenFOAM
// case, ASCII or binary, become a Keelson results folder whose cells hold the same values;
// the water volume becomes a monitors column; a decomposed run and a folder in use are
// refused with what to do.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/openfoam/FieldReader.h"
#include "io/openfoam/PolyMeshReader.h"
#include "io/openfoam/PolyMeshWriter.h"
#include "io/results/OpenFoamResults.h"
#include "io/results/ResultsLayout.h"
#include "io/results/ResultsReader.h"
#include "io/setup/CaseRun.h"
#include "io/setup/OpenFoamExport.h"
#include "tests/unit/io/PolyMeshTestSupport.h"

namespace keelson {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kDamBreak = fs::path(KEELSON_SOURCE_DIR) / "resources/cases/damBreak/damBreak.json";

std::string readText(const fs::path& file)
{
    std::ifstream in(file);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The exported dam break (ASCII) with a second time folder, 0.25, holding the binary
// export's fields: an OpenFOAM case with results in both formats.
struct TwoFormatCase {
    explicit TwoFormatCase(const fs::path& root) : dir(root / "foam")
    {
        const nlohmann::json doc = loadCase(kDamBreak);
        exportToOpenFoam(doc, kDamBreak, dir);
        OpenFoamExportOptions binary;
        binary.format = openfoam::FoamFormat::Binary;
        exportToOpenFoam(doc, kDamBreak, root / "binary", binary);
        fs::create_directories(dir / "0.25");
        for (const char* f : {"U", "p_rgh", "alpha.water"}) {
            fs::copy_file(root / "binary" / "0" / f, dir / "0.25" / f);
        }
        CaseRunOptions options;
        options.createOutputs = false;
        alpha = CaseRun(doc, kDamBreak, options).model().alpha().internal();
    }
    fs::path dir;
    ScalarList alpha;
};

ScalarList cellArray(const results::ResultsReader& reader, std::size_t index, const char* name)
{
    const vtkSmartPointer<vtkUnstructuredGrid> cells = reader.readCells(index);
    vtkDataArray* a = cells->GetCellData()->GetArray(name);
    ScalarList values;
    if (!a) return values;
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) values.push_back(a->GetTuple1(i));
    return values;
}

TEST(OpenFoamResults, TimeFoldersInBothFormatsBecomeSnapshotsWithTheSameCellValues)
{
    meshtest::ScratchDir scratch("foam-results");
    const TwoFormatCase foam(scratch.path());
    // The water volume of two starts of the run: the second replaces the rows from 0.002 s on.
    fs::create_directories(foam.dir / "postProcessing/waterVolume/0");
    fs::create_directories(foam.dir / "postProcessing/waterVolume/0.002");
    std::ofstream(foam.dir / "postProcessing/waterVolume/0/volFieldValue.dat")
        << "# Time volIntegrate(alpha.water)\n0.001 6.4e-4\n0.002 6.3e-4\n0.003 6.2e-4\n";
    std::ofstream(foam.dir / "postProcessing/waterVolume/0.002/volFieldValue.dat")
        << "# Time volIntegrate(alpha.water)\n0.002 6.5e-4\n";

    const fs::path resultsDir = scratch.path() / "results";
    const results::OpenFoamResults r =
        results::importOpenFoamResults(foam.dir, resultsDir, "damBreakFoam");
    EXPECT_EQ(r.cells, 2268);
    EXPECT_EQ(r.times, (std::vector<double>{0.0, 0.25}));
    EXPECT_EQ(r.fields, (std::vector<std::string>{"alpha", "p_rgh", "U"}));

    const results::ResultsReader reader(resultsDir);
    EXPECT_EQ(reader.caseName(), "damBreakFoam");
    EXPECT_EQ(reader.times(), (std::vector<double>{0.0, 0.25}));
    EXPECT_EQ(cellArray(reader, 0, "alpha"), foam.alpha);
    EXPECT_EQ(cellArray(reader, 1, "alpha"), foam.alpha);  // read from binary
    EXPECT_EQ(cellArray(reader, 1, "p_rgh"), ScalarList(2268, 0.0));
    EXPECT_TRUE(reader.readBoundary(1) != nullptr);

    EXPECT_EQ(r.waterVolumeRows, 2);
    EXPECT_THAT(readText(results::monitorsFile(resultsDir)),
                HasSubstr("time [s],waterVolume [m^3]\n0.001,0.00064\n0.002,0.00065\n"));
}

TEST(OpenFoamResults, ADecomposedRunAFolderInUseAndAShortFieldAreRefused)
{
    meshtest::ScratchDir scratch("foam-results-refused");
    const TwoFormatCase foam(scratch.path());
    try {
        results::importOpenFoamResults(foam.dir, kDamBreak.parent_path(), "x");
        FAIL() << "read into a folder in use";
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("the folder exists and is not empty"));
    }

    // Only processor folders: the run was never reconstructed.
    const fs::path decomposed = scratch.path() / "decomposed";
    fs::create_directories(decomposed / "processor0" / "0.1");
    fs::copy(foam.dir / "constant", decomposed / "constant", fs::copy_options::recursive);
    try {
        results::importOpenFoamResults(decomposed, scratch.path() / "r1", "x");
        FAIL() << "a decomposed run was read";
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("run `reconstructPar` in the case first"));
    }

    // A field of another mesh: its size does not match, and the file is named.
    std::ofstream(foam.dir / "0.25" / "alpha.water", std::ios::trunc)
        << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class volScalarField;\n"
           "    object alpha.water;\n}\ndimensions [0 0 0 0 0 0 0];\n"
           "internalField nonuniform List<scalar> 3(0 1 0);\nboundaryField\n{\n}\n";
    try {
        results::importOpenFoamResults(foam.dir, scratch.path() / "r2", "x");
        FAIL() << "a field of 3 values was read for 2268 cells";
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("0.25/alpha.water"));
        EXPECT_THAT(e.what(), HasSubstr("3 values for a mesh of 2268 cells"));
    }
    // t = 0 had been written when t = 0.25 failed: nothing of it is left.
    EXPECT_FALSE(fs::exists(scratch.path() / "r2"));
}

TEST(OpenFoamResults, AMovingMeshIsShownOnThePointsOfEachTime)
{
    meshtest::ScratchDir scratch("foam-results-moving");
    const TwoFormatCase foam(scratch.path());
    // The run's mesh at 0.25 s (TIME/polyMesh/points): every point 1 cm higher.
    PolyMesh mesh = openfoam::readPolyMesh(foam.dir / "constant/polyMesh");
    VectorList shifted = mesh.points();
    for (Vec3& p : shifted) p.y() += 0.01;
    mesh.movePoints(shifted);
    openfoam::writePolyMesh(mesh, scratch.path() / "shifted", {openfoam::FoamFormat::Ascii, false});
    fs::create_directories(foam.dir / "0.25" / "polyMesh");
    fs::copy_file(scratch.path() / "shifted" / "points", foam.dir / "0.25" / "polyMesh" / "points");

    const fs::path resultsDir = scratch.path() / "results";
    results::importOpenFoamResults(foam.dir, resultsDir, "moving");
    const results::ResultsReader reader(resultsDir);
    double at0[6], at1[6];
    reader.readCells(0)->GetBounds(at0);
    reader.readCells(1)->GetBounds(at1);
    EXPECT_NEAR(at1[2] - at0[2], 0.01, 1e-12);  // the lowest y
    EXPECT_NEAR(at1[3] - at0[3], 0.01, 1e-12);  // the highest y
}

TEST(OpenFoamResults, PatchesShowTheirOwnValuesAndTheCellsWhereTheyWriteNone)
{
    meshtest::ScratchDir scratch("foam-results-patches");
    const TwoFormatCase foam(scratch.path());
    const PolyMesh mesh = openfoam::readPolyMesh(foam.dir / "constant/polyMesh");
    const Patch& lower = mesh.patches()[static_cast<std::size_t>(mesh.findPatch("lowerWall"))];
    // alpha at 0.25 s (the ASCII export's, with its cells as a list before the patches):
    // face k of lowerWall k/1000, atmosphere uniform 0.25, the other walls zeroGradient.
    std::ostringstream faces;
    for (Label k = 0; k < lower.size; ++k) faces << (k ? " " : "") << k / 1000.0;
    std::string text = readText(foam.dir / "0" / "alpha.water");
    const auto replaceEntry = [&](const std::string& patch, const std::string& entry) {
        const std::size_t at = text.rfind("    " + patch + "\n    {");
        ASSERT_NE(at, std::string::npos) << patch;
        const std::size_t end = text.find("    }", at);
        text.replace(at, end - at, "    " + patch + "\n    {\n" + entry);
    };
    replaceEntry("lowerWall", "        type fixedValue;\n        value nonuniform List<scalar> " +
                                  std::to_string(lower.size) + "(" + faces.str() + ");\n");
    replaceEntry("atmosphere",
                 "        type inletOutlet;\n        inletValue uniform 0;\n"
                 "        value uniform 0.25;\n");
    std::ofstream(foam.dir / "0.25" / "alpha.water", std::ios::binary | std::ios::trunc) << text;

    const openfoam::FieldValues<Scalar> field =
        openfoam::readScalarField(foam.dir / "0.25" / "alpha.water", mesh.nCells());
    EXPECT_EQ(field.cells, foam.alpha);
    ASSERT_EQ(field.patches.count("lowerWall"), 1u);
    EXPECT_EQ(field.patches.at("lowerWall").size(), static_cast<std::size_t>(lower.size));
    EXPECT_EQ(field.patches.at("atmosphere"), ScalarList{0.25});
    EXPECT_EQ(field.patches.count("leftWall"), 0u);      // zeroGradient: no value
    EXPECT_EQ(field.patches.count("frontAndBack"), 0u);  // empty: no value

    const fs::path resultsDir = scratch.path() / "results";
    results::importOpenFoamResults(foam.dir, resultsDir, "patches");
    const results::ResultsReader reader(resultsDir);
    const vtkSmartPointer<vtkPolyData> boundary = reader.readBoundary(1);
    vtkDataArray* alpha = boundary->GetCellData()->GetArray("alpha");
    vtkDataArray* patchIndex = boundary->GetCellData()->GetArray("patch");
    ASSERT_TRUE(alpha && patchIndex);
    const Label lowerIndex = mesh.findPatch("lowerWall");
    const Label atmosphere = mesh.findPatch("atmosphere");
    const Label left = mesh.findPatch("leftWall");
    const Patch& leftWall = mesh.patches()[static_cast<std::size_t>(left)];
    Label k = 0, j = 0;
    for (vtkIdType i = 0; i < alpha->GetNumberOfTuples(); ++i) {
        const Label index = static_cast<Label>(patchIndex->GetTuple1(i));
        if (index == lowerIndex) {
            EXPECT_EQ(alpha->GetTuple1(i), k++ / 1000.0);
        }
        if (index == atmosphere) {
            EXPECT_EQ(alpha->GetTuple1(i), 0.25);
        }
        if (index == left) {
            // The face's cell: the column of water touches the left wall.
            const Label cell = mesh.owner()[leftWall.start + j++];
            EXPECT_EQ(alpha->GetTuple1(i), foam.alpha[static_cast<std::size_t>(cell)]);
        }
    }
    EXPECT_EQ(k, lower.size);
    EXPECT_EQ(j, leftWall.size);
}

TEST(OpenFoamResults, GravityIsReadFromConstantG)
{
    meshtest::ScratchDir scratch("foam-results-g");
    const TwoFormatCase foam(scratch.path());
    EXPECT_EQ(openfoam::readUniformVector(foam.dir / "constant/g"), Vec3(0, -9.81, 0));
}

}  // namespace
}  // namespace keelson
