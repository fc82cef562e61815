#pragma once
// The central 3D view: VTK's Qt widget drawing the one Keelson scene (io/render/Scene.h,
// shared with the headless figures) of the mesh and its patches, the free surface
// (alpha = 0.5, coloured by elevation) and a slice coloured by a chosen field with its
// colour bar. It shows, in turn, the mesh of the case being edited (MeshPreview), the
// snapshots of a run as they arrive, and afterwards any written time of the results
// folder (the time slider). Camera presets (side, top, bow, stern, iso) and fit. Each patch
// is drawn in its own colour, with a legend of their names ("Patch names"); clicking a
// patch names it (patchPicked) and highlights it.
//
// A run's snapshots are planned (their VTK data computed, render::planScene) in a worker
// thread; the window's thread only swaps the actors and renders, so the view costs the
// event loop a few tens of milliseconds per snapshot, not the whole pipeline.

#include <map>
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QString>
#include <QTimer>
#include <QWidget>

#include <vtkSmartPointer.h>

#include "gui/run/RunSnapshot.h"
#include "io/render/DiskOutline.h"
#include "io/render/SceneCamera.h"
#include "io/render/ShipDrawing.h"
#include "solver/sources/WaveDamping.h"

class QAction;
class QCheckBox;
class QThread;
class QComboBox;
class QLabel;
class QSlider;
class QVTKOpenGLNativeWidget;
class vtkActor;
class vtkGenericOpenGLRenderWindow;
class vtkPolyData;
class vtkRenderer;
class vtkUnstructuredGrid;

namespace keelson::render {
class Scene;
struct SceneOptions;
struct ScenePlan;
}
namespace keelson::results {
class ResultsReader;
}

namespace keelson::gui {

class SceneView : public QWidget {
    Q_OBJECT
public:
    explicit SceneView(QWidget* parent = nullptr);
    ~SceneView() override;

    // The mesh alone (the case before a run, or a run's mesh before its first snapshot).
    void showMesh(const MeshSnapshotPtr& mesh);
    // The mesh of a run that is starting: drawn anew only when it differs from the one on
    // show (the preview of the same case has the same cells).
    void useRunMesh(const MeshSnapshotPtr& mesh);
    // A run's fields on its mesh (the last mesh given to showMesh).
    void showFields(const FieldSnapshotPtr& fields);
    // The written times of a results folder, on the time slider; shows the latest.
    // Returns false (and leaves the view) when the folder holds no results.
    bool showResults(const QString& resultsDirectory);
    // While a run is live the slider is off (its snapshots are shown as they come).
    void setLive(bool live);

    void setCamera(render::CameraPreset preset);
    // Draws the patch `name` in a highlight colour over the scene ("" for none); false when
    // the mesh on show has no such patch.
    bool highlightPatch(const QString& name);
    QString highlightedPatch() const { return highlighted_; }
    void setSliceField(const QString& field);  // "alpha", "U", "p", "p_rgh" or "" for none
    void setVectorsShown(bool shown);           // velocity arrows on the slice
    // What colours the free surface: "" its elevation, or "U", "p", "p_rgh".
    void setSurfaceColour(const QString& field);
    void setPatchNamesShown(bool shown);        // the legend of the patches' names and colours
    // The case's actuator disks, drawn over whatever is on show.
    void setDisks(std::vector<render::DiskOutline> disks);
    // The case's wave damping zones, drawn where they begin while "Damping zones" is on.
    void setDampingZones(std::vector<DampingZone> zones);
    void setDampingZonesShown(bool shown);
    // The case's surfaces, the hull's waterplane and the towing-tank box (ShipPreview),
    // drawn with the mesh, or alone while the case has none to show. The camera fits
    // again when surfaces or the box appear or go.
    void setShip(render::ShipDrawing ship);
    const render::Scene& scene() const { return *scene_; }
    // The ship alone, in its own axes (z up, as imported), without the mesh: while the
    // Geometry, Hydrostatics or Towing tank part of the case is open. The camera refits.
    void setShipFocus(bool focus);
    bool shipFocus() const { return shipFocus_; }

    // For tests: how many scenes were drawn, and the time shown.
    long buildCount() const { return builds_; }
    double shownTime() const { return shownTime_; }
    bool showsFields() const { return hasFields_; }
    bool isPlanning() const { return planner_ != nullptr; }
    // The title of the scene on show.
    QString title() const { return title_; }
    // Whether the slice, free-surface and vector controls are offered (not in ship focus).
    bool fieldControlsShown() const;
    QString lastError() const { return lastError_; }

signals:
    void patchPicked(const QString& name, const QString& type);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void rebuild();
    render::SceneOptions sceneOptions(bool drawsCells, bool fields, double time) const;
    void showPlan(const std::shared_ptr<const render::ScenePlan>& plan, bool drawsCells);
    // The pending snapshot planned in the worker (shown by planFinished).
    void startPlan();
    void updateFieldControls();
    void showControl(QWidget* control, bool shown);
    // Renders in a later turn of the event loop: the scene's build and its rendering are
    // two shorter pauses of the window instead of one long one.
    void requestRender();
    void showPendingFields();
    void showWrittenTime(int index);
    void pick(int x, int y);

    QVTKOpenGLNativeWidget* widget_;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkSmartPointer<vtkRenderer> renderer_;
    std::unique_ptr<render::Scene> scene_;
    std::unique_ptr<results::ResultsReader> reader_;

    QLabel* sliceLabel_;
    QComboBox* field_;
    QCheckBox* freeSurface_;
    QComboBox* surfaceColour_;
    QCheckBox* vectors_;
    QCheckBox* patchNames_;
    QCheckBox* dampingZonesShown_;
    QSlider* time_;
    QLabel* timeLabel_;
    QLabel* info_;
    std::map<QWidget*, QAction*> controlActions_;  // the tool bar's action of each control

    MeshSnapshotPtr mesh_;
    vtkSmartPointer<vtkUnstructuredGrid> cells_;  // what is drawn (with fields, or bare)
    vtkSmartPointer<vtkPolyData> boundary_;
    bool hasFields_ = false;
    bool cameraPlaced_ = false;
    render::CameraPreset lastPreset_ = render::CameraPreset::Side;
    QString caseName_;
    QString title_;
    double shownTime_ = 0;
    long builds_ = 0;
    QString lastError_;
    QPoint pressAt_;

    // Run snapshots are drawn at most every max(1 s, 4 x the cost of the last one), so the
    // view takes at most a fifth of the window's time however slow the rendering.
    FieldSnapshotPtr pending_;
    QTimer refreshTimer_;
    QElapsedTimer sinceRefresh_;
    qint64 lastCostMilliseconds_ = 0;
    bool renderPending_ = false;
    QThread* planner_ = nullptr;  // planning a snapshot
    // Counts what changes the scene besides the snapshots (options, ship, disks, mesh): a
    // plan made under another count is stale when it arrives and the scene is built anew.
    long sceneVersion_ = 0;

    vtkSmartPointer<vtkActor> highlight_;  // the picked patch, drawn over the scene
    QString highlighted_;
    std::vector<render::DiskOutline> disks_;
    std::vector<DampingZone> dampingZones_;
    render::ShipDrawing ship_;
    bool shipFocus_ = false;
};

}  // namespace keelson::gui
