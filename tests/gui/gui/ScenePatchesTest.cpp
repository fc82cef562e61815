// The 3D view's patches (issue 4, item 5: "the mesh and its patches (coloured, pickable,
// with names)"), on the dam break in a real view (an X display; Xvfb when there is none):
// every drawn patch has its own colour, the actors carry it, the legend names every patch
// in that colour, the "Patch names" box hides the legend, and a click on a patch names and
// highlights it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include <QVTKOpenGLNativeWidget.h>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QImage>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QThread>
#include <QToolBar>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkLegendBoxActor.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkUnstructuredGrid.h>

#include "GuiTestSupport.h"
#include "XvfbDisplay.h"
#include "gui/view/SceneView.h"
#include "io/render/DampingSurfaces.h"
#include "io/render/Scene.h"
#include "io/results/MeshToVtk.h"
#include "io/setup/MeshFromCase.h"

namespace keelson::gui {
namespace {

void pump(int milliseconds)
{
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < milliseconds) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(2);
    }
}

double distance(const render::Rgb& a, const double* b)
{
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

class ScenePatchesTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        static test::XvfbDisplay display;
        QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
        test::application();
    }

    void SetUp() override
    {
        const nlohmann::json doc = test::exampleCase();
        mesh = meshFromCase(doc.at("mesh"), CaseDocument::templateCasePath().toStdString());
        auto s = std::make_shared<MeshSnapshot>();
        s->cells = results::cellsToVtk(mesh);
        s->boundary = results::boundaryToVtk(mesh);
        s->caseName = doc.at("name").get<std::string>();
        const nlohmann::json& g = doc.at("fluids").at("gravity");  // -y: the tank stands in x-y
        s->gravity = Vec3(g.at(0).get<double>(), g.at(1).get<double>(), g.at(2).get<double>());
        snapshot = s;
        view.resize(900, 600);
        view.show();
        view.showMesh(snapshot);
        pump(300);
    }

    vtkRenderer* renderer()
    {
        auto* widget = view.findChild<QVTKOpenGLNativeWidget*>();
        return widget->renderWindow()->GetRenderers()->GetFirstRenderer();
    }

    PolyMesh mesh;
    MeshSnapshotPtr snapshot;
    SceneView view;
};

TEST_F(ScenePatchesTest, EachPatchOfTheDamBreakHasItsOwnColourAndTheLegendNamesThemAll)
{
    const render::Scene& scene = view.scene();
    const std::vector<render::PatchSwatch> swatches = scene.patchSwatches();  // a copy: the next build replaces them
    ASSERT_EQ(swatches.size(), mesh.patches().size());
    std::size_t drawn = 0;
    for (std::size_t p = 0; p < swatches.size(); ++p) {
        EXPECT_EQ(swatches[p].name, mesh.patches()[p].name);
        // The front and back of the 2D dam break are its plane: not drawn, but listed.
        EXPECT_EQ(swatches[p].drawn, swatches[p].type != "empty") << swatches[p].name;
        if (swatches[p].drawn) ++drawn;
    }
    EXPECT_EQ(drawn, 4u);  // leftWall, rightWall, lowerWall, atmosphere

    // Own colours: any two drawn patches differ by at least 0.15 in RGB (Tol's muted
    // entries are 0.25 or more apart; 0.15 is well beyond what a reader could confuse).
    for (std::size_t a = 0; a < swatches.size(); ++a) {
        for (std::size_t b = a + 1; b < swatches.size(); ++b) {
            if (!swatches[a].drawn || !swatches[b].drawn) continue;
            const double* cb = swatches[b].colour.data();
            EXPECT_GT(distance(swatches[a].colour, cb), 0.15)
                << swatches[a].name << " and " << swatches[b].name;
        }
    }

    // The actors draw each patch's faces in its colour (the patch number rides on the faces).
    std::set<int> seen;
    vtkActorCollection* actors = renderer()->GetActors();
    actors->InitTraversal();
    while (vtkActor* actor = actors->GetNextActor()) {
        auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
        if (data == nullptr || data->GetNumberOfCells() == 0) continue;
        vtkDataArray* patch = data->GetCellData()->GetArray("patch");
        if (patch == nullptr || !actor->GetPickable()) continue;  // the highlight is not pickable
        const int p = static_cast<int>(patch->GetTuple1(0));
        ASSERT_LT(static_cast<std::size_t>(p), swatches.size());
        for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
            ASSERT_EQ(static_cast<int>(patch->GetTuple1(c)), p) << "an actor holds two patches";
        }
        EXPECT_LT(distance(swatches[static_cast<std::size_t>(p)].colour, actor->GetProperty()->GetColor()), 1e-12);
        seen.insert(p);
    }
    EXPECT_EQ(seen.size(), drawn);

    // The legend lists every patch name, in its patch's colour.
    vtkLegendBoxActor* legend = scene.patchLegend();
    ASSERT_NE(legend, nullptr);
    ASSERT_EQ(legend->GetNumberOfEntries(), static_cast<int>(swatches.size()));
    for (int i = 0; i < legend->GetNumberOfEntries(); ++i) {
        const std::string entry = legend->GetEntryString(i);
        EXPECT_EQ(entry.rfind(swatches[static_cast<std::size_t>(i)].name, 0), 0u) << entry;
        // Its square in the patch's colour (8-bit RGB, rounded: half a level per component,
        // sqrt(3)/2 levels at most in all).
        vtkDataArray* rgb = legend->GetEntrySymbol(i)->GetCellData()->GetScalars();
        ASSERT_NE(rgb, nullptr);
        const double* c = rgb->GetTuple3(0);
        const double level[3] = {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0};
        EXPECT_LT(distance(swatches[static_cast<std::size_t>(i)].colour, level), 1.0 / 255.0);
    }
    EXPECT_TRUE(renderer()->HasViewProp(legend));
    pump(200);
    view.grab().toImage().save(QStringLiteral(KEELSON_BINARY_DIR "/scene-patches.png"));

    // "Patch names" off: no legend; the colours stay.
    view.setPatchNamesShown(false);
    EXPECT_EQ(view.scene().patchLegend(), nullptr);
    EXPECT_EQ(view.scene().patchSwatches().size(), swatches.size());
    view.setPatchNamesShown(true);
    EXPECT_NE(view.scene().patchLegend(), nullptr);
}

