#pragma once
// The Keelson workbench window: the case tree (left), the property and boundary-condition
// editors (right), the 3D view (centre), the live plots and the log (bottom), a progress
// bar and the event-loop latency in the status bar. It owns the case document and the run
// controller and connects them; the menus and toolbar carry the usual desktop actions
// (MainWindowActions.cpp), and File -> Import geometry with the ship's preview and its
// hydrostatics panel (MainWindowGeometry.cpp). Layout and recent files persist in QSettings.

#include <QMainWindow>
#include <QStringList>

#include <memory>

#include "gui/document/CaseDocument.h"
#include "gui/geometry/ShipPreview.h"
#include "gui/run/EventLoopLatency.h"
#include "gui/run/RunController.h"
#include "gui/view/MeshPreview.h"
#include "gui/window/CaseTree.h"

class QAction;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QStackedWidget;
class QThread;

namespace keelson::gui {

class BoundaryConditionEditor;
class DiskPreview;
class HydrostaticsPanel;
class LivePlots;
class PropertyEditor;
class RunProgress;
class SceneView;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a case file; on failure shows why and keeps the current case. Asks first when
    // the current case has unsaved changes (unless `ask` is false).
    bool openCase(const QString& path, bool ask = true);
    void newCase(bool ask = true);
    // Reads a surface file in the background; then asks for its name, unit and axes
    // (GeometryImportDialog, window-modal) and appends it to /geometry/surfaces as one
    // undoable edit. A file that cannot be read is reported in a message box, and the case
    // is left as it was.
    void importGeometry(const QString& file);
    bool isReadingGeometry() const { return geometryReader_ != nullptr; }

    CaseDocument& document() { return document_; }
    RunController& runController() { return run_; }
    LivePlots* plots() const { return plots_; }
    SceneView* sceneView() const { return view_; }
    CaseTree* caseTree() const { return tree_; }
    PropertyEditor* propertyEditor() const { return properties_; }
    BoundaryConditionEditor* boundaryConditionEditor() const { return conditions_; }
    DiskPreview* diskPreview() const { return diskPreview_; }
    HydrostaticsPanel* hydrostaticsPanel() const { return hydrostatics_; }
    ShipPreview& shipPreview() { return ship_; }
    const EventLoopLatency& latency() const { return latency_; }
    QString resultsDirectory() const { return resultsDirectory_; }

    // The case as an interFoam case in the empty or new folder `dir` for `ranks` MPI ranks
    // (File > Export to OpenFOAM). Returns why it could not be ("" when done; the summary is
    // then in the log). The menu command shows the result in a message box.
    QString exportToOpenFoam(const QString& dir, int ranks);
    // An interFoam run read into `foamCase`/keelsonResults and shown in the 3D view (File >
    // Open OpenFOAM Results); `replace` drops an earlier reading there first. Returns why it
    // could not be ("" when done).
    QString openOpenFoamResults(const QString& foamCase, bool replace);
    static constexpr const char* kOpenFoamResultsFolder = "keelsonResults";

public slots:
    void startRun();
    void pauseRun();
    void stopRun();

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    // MainWindowActions.cpp
    void createActions();
    void createMenus();
    void updateActions();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    bool save();
    bool saveAs();
    bool maybeSave();
    void guardedUndo(bool redo);

    void createDocks();
    void connectDocument();
    void connectRun();
    void showSelection(const CaseTreeSelection& selection);
    void updateTitle();
    void log(const QString& line);
    void showProblems(const QString& title);
    QString runResultsDirectory() const;
    QString caseFileForRun() const;
    void requestPreview();
    // The plots' time axes over the case's start and end time while they have no data.
    void showCaseTimeSpan();

    // MainWindowOpenFoam.cpp
    void createOpenFoamActions();

    // MainWindowGeometry.cpp
    void createGeometryAction();
    void connectShipPreview();
    void requestShipPreview();
    void showImportDialog(const QString& file, const std::shared_ptr<const ImportedSurface>& surface);
    void showImportError(const QString& file, const QString& reason);
    static bool isCaseSectionWithShip(const std::string& pointer);

    CaseDocument document_;
    RunController run_;
    MeshPreview preview_;
    ShipPreview ship_;
    QThread* geometryReader_ = nullptr;
    EventLoopLatency latency_;

    CaseTree* tree_ = nullptr;
    QStackedWidget* editors_ = nullptr;
    PropertyEditor* properties_ = nullptr;
    QWidget* propertyPage_ = nullptr;
    DiskPreview* diskPreview_ = nullptr;
    HydrostaticsPanel* hydrostatics_ = nullptr;
    BoundaryConditionEditor* conditions_ = nullptr;
    SceneView* view_ = nullptr;
    LivePlots* plots_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    RunProgress* progress_ = nullptr;
    QLabel* latencyLabel_ = nullptr;
    QString resultsDirectory_;
    QString lastOpenFoamExport_;  // the summary of the last export, for its message box
    QString lastPreviewProblem_;

    QAction* newAction_ = nullptr;
    QAction* openAction_ = nullptr;
    QAction* saveAction_ = nullptr;
    QAction* saveAsAction_ = nullptr;
    QAction* importGeometryAction_ = nullptr;
    QAction* exportOpenFoamAction_ = nullptr;
    QAction* openOpenFoamResultsAction_ = nullptr;
    QAction* undoAction_ = nullptr;
    QAction* redoAction_ = nullptr;
    QAction* runAction_ = nullptr;
    QAction* pauseAction_ = nullptr;
    QAction* stopAction_ = nullptr;
    QAction* quitAction_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
};

}  // namespace keelson::gui
