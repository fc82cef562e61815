// Geometry import and the ship's preview in the workbench (issue 8, item 5): the import's
// one undoable edit of the case, the dialog's converted bounding box, the background
// computation (a surface read once, again only when its entry changes) and the
// hydrostatics panel's table of a box hull, whose volume is exactly L B T.
#include <gtest/gtest.h>

#include <fstream>

#include <QElapsedTimer>
#include <QHeaderView>
#include <QTableWidget>
#include <QThread>

#include <vtkPolyData.h>

#include "GuiTestSupport.h"
#include "gui/geometry/GeometryImportDialog.h"
#include "gui/geometry/HydrostaticsPanel.h"
#include "gui/geometry/ShipPreview.h"
#include "gui/geometry/SurfaceEntry.h"
#include "io/geometry/StlWriter.h"
#include "solver/geometry/ClosedFormBodies.h"

namespace keelson::gui {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// A 2 m x 1 m x 1 m box with its keel at z = 0.
constexpr double L = 2.0, B = 1.0, H = 1.0;

TriSurface boxHull()
{
    return makeBox(Vec3(-0.5 * L, -0.5 * B, 0), Vec3(0.5 * L, 0.5 * B, H), 2, 1, 1);
}

class ShipGeometryTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::application();
        fs::create_directories(folder.path() / "hulls");
        hullFile = folder.path() / "hulls" / "box.stl";
        writeStl(hullFile, boxHull());
        caseFile = folder.path() / "ship.json";
        original = test::exampleCase();
    }

    test::TemporaryFolder folder;
    fs::path hullFile;
    fs::path caseFile;
    json original;
};

int columnOf(const QTableWidget& table, const QString& header)
{
    for (int j = 0; j < table.columnCount(); ++j) {
        if (table.horizontalHeaderItem(j)->text() == header) return j;
    }
    return -1;
}

TEST_F(ShipGeometryTest, ImportAppendsTheExactEntryAsOneEditThatUndoTakesBack)
{
    CaseDocument document;
    document.reset(original, QString::fromStdString(caseFile.string()));
    SurfaceImportChoice choice;
    choice.file = QString::fromStdString(hullFile.string());
    choice.name = defaultSurfaceName(choice.file, document.caseJson());
    choice.unit = LengthUnit::Millimetre;
    choice.upAxis = Axis::PlusY;
    choice.forwardAxis = Axis::MinusX;
    const json entry = surfaceEntry(choice, document.filePath());
    // Saved case: the file relative to its folder.
    const json expected = {{"name", "box"}, {"file", "hulls/box.stl"}, {"lengthUnit", "mm"},
                           {"upAxis", "+y"}, {"forwardAxis", "-x"}};
    EXPECT_EQ(entry, expected);

    ASSERT_TRUE(appendSurface(document, entry));
    EXPECT_EQ(document.undoStack()->count(), 1);
    json after = original;
    after["geometry"] = {{"surfaces", {expected}}};
    EXPECT_EQ(document.caseJson(), after);

    // A second surface is inserted after the first, again one command.
    choice.name = defaultSurfaceName(choice.file, document.caseJson());
    EXPECT_EQ(choice.name, "box_2");
    ASSERT_TRUE(appendSurface(document, surfaceEntry(choice, document.filePath())));
    EXPECT_EQ(document.undoStack()->count(), 2);
    EXPECT_EQ(document.caseJson()["geometry"]["surfaces"].size(), 2u);
    EXPECT_EQ(document.caseJson()["geometry"]["surfaces"][1]["name"], "box_2");

    document.undoStack()->undo();
    EXPECT_EQ(document.caseJson(), after);
    document.undoStack()->undo();
    EXPECT_EQ(document.caseJson(), original);  // /geometry gone again, key order and all
    EXPECT_EQ(document.caseJson().dump(), original.dump());
    document.undoStack()->redo();
    EXPECT_EQ(document.caseJson(), after);

    // An untitled case keeps the absolute path.
    EXPECT_EQ(surfaceEntry(choice, QString())["file"], fs::absolute(hullFile).lexically_normal().string());
}

TEST_F(ShipGeometryTest, SurfaceNamesAreUniqueWordsOfTheSchema)
{
    const json doc = {{"geometry", {{"surfaces", {{{"name", "hull"}, {"file", "a.stl"}}}}}}};
    EXPECT_EQ(defaultSurfaceName("/x/DTC-scaled.stl.gz", doc), "DTC-scaled");
    EXPECT_EQ(defaultSurfaceName("/x/hull.obj", doc), "hull_2");
    EXPECT_EQ(defaultSurfaceName("/x/3 blade prop.stl", doc), "_3_blade_prop");
    EXPECT_TRUE(surfaceNameProblem("rudder", doc).isEmpty());
    EXPECT_FALSE(surfaceNameProblem("hull", doc).isEmpty());
    EXPECT_FALSE(surfaceNameProblem("my hull", doc).isEmpty());
    EXPECT_FALSE(surfaceNameProblem("", doc).isEmpty());
}

