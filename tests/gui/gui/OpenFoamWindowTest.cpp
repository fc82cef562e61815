// The File menu's OpenFOAM commands in a real window (an X display; Xvfb when there is
// none): the default case exported for two MPI ranks, a folder in use refused with the
// case left as it was, and an interFoam run's time folders (here the export's own initial
// state and a copy of it at a later time) read back and shown on the time slider.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <QApplication>
#include <QMenuBar>

#include "GuiTestSupport.h"
#include "XvfbDisplay.h"
#include "gui/MainWindow.h"
#include "gui/view/SceneView.h"
#include "io/results/ResultsReader.h"

namespace keelson::gui {
namespace {

namespace fs = std::filesystem;

TEST(OpenFoamWindow, ExportsTheCaseAndShowsAnInterFoamRunsResults)
{
    static test::XvfbDisplay display;
    test::application();
    test::TemporaryFolder folder;
    MainWindow window;
    window.show();
    // Before a case is open there is nothing to export, and that is said.
    EXPECT_TRUE(
        window.exportToOpenFoam(QString::fromStdString((folder.path() / "none").string()), 1)
            .startsWith(QStringLiteral("The case cannot be exported")));
    EXPECT_FALSE(fs::exists(folder.path() / "none"));
    window.newCase(false);

    const QStringList menu = [&] {
        QStringList texts;
        for (QAction* a : window.menuBar()->actions().front()->menu()->actions())
            texts << a->text();
        return texts;
    }();
    EXPECT_TRUE(menu.contains(QStringLiteral("&Export to OpenFOAM...")));
    EXPECT_TRUE(menu.contains(QStringLiteral("Open OpenFOAM &Results...")));

    const fs::path foam = folder.path() / "damBreakFoam";
    ASSERT_EQ(window.exportToOpenFoam(QString::fromStdString(foam.string()), 2).toStdString(), "");
    EXPECT_TRUE(fs::exists(foam / "constant/polyMesh/owner"));
    EXPECT_TRUE(fs::exists(foam / "0/alpha.water"));
    std::ifstream decomposition(foam / "system/decomposeParDict");
    EXPECT_NE(std::string(std::istreambuf_iterator<char>(decomposition), {})
                  .find("numberOfSubdomains 2;"),
              std::string::npos);
    EXPECT_FALSE(window.document().isModified());

    // A second export into the same folder is refused and writes nothing.
    const auto entries = [&] {
        return std::distance(fs::recursive_directory_iterator(foam),
                             fs::recursive_directory_iterator());
    };
    const auto before = entries();
    EXPECT_TRUE(window.exportToOpenFoam(QString::fromStdString(foam.string()), 2)
                    .contains(QStringLiteral("the folder exists and is not empty")));
    EXPECT_EQ(entries(), before);

    // "A run": the initial state again at 0.5 s. (The case's own preview first, which would
    // otherwise arrive after the results and replace them in the view.)
    fs::copy(foam / "0", foam / "0.5");
    EXPECT_TRUE(test::waitFor([&] { return window.sceneView()->showsFields(); }));
    ASSERT_EQ(
        window.openOpenFoamResults(QString::fromStdString(foam.string()), false).toStdString(), "");
    const fs::path converted = foam / MainWindow::kOpenFoamResultsFolder;
    EXPECT_EQ(window.resultsDirectory().toStdString(), converted.string());
    EXPECT_EQ(results::ResultsReader(converted).times(), (std::vector<double>{0.0, 0.5}));
    EXPECT_EQ(window.sceneView()->shownTime(), 0.5);
    test::waitFor([] { return false; }, 500);  // let the view draw
    window.grab().toImage().save(
        QStringLiteral(KEELSON_BINARY_DIR "/keelson-openfoam-results.png"));
    // Read again, replacing the first reading.
    EXPECT_EQ(window.openOpenFoamResults(QString::fromStdString(foam.string()), true).toStdString(),
              "");
    // Without `replace` an earlier reading is left alone, and that is said.
    EXPECT_TRUE(window.openOpenFoamResults(QString::fromStdString(foam.string()), false)
                    .contains(QStringLiteral("not empty")));
}

}  // namespace
}  // namespace keelson::gui
