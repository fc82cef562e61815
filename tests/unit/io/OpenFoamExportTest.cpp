// exportToOpenFoam (io/setup/OpenFoamExport.h): the interFoam case holds Keelson's own mesh
// and initial state, cell for cell, its conditions and settings translated; what has no
// equivalent is refused before anything is written. (That interFoam runs the exported
// dam break as Keelson does is the validation test damBreakExportedToInterFoam.)
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/openfoam/PolyMeshReader.h"
#include "io/setup/CaseRun.h"
#include "io/setup/MeshFromCase.h"
#include "io/setup/OpenFoamExport.h"
#include "tests/unit/io/PolyMeshTestSupport.h"

namespace keelson {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kResources = fs::path(KEELSON_SOURCE_DIR) / "resources/cases";
const fs::path kDamBreak = kResources / "damBreak/damBreak.json";

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The values of an ASCII "internalField nonuniform List<scalar> N ( ... )".
ScalarList asciiInternalScalars(const std::string& text)
{
    const std::string key = "internalField   nonuniform List<scalar>";
    const std::size_t at = text.find(key);
    if (at == std::string::npos) return {};
    std::istringstream in(text.substr(at + key.size()));
    std::size_t n = 0;
    char open = 0;
    in >> n >> open;
    ScalarList values(n);
    for (Scalar& v : values) in >> v;
    return values;
}

// The text of one patch's entry in a field file.
std::string patchEntry(const std::string& text, const std::string& patch)
{
    const std::size_t at = text.find("    " + patch + "\n    {");
    if (at == std::string::npos) return {};
    return text.substr(at, text.find("    }", at) - at);
}

TEST(OpenFoamExport, TheDamBreakArrivesWithKeelsonsMeshAndInitialWater)
{
    meshtest::ScratchDir scratch("export-dambreak");
    const fs::path dir = scratch.path() / "damBreakFoam";
    const nlohmann::json doc = loadCase(kDamBreak);
    const OpenFoamExport result = exportToOpenFoam(doc, kDamBreak, dir);

    const PolyMesh keelsonMesh = meshFromCase(doc.at("mesh"), kDamBreak);
    EXPECT_EQ(result.cells, keelsonMesh.nCells());
    meshtest::expectSameMesh(openfoam::readPolyMesh(dir / "constant/polyMesh"), keelsonMesh, 0.0);

    // α cell for cell as Keelson fills it: the column's 0.1461 m x 0.292 m by cell centre.
    const ScalarList alpha = asciiInternalScalars(readText(dir / "0/alpha.water"));
    ASSERT_EQ(static_cast<Label>(alpha.size()), keelsonMesh.nCells());
    CaseRunOptions options;
    options.createOutputs = false;
    CaseRun run(doc, kDamBreak, options);
    EXPECT_EQ(alpha, run.model().alpha().internal());
    // The cells whose centres lie in the box: 12 of the 23 columns of the lower left block
    // (0.292 m wide), its 8 rows (0.048 m) and 19 of the 42 above (0.536 m), 0.0146 m deep.
    Scalar water = 0;
    for (Label c = 0; c < keelsonMesh.nCells(); ++c)
        water += alpha[c] * keelsonMesh.cellVolumes()[c];
    const Scalar dx = 0.146 * 2 / 23, lower = 0.146 * 0.32876, dy = 0.146 * (4 - 0.32876) / 42;
    EXPECT_NEAR(water, 12 * dx * (lower + 19 * dy) * 0.0146, 1e-15);
    EXPECT_EQ(std::count(alpha.begin(), alpha.end(), 1.0), 12 * (8 + 19));

    const std::string U = readText(dir / "0/U");
    EXPECT_THAT(U, HasSubstr("internalField   uniform (0 0 0);"));
    EXPECT_THAT(patchEntry(U, "leftWall"), HasSubstr("type            noSlip;"));
    EXPECT_THAT(patchEntry(U, "atmosphere"),
                HasSubstr("type            pressureInletOutletVelocity;"));
    EXPECT_THAT(patchEntry(U, "frontAndBack"), HasSubstr("type            empty;"));
    const std::string pRgh = readText(dir / "0/p_rgh");
    EXPECT_THAT(patchEntry(pRgh, "lowerWall"), HasSubstr("type            fixedFluxPressure;"));
    EXPECT_THAT(patchEntry(pRgh, "atmosphere"), HasSubstr("p0              uniform 0;"));
    const std::string a = readText(dir / "0/alpha.water");
    EXPECT_THAT(patchEntry(a, "atmosphere"), HasSubstr("inletValue      uniform 0;"));

    const std::string control = readText(dir / "system/controlDict");
    EXPECT_THAT(control, HasSubstr("endTime         1;"));
    EXPECT_THAT(control, HasSubstr("writeControl    adjustableRunTime;"));
    EXPECT_THAT(control, HasSubstr("maxAlphaCo      1;"));
    EXPECT_THAT(control, HasSubstr("probeLocations  ((0.58 0.01 0.0073));"));
    EXPECT_THAT(control, HasSubstr("operation       volIntegrate;"));
    EXPECT_THAT(control, HasSubstr("surgeFront"));
    const std::string solution = readText(dir / "system/fvSolution");
    EXPECT_THAT(solution, HasSubstr("nLimiterIter    5;"));
    EXPECT_THAT(solution, HasSubstr("MULESCorr       yes;"));
    EXPECT_THAT(solution, HasSubstr("solver          GAMG;"));
    EXPECT_THAT(solution, HasSubstr("relTol          0.05;"));
    const std::string schemes = readText(dir / "system/fvSchemes");
    EXPECT_THAT(schemes, HasSubstr("div(rhoPhi,U)   Gauss linearUpwind grad(U);"));
    EXPECT_THAT(schemes, HasSubstr("div(phi,alpha)  Gauss vanLeer;"));
    EXPECT_THAT(schemes, HasSubstr("ddt(alpha)      Euler;"));
    EXPECT_THAT(readText(dir / "constant/g"), HasSubstr("value           (0 -9.81 0);"));
    EXPECT_THAT(readText(dir / "constant/transportProperties"), HasSubstr("sigma           0.07;"));
    EXPECT_THAT(readText(dir / "system/decomposeParDict"), HasSubstr("numberOfSubdomains 1;"));
    EXPECT_TRUE((fs::status(dir / "Allrun").permissions() & fs::perms::owner_exec) !=
                fs::perms::none);
    EXPECT_THAT(readText(dir / "Allrun"), Not(HasSubstr("mpirun")));
    EXPECT_THAT(result.notes, testing::Contains(HasSubstr("GAMG")));
}

TEST(OpenFoamExport, HydrostaticPressureAndReferenceAndRanksAreCarriedOver)
{
    meshtest::ScratchDir scratch("export-hydrostatic");
    nlohmann::json doc = loadCase(kDamBreak);
    doc["initialConditions"]["hydrostaticPressure"] = true;
    doc["fluids"]["hydrostaticReference"] = {0, 0.292, 0};
    const fs::path dir = scratch.path() / "foam";
    OpenFoamExportOptions options;
    options.ranks = 4;
    options.format = openfoam::FoamFormat::Binary;
    exportToOpenFoam(doc, kDamBreak, dir, options);

    // Keelson's p_rgh = p − ρ g·(x − x_ref) is interFoam's with hRef = −g·x_ref/|g| = 0.292 m.
    EXPECT_THAT(readText(dir / "constant/hRef"), HasSubstr("value           0.292;"));
    const std::string pRgh = readText(dir / "0/p_rgh");
    EXPECT_THAT(pRgh, HasSubstr("format      binary;"));
    EXPECT_THAT(pRgh, HasSubstr("internalField   nonuniform List<scalar> \n2268\n("));
    EXPECT_THAT(readText(dir / "constant/polyMesh/owner"), HasSubstr("format      binary;"));
    meshtest::expectSameMesh(openfoam::readPolyMesh(dir / "constant/polyMesh"),
                             meshFromCase(doc.at("mesh"), kDamBreak), 0.0);
    // Four parts of the square 2D tank: two along x, two along y, none across its one layer.
    const std::string decomposition = readText(dir / "system/decomposeParDict");
    EXPECT_THAT(decomposition, HasSubstr("numberOfSubdomains 4;"));
    EXPECT_THAT(decomposition, HasSubstr("n               (2 2 1);"));
    EXPECT_THAT(readText(dir / "Allrun"), HasSubstr("mpirun -np 4 interFoam -parallel"));
    EXPECT_THAT(readText(dir / "system/controlDict"), HasSubstr("writeFormat     binary;"));
}

TEST(OpenFoamExport, KeelsonsSymmetryOnAWallIsSlipAndZeroGradient)
{
    meshtest::ScratchDir scratch("export-symmetry");
    nlohmann::json doc = loadCase(kDamBreak);
    for (const char* field : {"U", "p_rgh", "alpha"}) {
        doc["boundaryConditions"]["rightWall"][field] = {{"type", "symmetry"}};
    }
    exportToOpenFoam(doc, kDamBreak, scratch.path() / "foam");
    EXPECT_THAT(patchEntry(readText(scratch.path() / "foam/0/U"), "rightWall"),
                HasSubstr("type            slip;"));
    EXPECT_THAT(patchEntry(readText(scratch.path() / "foam/0/p_rgh"), "rightWall"),
                HasSubstr("type            zeroGradient;"));
}

TEST(OpenFoamExport, WhatInterFoamLacksIsRefusedBeforeAnythingIsWritten)
{
    meshtest::ScratchDir scratch("export-refused");
    const fs::path floatingBox = kResources / "floatingBox/floatingBox.json";
    const fs::path dir = scratch.path() / "foam";
    try {
        exportToOpenFoam(loadCase(floatingBox), floatingBox, dir);
        FAIL() << "a moving body was exported";
    } catch (const CaseSetupError& e) {
        EXPECT_THAT(e.what(), HasSubstr("floatingBox.json: /motion: a moving body"));
    }
    EXPECT_FALSE(fs::exists(dir));

    nlohmann::json doc = loadCase(kDamBreak);
    doc["waveDamping"] = nlohmann::json::array();
    EXPECT_THROW(exportToOpenFoam(doc, kDamBreak, dir), CaseSetupError);
    EXPECT_FALSE(fs::exists(dir));

    // Names OpenFOAM would read as several words.
    doc = loadCase(kDamBreak);
    doc["monitors"]["probes"][0]["name"] = "right wall";
    try {
        exportToOpenFoam(doc, kDamBreak, dir);
        FAIL() << "a monitor name with a space was exported";
    } catch (const CaseSetupError& e) {
        EXPECT_THAT(
            e.what(),
            HasSubstr("/monitors/probes/0/name: OpenFOAM cannot name a monitor 'right wall'"));
    }
    EXPECT_FALSE(fs::exists(dir));

    // A folder with something in it is left as it is.
    fs::create_directories(dir);
    std::ofstream(dir / "notes.txt") << "mine";
    try {
        exportToOpenFoam(loadCase(kDamBreak), kDamBreak, dir);
        FAIL() << "exported into a folder that was not empty";
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("the folder exists and is not empty"));
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    EXPECT_EQ(readText(dir / "notes.txt"), "mine");
}

}  // namespace
}  // namespace keelson