TEST_F(ShipGeometryTest, TheDialogShowsTheBoundingBoxInMetresAndKeelsonAxes)
{
    // A file in millimetres with y up and the bow at +x: 2000 x 1000 (up) x 600 (to port
    // is -z in the file, since port = up x forward = y x x = -z).
    BoundingBox fileBox;
    fileBox.min = Vec3(0, 0, -300);
    fileBox.max = Vec3(2000, 1000, 300);
    const BoundingBox b = convertedBoundingBox(fileBox, LengthUnit::Millimetre, Axis::PlusX, Axis::PlusY);
    // 1e-3 is not a binary fraction: the products are within an ulp or two of the values.
    EXPECT_NEAR(b.min.x(), 0.0, 1e-15);
    EXPECT_NEAR(b.max.x(), 2.0, 1e-15);
    EXPECT_NEAR(b.min.y(), -0.3, 1e-15);
    EXPECT_NEAR(b.max.y(), 0.3, 1e-15);
    EXPECT_NEAR(b.min.z(), 0.0, 1e-15);
    EXPECT_NEAR(b.max.z(), 1.0, 1e-15);

    GeometryImportDialog dialog("/x/hull.stl", fileBox, 12, original);
    EXPECT_EQ(dialog.choice().name, "hull");
    EXPECT_TRUE(dialog.boxText().contains("length 2000 m")) << dialog.boxText().toStdString();
    dialog.setUnit(LengthUnit::Millimetre);
    dialog.setAxes(Axis::PlusX, Axis::PlusY);
    EXPECT_TRUE(dialog.boxText().contains("length 2 m")) << dialog.boxText().toStdString();
    EXPECT_TRUE(dialog.boxText().contains("beam 0.6 m")) << dialog.boxText().toStdString();
    EXPECT_TRUE(dialog.boxText().contains("height 1 m")) << dialog.boxText().toStdString();
    EXPECT_TRUE(dialog.problem().isEmpty());
    dialog.setAxes(Axis::PlusY, Axis::MinusY);
    EXPECT_TRUE(dialog.problem().contains("parallel")) << dialog.problem().toStdString();
    dialog.setAxes(Axis::PlusX, Axis::PlusZ);
    dialog.setName("two words");
    EXPECT_FALSE(dialog.problem().isEmpty());
    dialog.setName("hull");
    EXPECT_TRUE(dialog.problem().isEmpty());
    EXPECT_EQ(dialog.choice().unit, LengthUnit::Millimetre);
}

TEST_F(ShipGeometryTest, ThePanelTabulatesABoxHullWithTheExactVolume)
{
    json doc = original;
    doc["geometry"] = {{"surfaces", {{{"name", "hull"}, {"file", "hulls/box.stl"}}}}};
    doc["hydrostatics"] = {{"draft", 0.4}, {"drafts", {{"from", 0.2}, {"to", 1.0}, {"step", 0.2}}}};
    doc["domain"] = {{"speed", {{"froude", 0.3}}}};
    const ShipPreviewResult r = computeShipPreview(doc, caseFile.string());
    ASSERT_EQ(r.surfaces.size(), 1u);
    ASSERT_TRUE(r.hull) << r.hullProblem.toStdString();
    ASSERT_TRUE(r.atDraft) << r.draftProblem.toStdString();
    EXPECT_EQ(r.importReports.size(), 1);
    ASSERT_TRUE(r.domain) << r.domainProblem.toStdString();
    ASSERT_TRUE(r.drawing.domain);
    ASSERT_TRUE(r.drawing.waterplane);
    // The waterplane drawn at the draft: L x B.
    EXPECT_NEAR(render::polygonArea(r.drawing.waterplane), L * B, 1e-14 * L * B);

    HydrostaticsPanel panel;
    panel.showResult(std::make_shared<const ShipPreviewResult>(r));
    const QTableWidget& table = *panel.table();
    ASSERT_EQ(table.rowCount(), 5);
    const int draftColumn = columnOf(table, "draft [m]");
    const int volumeColumn = columnOf(table, "volume [m^3]");
    const int areaColumn = columnOf(table, "waterplane area [m^2]");
    ASSERT_GE(draftColumn, 0);
    ASSERT_GE(volumeColumn, 0);
    ASSERT_GE(areaColumn, 0);
    EXPECT_EQ(columnOf(table, "GM_T [m]"), -1);  // no KG in the case
    for (int i = 0; i < table.rowCount(); ++i) {
        const double T = table.item(i, draftColumn)->data(Qt::UserRole).toDouble();
        EXPECT_NEAR(T, 0.2 * (i + 1), 1e-15);
        // Exact on the box's triangulation; the divergence-theorem sums round to ~1e-15.
        EXPECT_NEAR(table.item(i, volumeColumn)->data(Qt::UserRole).toDouble(), L * B * T, 1e-12 * L * B * T);
        EXPECT_NEAR(table.item(i, areaColumn)->data(Qt::UserRole).toDouble(), L * B, 1e-12 * L * B);
    }
    EXPECT_TRUE(panel.stateText().contains("closed")) << panel.stateText().toStdString();
    EXPECT_TRUE(panel.dimensionsText().contains("L_oa")) << panel.dimensionsText().toStdString();
    EXPECT_TRUE(panel.domainText().contains("Fr")) << panel.domainText().toStdString();

    // The CSV export is the table: the same headers and values.
    const fs::path csv = folder.path() / "hydrostatics.csv";
    panel.exportCsv(QString::fromStdString(csv.string()));
    std::ifstream in(csv);
    std::string header, first;
    std::getline(in, header);
    std::getline(in, first);
    EXPECT_EQ(header.rfind("draft [m],trim [deg],heel [deg],volume [m^3],", 0), 0u) << header;
    EXPECT_EQ(first.rfind("0.2,0,0,0.4,", 0), 0u) << first;
}

