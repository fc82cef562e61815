// A case file's figure entries in the text form of FigureSpec (io/results/CaseFigureSpec.h):
// what `keelson-batch run --figures` asks keelson-figures to draw. Every setting of an entry
// reaches the text: a slice's plane and colour range, a free surface's iso value, a
// comparison's series, reference file (relative to the case file) and columns.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/render/FigureSpec.h"
#include "io/results/CaseFigureSpec.h"

using namespace keelson;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A monitors.csv header as a run writes it, in a folder of this test's own.
fs::path monitorsFile()
{
    const fs::path dir =
        fs::path(KEELSON_BINARY_DIR) / "tests" / "scratch" /
        ("CaseFigureSpecTest_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir);
    std::ofstream(dir / "monitors.csv")
        << "time [s],deltaT [s],gauge:columnGauge [m],front:surgeFront [m]\n0.1,0.001,0.2,0.3\n";
    return dir / "monitors.csv";
}

}  // namespace

TEST(CaseFigureSpec, ASliceKeepsItsPlaneAndColourRange)
{
    const json figure = json::parse(R"({"name": "alpha", "kind": "slice", "every": 0.5,
        "field": "U", "camera": "side", "size": [800, 500], "colourRange": [0, 1.5],
        "slice": {"origin": [0, 0.001, -2.5e-3], "normal": [0, 1, 0]}})");
    EXPECT_EQ(results::caseFigureSpecText(figure, 0.5, monitorsFile(), "/cases/sphere.json"),
              "kind=slice,field=U,camera=side,size=800x500,origin=0;0.001;-0.0025,normal=0;1;0,"
              "range=0;1.5,time=0.5");
    EXPECT_TRUE(results::isFieldView(figure));
}

TEST(CaseFigureSpec, AFreeSurfaceKeepsItsIsoValueAndIsColouredByElevation)
{
    const json figure = json::parse(R"({"name": "surface", "kind": "freeSurface",
        "field": "alpha", "camera": "iso", "isoValue": 0.3, "colourRange": [-0.05, 0.05]})");
    EXPECT_EQ(results::caseFigureSpecText(figure, 2, monitorsFile(), "case.json"),
              "kind=surface,camera=iso,range=-0.05;0.05,iso=0.3,time=2");
}

TEST(CaseFigureSpec, AFreeSurfaceKeepsItsColouringField)
{
    const json figure =
        json::parse(R"({"name": "s", "kind": "freeSurface", "surfaceColour": "U"})");
    EXPECT_EQ(results::caseFigureSpecText(figure, 1, monitorsFile(), "case.json"),
              "kind=surface,surfaceColour=U,time=1");
}

TEST(CaseFigureSpec, AFreeSurfaceKeepsHowItsWallsAreColoured)
{
    const json figure = json::parse(R"({"name": "s", "kind": "freeSurface", "walls": "yPlus"})");
    EXPECT_EQ(results::caseFigureSpecText(figure, 1, monitorsFile(), "case.json"),
              "kind=surface,walls=yPlus,time=1");
}

TEST(CaseFigureSpec, AFieldViewCanLeaveTheDampingZonesOut)
{
    const json off = json::parse(R"({"name": "s", "kind": "freeSurface", "dampingZones": false})");
    EXPECT_EQ(results::caseFigureSpecText(off, 1, monitorsFile(), "case.json"),
              "kind=surface,damping=off,time=1");
    const json on = json::parse(R"({"name": "s", "kind": "slice", "dampingZones": true})");
    EXPECT_EQ(results::caseFigureSpecText(on, 1, monitorsFile(), "case.json"),
              "kind=slice,damping=on,time=1");
}

TEST(CaseFigureSpec, PlotsNameTheMonitorsColumns)
{
    const json figure = json::parse(R"({"name": "gauges", "kind": "timeSeries",
        "series": ["columnGauge", "surgeFront"]})");
    EXPECT_EQ(results::caseFigureSpecText(figure, 1, monitorsFile(), "case.json"),
              "kind=monitors,columns=gauge:columnGauge;front:surgeFront");
    EXPECT_FALSE(results::isFieldView(figure));
}

TEST(CaseFigureSpec, AComparisonDrawsItsSeriesAgainstTheReferenceBesideTheCase)
{
    const fs::path monitors = monitorsFile();
    const json figure = json::parse(R"({"name": "front", "kind": "comparison",
        "series": ["surgeFront"], "reference": {"file": "data/front.csv", "xColumn": "t",
        "yColumn": "x", "label": "experiment"}})");
    const fs::path caseFile = "/work/cases/damBreak.json";
    EXPECT_EQ(results::comparisonReferenceFile(figure, caseFile), "/work/cases/data/front.csv");
    EXPECT_EQ(results::caseFigureSpecText(figure, 1, monitors, caseFile),
              "kind=comparison,computed=" + monitors.string() +
                  ",x=time,y=front:surgeFront,label=surgeFront,"
                  "reference=/work/cases/data/front.csv,refx=t,refy=x,reflabel=experiment");
    json absolute = figure;
    absolute["reference"]["file"] = "/data/front.csv";
    EXPECT_EQ(results::comparisonReferenceFile(absolute, caseFile), "/data/front.csv");
    // The text form parts its settings at commas outside double quotes: a value with one
    // is quoted, and reads back whole; a value with a double quote is refused, named.
    json comma = figure;
    comma["reference"]["label"] = "Martin, Moyce";
    const std::string text = results::caseFigureSpecText(comma, 1, monitors, caseFile);
    EXPECT_NE(text.find(",reflabel=\"Martin, Moyce\""), std::string::npos) << text;
    EXPECT_EQ(render::parseFigureSpec(text).comparison.referenceLabel, "Martin, Moyce");
    json quote = figure;
    quote["reference"]["label"] = "the \"best\" data";
    try {
        results::caseFigureSpecText(quote, 1, monitors, caseFile);
        ADD_FAILURE() << "a label with a double quote was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(),
                     "figure 'front': the reference label 'the \"best\" data' has a double "
                     "quote, which a figure's settings cannot carry");
    }
}
