// What a case asks a run to record (io/setup/CaseRun.cpp): the fields of /output/fields and
// no others, in the cells and on the boundary; the water volume's monitors column only with
// /monitors/waterVolume.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/results/ResultsReader.h"
#include "io/setup/CaseRun.h"

using namespace keelson;
namespace fs = std::filesystem;

TEST(OutputFields, ARunWritesTheFieldsTheCaseNamesAndNoOthers)
{
    const fs::path caseFile =
        fs::path(KEELSON_SOURCE_DIR) / "resources" / "cases" / "damBreak" / "damBreak.json";
    nlohmann::json document = loadCase(caseFile);
    document["output"]["fields"] = {"U", "alpha"};
    const fs::path dir = fs::path(KEELSON_BINARY_DIR) / "tests" / "scratch" / "OutputFieldsTest";
    fs::remove_all(dir);
    CaseRunOptions options;
    options.resultsDirectory = dir;
    {
        CaseRun run(document, caseFile, options);
        run.writeFields();
    }
    const results::ResultsReader reader(dir);
    const auto cells = reader.readCells(reader.latestTimeIndex());
    const auto boundary = reader.readBoundary(reader.latestTimeIndex());
    for (const char* name : {"U", "alpha"}) {
        EXPECT_NE(cells->GetCellData()->GetArray(name), nullptr) << name;
        EXPECT_NE(boundary->GetCellData()->GetArray(name), nullptr) << name;
    }
    for (const char* name : {"p", "p_rgh"}) {
        EXPECT_EQ(cells->GetCellData()->GetArray(name), nullptr) << name;
        EXPECT_EQ(boundary->GetCellData()->GetArray(name), nullptr) << name;
    }
}

TEST(OutputFields, TheWaterVolumeHasAMonitorsColumnWhenTheCaseAsks)
{
    const fs::path caseFile =
        fs::path(KEELSON_SOURCE_DIR) / "resources" / "cases" / "damBreak" / "damBreak.json";
    const auto header = [&](bool waterVolume) {
        nlohmann::json document = loadCase(caseFile);
        document["monitors"]["waterVolume"] = waterVolume;
        const fs::path dir = fs::path(KEELSON_BINARY_DIR) / "tests" / "scratch" /
                             ("OutputFieldsTest_water" + std::to_string(waterVolume));
        fs::remove_all(dir);
        CaseRunOptions options;
        options.resultsDirectory = dir;
        options.writeFields = false;
        std::string line;
        {
            CaseRun run(document, caseFile, options);
            std::ifstream in(run.monitorsFile());
            std::getline(in, line);
        }
        return line;
    };
    EXPECT_NE(header(true).find(",waterVolume [m^3],"), std::string::npos);
    const std::string without = header(false);
    EXPECT_EQ(without.find("waterVolume"), std::string::npos) << without;
    EXPECT_NE(without.find(",alphaMax [-],probe:rightWallImpact.p [Pa]"), std::string::npos)
        << without;
}