TEST_F(ShipGeometryTest, AnOpenHullIsDrawnButGetsNoTableAndABadFileIsReported)
{
    // The box without its last triangle: two open edges... three, the triangle's sides.
    const TriSurface box = boxHull();
    std::vector<TriSurface::Triangle> triangles = box.triangles();
    triangles.pop_back();
    writeStl(folder.path() / "open.stl", TriSurface(box.points(), triangles));
    {
        std::ofstream truncated(folder.path() / "truncated.stl", std::ios::binary);
        truncated << std::string(80, ' ') << std::string("\x0c\x00\x00\x00", 4) << std::string(30, 'x');
    }
    json doc = original;
    doc["geometry"] = {{"surfaces",
                        {{{"name", "hull"}, {"file", "open.stl"}}, {{"name", "rudder"}, {"file", "truncated.stl"}}}}};
    doc["hydrostatics"] = {{"draft", 0.4}};
    const ShipPreviewResult r = computeShipPreview(doc, caseFile.string());
    ASSERT_EQ(r.surfaces.size(), 2u);
    ASSERT_TRUE(r.surfaces[0].imported);
    EXPECT_FALSE(r.hull);
    EXPECT_EQ(r.drawing.surfaces.size(), 1u);  // the open hull, drawn; the unreadable rudder not
    EXPECT_FALSE(r.drawing.waterplane);
    EXPECT_FALSE(r.surfaces[1].imported);
    EXPECT_TRUE(r.surfaces[1].problem.contains("truncated.stl")) << r.surfaces[1].problem.toStdString();

    HydrostaticsPanel panel;
    panel.showResult(std::make_shared<const ShipPreviewResult>(r));
    EXPECT_EQ(panel.table()->rowCount(), 0);
    EXPECT_TRUE(panel.stateText().contains("3 open edges")) << panel.stateText().toStdString();
    EXPECT_TRUE(panel.stateText().contains("Hydrostatics need a closed hull")) << panel.stateText().toStdString();
    EXPECT_TRUE(panel.stateText().contains("rudder")) << panel.stateText().toStdString();
    EXPECT_THROW(panel.exportCsv(QString::fromStdString((folder.path() / "none.csv").string())), std::runtime_error);
}

TEST_F(ShipGeometryTest, TheBackgroundPreviewReadsASurfaceAgainOnlyWhenItsEntryChanges)
{
    json doc = original;
    doc["geometry"] = {{"surfaces", {{{"name", "hull"}, {"file", "hulls/box.stl"}}}}};
    doc["hydrostatics"] = {{"draft", 0.4}};
    ShipPreview preview;
    std::vector<ShipPreviewResultPtr> results;
    QObject::connect(&preview, &ShipPreview::ready, [&](const ShipPreviewResultPtr& r) { results.push_back(r); });
    const auto waitForResults = [&](std::size_t n) {
        QElapsedTimer clock;
        clock.start();
        while ((results.size() < n || preview.isBuilding()) && clock.elapsed() < 5000) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
            QThread::msleep(2);
        }
        return results.size() >= n;
    };
    const QString file = QString::fromStdString(caseFile.string());
    preview.request(doc, file);
    ASSERT_TRUE(waitForResults(1));
    ASSERT_TRUE(results[0]->atDraft);
    EXPECT_NEAR(results[0]->atDraft->volume, L * B * 0.4, 1e-12);

    doc["hydrostatics"]["draft"] = 0.5;  // the same surface: not read again
    preview.request(doc, file);
    ASSERT_TRUE(waitForResults(2));
    EXPECT_EQ(results[1]->surfaces[0].imported, results[0]->surfaces[0].imported);
    EXPECT_EQ(results[1]->hull, results[0]->hull);
    EXPECT_TRUE(results[1]->importReports.isEmpty());
    EXPECT_NEAR(results[1]->atDraft->volume, L * B * 0.5, 1e-12);

    doc["geometry"]["surfaces"][0]["transform"] = {{"scale", 2.0}};  // a new entry: read again
    preview.request(doc, file);
    ASSERT_TRUE(waitForResults(3));
    EXPECT_NE(results[2]->surfaces[0].imported, results[0]->surfaces[0].imported);
    EXPECT_EQ(results[2]->importReports.size(), 1);
    EXPECT_NEAR(results[2]->atDraft->volume, (2 * L) * (2 * B) * 0.5, 1e-12);
}

}  // namespace
}  // namespace keelson::gui
