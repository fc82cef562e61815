// Geometry import in a real window (an X display; Xvfb when there is none): a truncated
// file is refused with a message naming it and leaves the case as it was; a hull file
// dropped on the window is read in the background, named in the import dialog and
// appended to the case; with a draft and a speed in the case the 3D view shows the hull,
// its waterplane and the towing-tank box, and the hydrostatics panel its table. A
// screenshot goes to the build folder.
//
// KEELSON_GUI_TEST_HULL imports another file instead of the test's 2 m box (e.g. the DTC
// hull), with KEELSON_GUI_TEST_DRAFT [m] and KEELSON_SCREENSHOT the file name.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <QVTKOpenGLNativeWidget.h>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QImage>
#include <QMessageBox>
#include <QMimeData>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QThread>
#include <QToolBar>

#include "GuiTestSupport.h"
#include "XvfbDisplay.h"
#include "gui/MainWindow.h"
#include "gui/geometry/GeometryImportDialog.h"
#include "gui/geometry/HydrostaticsPanel.h"
#include "gui/view/SceneView.h"
#include "io/geometry/StlWriter.h"
#include "io/render/Scene.h"
#include "solver/geometry/ClosedFormBodies.h"

namespace keelson::gui {
namespace {

using test::waitFor;

// Share of the pixels within 40 levels (summed over R, G, B) of a colour.
double shareOf(const QImage& image, int r, int g, int b)
{
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    long near = 0;
    for (int y = 0; y < rgb.height(); ++y) {
        for (int x = 0; x < rgb.width(); ++x) {
            const QRgb p = rgb.pixel(x, y);
            if (std::abs(qRed(p) - r) + std::abs(qGreen(p) - g) + std::abs(qBlue(p) - b) < 40) ++near;
        }
    }
    return double(near) / (double(rgb.width()) * rgb.height());
}

void drop(MainWindow& window, const QString& file)
{
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(file)});
    QDragEnterEvent enter(QPoint(800, 500), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&window, &enter);
    EXPECT_TRUE(enter.isAccepted()) << file.toStdString();
    QDropEvent event(QPointF(800, 500), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&window, &event);
}