TEST_F(ScenePatchesTest, AClickOnAPatchNamesAndHighlightsIt)
{
    // A lowerWall face away from the corners: its centre lies on the mid-plane, where the
    // view draws the patch's trace.
    vtkPolyData* boundary = snapshot->boundary;
    vtkDataArray* patchOfFace = boundary->GetCellData()->GetArray("patch");
    const auto lower = static_cast<int>(std::distance(
        mesh.patches().begin(),
        std::find_if(mesh.patches().begin(), mesh.patches().end(),
                     [](const Patch& p) { return p.name == "lowerWall"; })));
    double target[3] = {0, 0, 0};
    double best = std::numeric_limits<double>::max();
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < boundary->GetNumberOfCells(); ++c) {
        if (static_cast<int>(patchOfFace->GetTuple1(c)) != lower) continue;
        boundary->GetCellPoints(c, ids);
        double centre[3] = {0, 0, 0};
        for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
            double x[3];
            boundary->GetPoint(ids->GetId(i), x);
            for (int d = 0; d < 3; ++d) centre[d] += x[d] / double(ids->GetNumberOfIds());
        }
        // A quarter of the tank's width from the left wall (the obstacle stands further right).
        const double offset = std::abs(centre[0] - 0.07);
        if (offset < best) {
            best = offset;
            std::copy(centre, centre + 3, target);
        }
    }
    ASSERT_LT(best, 0.05);

    vtkRenderer* r = renderer();
    r->SetWorldPoint(target[0], target[1], target[2], 1.0);
    r->WorldToDisplay();
    const double* display = r->GetDisplayPoint();
    auto* widget = view.findChild<QVTKOpenGLNativeWidget*>();
    const double ratio = widget->devicePixelRatioF();
    const QPoint at(static_cast<int>(std::lround(display[0] / ratio)),
                    static_cast<int>(std::lround((r->GetRenderWindow()->GetSize()[1] - 1 - display[1]) / ratio)));
    ASSERT_TRUE(widget->rect().contains(at)) << at.x() << ", " << at.y();

    QString picked;
    QObject::connect(&view, &SceneView::patchPicked, [&](const QString& name) { picked = name; });
    QMouseEvent press(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QMouseEvent release(QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QCoreApplication::sendEvent(widget, &press);
    QCoreApplication::sendEvent(widget, &release);
    EXPECT_EQ(picked.toStdString(), "lowerWall");
    EXPECT_EQ(view.highlightedPatch().toStdString(), "lowerWall");
}

TEST_F(ScenePatchesTest, DampingZonesAreDrawnWhileTheirBoxIsTicked)
{
    QCheckBox* shown = nullptr;
    for (QCheckBox* box : view.findChildren<QCheckBox*>()) {
        if (box->text() == "Damping zones") shown = box;
    }
    ASSERT_NE(shown, nullptr);
    // Offered or not is the tool bar action's visibility: the box itself may sit in the
    // bar's extension menu when the view is narrow.
    QAction* offered = nullptr;
    for (QToolBar* bar : view.findChildren<QToolBar*>()) {
        for (QAction* action : bar->actions()) {
            if (bar->widgetForAction(action) == shown) offered = action;
        }
    }
    ASSERT_NE(offered, nullptr);
    EXPECT_FALSE(offered->isVisible());  // the dam break has no zones
    EXPECT_EQ(view.scene().dampingSurfaces(), nullptr);

    // A beach over the last 0.1 m of the tank (x = 0.484 to 0.584 m), as the case file puts it.
    nlohmann::json doc = test::exampleCase();
    doc["waveDamping"] = nlohmann::json::parse(R"([{"name": "beach", "type": "planar",
        "origin": [0.484, 0, 0], "direction": [1, 0, 0], "start": 0, "end": 0.1, "rate": 5}])");
    view.setDampingZones(render::caseDampingZones(doc));
    pump(200);
    EXPECT_TRUE(offered->isVisible());
    ASSERT_NE(view.scene().dampingSurfaces(), nullptr);
    double bounds[6];
    view.scene().dampingSurfaces()->GetBounds(bounds);
    EXPECT_NEAR(bounds[0], 0.484, 1e-12);

    shown->setChecked(false);
    pump(200);
    EXPECT_EQ(view.scene().dampingSurfaces(), nullptr);
    shown->setChecked(true);
    pump(200);
    EXPECT_NE(view.scene().dampingSurfaces(), nullptr);
}

}  // namespace
}  // namespace keelson::gui