TEST(GeometryImportWindow, ImportsAHullAndShowsItsWaterplaneTableAndTank)
{
    static test::XvfbDisplay display;
    static test::TemporaryFolder home;
    setenv("XDG_DATA_HOME", (home.path() / "data").c_str(), 1);
    setenv("XDG_CONFIG_HOME", (home.path() / "config").c_str(), 1);
    std::filesystem::create_directories(home.path() / "runtime");
    std::filesystem::permissions(home.path() / "runtime", std::filesystem::perms::owner_all);
    setenv("XDG_RUNTIME_DIR", (home.path() / "runtime").c_str(), 1);
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    test::application();
    QCoreApplication::setApplicationName("keelson-gui-test");

    MainWindow window;
    window.newCase(false);
    window.show();
    ASSERT_TRUE(waitFor([&] { return window.isVisible(); }, 5000));
    const nlohmann::json before = window.document().caseJson();

    // A truncated binary STL (a header promising 12 triangles, then 30 bytes): refused with
    // the file and the reason; nothing changes.
    const auto truncated = home.path() / "truncated.stl";
    {
        std::ofstream out(truncated, std::ios::binary);
        out << std::string(80, ' ') << std::string("\x0c\x00\x00\x00", 4) << std::string(30, 'x');
    }
    window.importGeometry(QString::fromStdString(truncated.string()));
    QMessageBox* error = nullptr;
    ASSERT_TRUE(waitFor([&] {
        error = window.findChild<QMessageBox*>("geometryImportError");
        return error != nullptr;
    }, 5000));
    EXPECT_TRUE(error->text().contains("truncated.stl")) << error->text().toStdString();
    EXPECT_EQ(window.document().caseJson(), before);
    EXPECT_EQ(window.document().undoStack()->count(), 0);
    delete error;

    // A hull dropped on the window.
    const char* hullOverride = std::getenv("KEELSON_GUI_TEST_HULL");
    const char* draftOverride = std::getenv("KEELSON_GUI_TEST_DRAFT");
    const auto box = home.path() / "box.stl";
    writeStl(box, makeBox(Vec3(-1, -0.25, 0), Vec3(1, 0.25, 0.4), 8, 2, 2));
    const QString hullFile = hullOverride != nullptr ? QString(hullOverride) : QString::fromStdString(box.string());
    drop(window, hullFile);
    GeometryImportDialog* dialog = nullptr;
    ASSERT_TRUE(waitFor([&] {
        dialog = window.findChild<GeometryImportDialog*>();
        return dialog != nullptr && dialog->isVisible();
    }, 20000));
    dialog->setName("hull");
    dialog->accept();
    QMessageBox* refusal = window.findChild<QMessageBox*>("geometryImportError");
    ASSERT_TRUE(window.document().caseJson().contains("geometry"))
        << (refusal != nullptr ? refusal->text().toStdString() : "no message");
    const nlohmann::json entry = window.document().caseJson()["geometry"]["surfaces"][0];
    EXPECT_EQ(entry["name"], "hull");
    EXPECT_EQ(entry["file"], std::filesystem::absolute(hullFile.toStdString()).lexically_normal().string());
    EXPECT_EQ(window.document().undoStack()->count(), 1);

    // The floating position and the speed: the waterplane and the tank appear.
    const double draft = draftOverride != nullptr ? std::atof(draftOverride) : 0.16;
    ASSERT_TRUE(window.document().setValue("/hydrostatics", {{"draft", draft}}));
    ASSERT_TRUE(window.document().setValue("/domain", {{"speed", {{"froude", 0.26}}}}));
    // After the tree has selected the new surface (in a later turn of the event loop).
    waitFor([&] { return window.caseTree()->selection().pointer == "/geometry/surfaces/0"; }, 2000);
    ASSERT_TRUE(window.caseTree()->selectPointer("/hydrostatics"));
    ASSERT_TRUE(waitFor([&] {
        const ShipPreviewResultPtr& r = window.shipPreview().result();
        return !window.shipPreview().isBuilding() && r && r->domain && r->atDraft;
    }, 30000)) << (window.shipPreview().result() ? window.shipPreview().result()->domainProblem.toStdString() : "");
    const ShipPreviewResult& r = *window.shipPreview().result();
    EXPECT_TRUE(window.hydrostaticsPanel()->isVisible());
    EXPECT_TRUE(window.sceneView()->shipFocus());
    // The ship alone has no fields: the slice's and the free surface's lists are not offered.
    int lists = 0;
    for (QToolBar* bar : window.sceneView()->findChildren<QToolBar*>()) {
        for (QAction* action : bar->actions()) {
            if (auto* list = qobject_cast<QComboBox*>(bar->widgetForAction(action))) {
                ++lists;
                EXPECT_FALSE(action->isVisible()) << list->itemText(0).toStdString();
            }
        }
    }
    EXPECT_EQ(lists, 2);
    EXPECT_GT(window.hydrostaticsPanel()->table()->rowCount(), 0);
    if (hullOverride == nullptr) {
        // The 2 m x 0.5 m box at 0.16 m: 0.16 m^3 (exact triangulation, 1e-12 for round-off).
        EXPECT_NEAR(r.atDraft->volume, 2 * 0.5 * 0.16, 1e-12);
    }
    EXPECT_GE(window.sceneView()->scene().shipActorCount(), 4);  // hull, waterplane, line, tank

    // Drawn: the grey-blue hull and the blue waterplane over it, seen in the picture.
    waitFor([] { return false; }, 800);  // the view renders in a later turn of the loop
    const QImage view = window.sceneView()->grab().toImage();
    const char* shotName = std::getenv("KEELSON_SCREENSHOT");
    const QString screenshot = QStringLiteral(KEELSON_BINARY_DIR "/") +
                               (shotName != nullptr ? shotName : "keelson-geometry-import.png");
    EXPECT_TRUE(window.grab().toImage().save(screenshot));
    std::printf("screenshot: %s\n", screenshot.toStdString().c_str());
    // Hull colour (0.50, 0.60, 0.74) lit, and the water's blue blended over white or hull.
    const double hull = shareOf(view, 128, 153, 189) + shareOf(view, 100, 120, 150);
    const double water = shareOf(view, 150, 188, 237) + shareOf(view, 97, 137, 190);
    std::printf("view: hull-like pixels %.3f, water-like pixels %.3f\n", hull, water);
    // Both are in the picture (the 2 m box in its 11 m tank covers about 1 % of the view).
    EXPECT_GT(hull, 0.0005);
    EXPECT_GT(water, 0.0005);

    // Undo takes the import back (with the two edits after it).
    window.document().undoStack()->undo();
    window.document().undoStack()->undo();
    window.document().undoStack()->undo();
    EXPECT_EQ(window.document().caseJson(), before);
}

}  // namespace
}  // namespace keelson::gui
