#include "gui/view/SceneView.h"

#include <algorithm>
#include <tuple>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPointer>
#include <QSlider>
#include <QThread>
#include <QToolBar>
#include <QVBoxLayout>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkFieldData.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIntArray.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include "gui/view/SnapshotGrid.h"
#include "io/render/Scene.h"
#include "io/render/SceneLayers.h"
#include "io/render/ScenePlan.h"
#include "io/results/ResultsReader.h"

namespace keelson::gui {

namespace {

struct PresetButton {
    render::CameraPreset preset;
    const char* label;
    const char* tip;
};

constexpr PresetButton presetButtons[] = {
    {render::CameraPreset::Side, "Side", "From starboard, bow to the right"},
    {render::CameraPreset::Top, "Top", "From above, bow to the right"},
    {render::CameraPreset::Bow, "Bow", "From ahead, looking aft"},
    {render::CameraPreset::Stern, "Stern", "From astern, looking forward"},
    {render::CameraPreset::Iso, "Iso", "From ahead, starboard and above, in perspective"},
    {render::CameraPreset::Fit, "Fit", "Fit everything into the view"},
};

}  // namespace

SceneView::SceneView(QWidget* parent)
    : QWidget(parent),
      widget_(new QVTKOpenGLNativeWidget(this)),
      window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      scene_(std::make_unique<render::Scene>(renderer_)),
      sliceLabel_(new QLabel(tr("Slice:"), this)),
      field_(new QComboBox(this)),
      freeSurface_(new QCheckBox(tr("Free surface"), this)),
      surfaceColour_(new QComboBox(this)),
      vectors_(new QCheckBox(tr("Vectors"), this)),
      patchNames_(new QCheckBox(tr("Patch names"), this)),
      dampingZonesShown_(new QCheckBox(tr("Damping zones"), this)),
      time_(new QSlider(Qt::Horizontal, this)),
      timeLabel_(new QLabel(this)),
      info_(new QLabel(this))
{
    widget_->setRenderWindow(window_);
    renderer_->SetBackground(1.0, 1.0, 1.0);  // as the headless figures
    window_->AddRenderer(renderer_);
    widget_->installEventFilter(this);

    // A tool bar, not a row of widgets: narrower than its controls (beside the case tree and
    // the properties on a small screen) it puts the last ones in its extension menu (>>)
    // instead of holding the view wide and squeezing the case tree to a sliver. So the
    // slice's and the free surface's controls and the camera come first, the legends last.
    auto* bar = new QToolBar(this);
    const auto add = [this, bar](QWidget* control) {
        controlActions_[control] = bar->addWidget(control);
    };
    add(sliceLabel_);
    field_->addItem(tr("none"), QString());
    field_->addItem(tr("α (water)"), QStringLiteral("alpha"));
    field_->addItem(tr("|U| (velocity)"), QStringLiteral("U"));
    field_->addItem(tr("p (pressure)"), QStringLiteral("p"));
    field_->addItem(tr("p_rgh"), QStringLiteral("p_rgh"));
    field_->setCurrentIndex(1);
    field_->setToolTip(tr("The field the slice through the domain is coloured by"));
    add(field_);
    vectors_->setToolTip(tr("Velocity arrows on the slice"));
    add(vectors_);
    bar->addSeparator();
    freeSurface_->setChecked(true);
    freeSurface_->setToolTip(
        tr("The alpha = 0.5 iso-surface: pale blue beside a slice, else coloured as the list "
           "beside says"));
    add(freeSurface_);
    surfaceColour_->addItem(tr("by elevation"), QString());
    surfaceColour_->addItem(tr("by |U|"), QStringLiteral("U"));
    surfaceColour_->addItem(tr("by p"), QStringLiteral("p"));
    surfaceColour_->addItem(tr("by p_rgh"), QStringLiteral("p_rgh"));
    surfaceColour_->setToolTip(
        tr("What colours the free surface, with its colour bar, while no slice is drawn "
           "(Slice: none); beside a slice the bar is the slice's and the surface is plain"));
    add(surfaceColour_);
    bar->addSeparator();
    for (const PresetButton& b : presetButtons) {
        QAction* action = bar->addAction(tr(b.label));
        action->setToolTip(tr(b.tip));
        const render::CameraPreset preset = b.preset;
        connect(action, &QAction::triggered, this, [this, preset] { setCamera(preset); });
    }
    bar->addSeparator();
    patchNames_->setChecked(true);
    patchNames_->setToolTip(tr("A legend of the patches: each is drawn in its own colour; click one to select it"));
    add(patchNames_);
    dampingZonesShown_->setChecked(true);
    dampingZonesShown_->setToolTip(
        tr("Where the case's wave damping zones begin (rose): beyond, the flow is damped"));
    add(dampingZonesShown_);
    showControl(dampingZonesShown_, false);  // while the case has none

    // Below the view: what is shown, and the written times of the results folder.
    auto* footer = new QHBoxLayout();
    footer->setContentsMargins(4, 2, 4, 2);
    info_->setStyleSheet(QStringLiteral("color: #555;"));
    footer->addWidget(info_, 1);
    time_->setEnabled(false);
    time_->setToolTip(tr("Written times of the results folder"));
    time_->setMinimumWidth(160);
    footer->addWidget(time_, 1);
    timeLabel_->setMinimumWidth(90);
    footer->addWidget(timeLabel_);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(bar);
    layout->addWidget(widget_, 1);
    layout->addLayout(footer);

    // The surface's colouring is offered while it has the colour bar: shown, with no slice.
    const auto offerSurfaceColour = [this] {
        surfaceColour_->setEnabled(freeSurface_->isChecked() &&
                                   field_->currentData().toString().isEmpty());
    };
    offerSurfaceColour();
    connect(field_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this, offerSurfaceColour] {
                offerSurfaceColour();
                rebuild();
            });
    connect(freeSurface_, &QCheckBox::toggled, this, [this, offerSurfaceColour] {
        offerSurfaceColour();
        rebuild();
    });
    connect(surfaceColour_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { rebuild(); });
    connect(vectors_, &QCheckBox::toggled, this, [this] { rebuild(); });
    connect(patchNames_, &QCheckBox::toggled, this, [this] { rebuild(); });
    connect(dampingZonesShown_, &QCheckBox::toggled, this, [this] { rebuild(); });
    connect(time_, &QSlider::valueChanged, this, &SceneView::showWrittenTime);
    refreshTimer_.setSingleShot(true);
    connect(&refreshTimer_, &QTimer::timeout, this, &SceneView::showPendingFields);
}

SceneView::~SceneView()
{
    if (planner_ != nullptr) {
        planner_->wait();
        delete planner_;
    }
}

void SceneView::showMesh(const MeshSnapshotPtr& mesh)
{
    mesh_ = mesh;
    if (!mesh_) return;
    if (caseName_ != QString::fromStdString(mesh_->caseName)) {
        cameraPlaced_ = false;
        highlightPatch(QString());
    }
    caseName_ = QString::fromStdString(mesh_->caseName);
    cells_ = mesh_->cells;
    boundary_ = mesh_->boundary;
    hasFields_ = false;
    shownTime_ = 0;
    rebuild();
}

void SceneView::useRunMesh(const MeshSnapshotPtr& mesh)
{
    if (mesh_ && mesh && mesh_->caseName == mesh->caseName &&
        mesh_->cells->GetNumberOfCells() == mesh->cells->GetNumberOfCells() &&
        mesh_->cells->GetNumberOfPoints() == mesh->cells->GetNumberOfPoints()) {
        mesh_ = mesh;
        return;
    }
    showMesh(mesh);
}

void SceneView::showFields(const FieldSnapshotPtr& fields)
{
    if (!mesh_ || !fields) return;
    pending_ = fields;
    if (refreshTimer_.isActive()) return;  // the newest snapshot is drawn when it is due
    const qint64 interval = std::max<qint64>(1000, 4 * lastCostMilliseconds_);
    const qint64 since = sinceRefresh_.isValid() ? sinceRefresh_.elapsed() : interval;
    refreshTimer_.start(static_cast<int>(std::max<qint64>(0, interval - since)));
}

void SceneView::showPendingFields()
{
    if (!mesh_ || !pending_) return;
    if (planner_ != nullptr) return;  // the newest snapshot is planned when this plan is shown
    if (shipFocus_ && !ship_.empty()) {
        // The ship alone is on show: the fields wait, unplanned, for the focus to end.
        const FieldSnapshotPtr fields = std::move(pending_);
        pending_.reset();
        try {
            cells_ = gridWithFields(*mesh_, *fields);
        } catch (const std::exception& e) {
            lastError_ = QString::fromStdString(e.what());
            return;
        }
        boundary_ = fields->boundary ? fields->boundary : mesh_->boundary;
        if (!fields->disks.empty()) disks_ = fields->disks;
        hasFields_ = true;
        shownTime_ = fields->time;
        timeLabel_->setText(tr("t = %1 s").arg(fields->time, 0, 'g', 4));
        return;
    }
    startPlan();
}

void SceneView::startPlan()
{
    const FieldSnapshotPtr fields = std::move(pending_);
    pending_.reset();
    if (!fields->disks.empty()) disks_ = fields->disks;  // disks riding on the moving body
    struct Job {
        MeshSnapshotPtr mesh;
        FieldSnapshotPtr fields;
        vtkSmartPointer<vtkPolyData> boundary;  // the worker's own copy (ScenePlan.h)
        render::SceneOptions options;
        int imageHeight = 1000;
        long version = 0;
    };
    auto job = std::make_shared<Job>();
    job->mesh = mesh_;
    job->fields = fields;
    job->boundary = vtkSmartPointer<vtkPolyData>::New();
    job->boundary->ShallowCopy(fields->boundary ? fields->boundary : mesh_->boundary);
    // Bounds are cached inside VTK's objects on first use: computed here, the worker and
    // the window's thread only read them.
    job->boundary->GetBounds();
    mesh_->cells->GetBounds();
    render::shipBounds(ship_);
    job->options = sceneOptions(true, true, fields->time);
    job->imageHeight = std::max(200, widget_->height());
    job->version = sceneVersion_;

    struct Outcome {
        vtkSmartPointer<vtkUnstructuredGrid> cells;
        std::shared_ptr<const render::ScenePlan> plan;
        QString error;
    };
    QPointer<SceneView> self(this);
    planner_ = QThread::create([self, job] {
        auto outcome = std::make_shared<Outcome>();
        try {
            outcome->cells = gridWithFields(*job->mesh, *job->fields);
            outcome->plan = render::planScene(outcome->cells, job->boundary, job->options, job->imageHeight);
        } catch (const std::exception& e) {
            outcome->error = QString::fromStdString(e.what());
        }
        // The destructor waits for this thread, so `self` is alive while the call is queued.
        QMetaObject::invokeMethod(self.data(), [self, job, outcome] {
            if (!self) return;
            self->planner_->wait();
            delete self->planner_;
            self->planner_ = nullptr;
            if (job->mesh != self->mesh_) {
                // Another mesh came meanwhile: this snapshot is of the old one.
            } else if (!outcome->error.isEmpty()) {
                self->lastError_ = outcome->error;
                self->info_->setText(outcome->error);
            } else {
                self->cells_ = outcome->cells;
                self->boundary_ = job->fields->boundary ? job->fields->boundary : job->mesh->boundary;
                self->hasFields_ = true;
                self->shownTime_ = job->fields->time;
                self->timeLabel_->setText(tr("t = %1 s").arg(job->fields->time, 0, 'g', 4));
                if (job->version == self->sceneVersion_ && !(self->shipFocus_ && !self->ship_.empty())) {
                    self->showPlan(outcome->plan, true);
                } else {
                    self->rebuild();  // the options changed while it was planned
                }
            }
            // A snapshot that came meanwhile is drawn when it is due.
            if (self->pending_ && !self->refreshTimer_.isActive()) {
                const FieldSnapshotPtr next = std::move(self->pending_);
                self->showFields(next);
            }
        }, Qt::QueuedConnection);
    });
    planner_->start();
}

bool SceneView::showResults(const QString& resultsDirectory)
{
    std::unique_ptr<results::ResultsReader> reader;
    try {
        reader = std::make_unique<results::ResultsReader>(resultsDirectory.toStdString());
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        return false;
    }
    reader_ = std::move(reader);
    caseName_ = QString::fromStdString(reader_->caseName());
    const QSignalBlocker block(time_);
    time_->setRange(0, static_cast<int>(reader_->latestTimeIndex()));
    time_->setValue(static_cast<int>(reader_->latestTimeIndex()));
    time_->setEnabled(true);
    showWrittenTime(time_->value());
    return true;
}

void SceneView::setLive(bool live)
{
    if (live) reader_.reset();
    time_->setEnabled(!live && reader_ != nullptr);
    if (!live && pending_) {  // the last snapshot of the run, at once (after one being planned)
        refreshTimer_.stop();
        showPendingFields();
    }
}

void SceneView::showWrittenTime(int index)
{
    if (!reader_) return;
    try {
        const auto i = static_cast<std::size_t>(index);
        cells_ = reader_->readCells(i);
        boundary_ = reader_->readBoundary(i);
        shownTime_ = reader_->time(i);
        hasFields_ = true;
        timeLabel_->setText(tr("t = %1 s").arg(shownTime_, 0, 'g', 4));
        rebuild();
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        info_->setText(lastError_);
    }
}

void SceneView::setSliceField(const QString& field)
{
    const int index = field_->findData(field);
    if (index >= 0) field_->setCurrentIndex(index);
}

void SceneView::setDisks(std::vector<render::DiskOutline> disks)
{
    const auto same = [](const render::DiskOutline& a, const render::DiskOutline& b) {
        return a.centre == b.centre && a.axis == b.axis && a.hubRadius == b.hubRadius &&
               a.tipRadius == b.tipRadius;
    };
    if (std::equal(disks.begin(), disks.end(), disks_.begin(), disks_.end(), same)) return;
    disks_ = std::move(disks);
    ++sceneVersion_;
    if (cells_ || !ship_.empty()) rebuild();
}

void SceneView::setDampingZones(std::vector<DampingZone> zones)
{
    const auto same = [](const DampingZone& a, const DampingZone& b) {
        return a.distance == b.distance && a.origin == b.origin && a.direction == b.direction &&
               a.start == b.start && a.end == b.end;
    };
    showControl(dampingZonesShown_, !zones.empty());
    if (std::equal(zones.begin(), zones.end(), dampingZones_.begin(), dampingZones_.end(), same)) {
        return;
    }
    dampingZones_ = std::move(zones);
    ++sceneVersion_;
    if (cells_ || !ship_.empty()) rebuild();
}

void SceneView::setDampingZonesShown(bool shown)
{
    dampingZonesShown_->setChecked(shown);
}

void SceneView::setShip(render::ShipDrawing ship)
{
    const auto layout = [](const render::ShipDrawing& d) {
        return std::tuple{d.surfaces.size(), d.domain.has_value(), d.empty()};
    };
    if (layout(ship) != layout(ship_)) cameraPlaced_ = false;
    ship_ = std::move(ship);
    ++sceneVersion_;
    updateFieldControls();
    if (cells_ || !ship_.empty()) rebuild();
}

void SceneView::setShipFocus(bool focus)
{
    if (focus == shipFocus_) return;
    shipFocus_ = focus;
    cameraPlaced_ = false;
    ++sceneVersion_;
    updateFieldControls();
    if (cells_ || !ship_.empty()) rebuild();
}

void SceneView::setVectorsShown(bool shown) { vectors_->setChecked(shown); }

void SceneView::setSurfaceColour(const QString& field)
{
    const int index = surfaceColour_->findData(field);
    if (index >= 0) surfaceColour_->setCurrentIndex(index);
}

void SceneView::setPatchNamesShown(bool shown) { patchNames_->setChecked(shown); }

bool SceneView::fieldControlsShown() const
{
    return !(shipFocus_ && !ship_.empty());
}

void SceneView::updateFieldControls()
{
    // The ship alone has no fields to slice or show.
    const bool shown = fieldControlsShown();
    for (QWidget* w : std::initializer_list<QWidget*>{sliceLabel_, field_, freeSurface_,
                                                      surfaceColour_, vectors_}) {
        showControl(w, shown);
    }
}

void SceneView::showControl(QWidget* control, bool shown)
{
    // A widget in a tool bar is shown and hidden through its action.
    controlActions_.at(control)->setVisible(shown);
}

render::SceneOptions SceneView::sceneOptions(bool drawsCells, bool fields, double time) const
{
    render::SceneOptions options;
    options.freeSurface = fields && freeSurface_->isChecked();
    options.sliceField = fields ? field_->currentData().toString().toStdString() : std::string();
    options.vectors = fields && vectors_->isChecked() && !options.sliceField.empty();
    options.surfaceField = surfaceColour_->currentData().toString().toStdString();
    options.patches = true;
    options.patchColours = true;
    options.patchLegend = patchNames_->isChecked();
    if (mesh_ && drawsCells) options.gravity = mesh_->gravity;
    // Imported surfaces are in ship axes: z up (HydrostaticHull.h).
    if (!drawsCells) options.gravity = Vec3(0, 0, -9.81);
    options.disks = disks_;
    if (dampingZonesShown_->isChecked()) options.dampingZones = dampingZones_;
    options.ship = ship_;
    if (fields) {
        options.title = tr("%1 \u2014 t = %2 s").arg(caseName_).arg(time, 0, 'f', 3).toStdString();
    } else if (!drawsCells) {
        // The ship alone: what of it is drawn.
        QStringList parts;
        const bool hull = std::any_of(ship_.surfaces.begin(), ship_.surfaces.end(),
                                      [](const render::SceneSurface& s) { return s.hull; });
        if (hull) parts << tr("hull");
        if (ship_.surfaces.size() > (hull ? 1u : 0u)) parts << tr("surfaces");
        if (ship_.waterplane && ship_.waterplane->GetNumberOfPoints() > 0) parts << tr("waterplane");
        if (ship_.domain) parts << tr("tank");
        QString drawn = parts.join(QStringLiteral(", "));
        if (parts.size() > 1) {
            drawn = QStringList(parts.mid(0, parts.size() - 1)).join(QStringLiteral(", ")) + tr(" and ") +
                    parts.last();
        }
        options.title = (caseName_.isEmpty() ? drawn : tr("%1 \u2014 %2").arg(caseName_, drawn)).toStdString();
    } else {
        options.title = caseName_.toStdString();
    }
    return options;
}

void SceneView::rebuild()
{
    if (!cells_ && ship_.empty()) return;
    ++sceneVersion_;
    // Ship focus draws the ship alone; the mesh stays for when the focus ends.
    vtkUnstructuredGrid* cells = shipFocus_ && !ship_.empty() ? nullptr : cells_.Get();
    vtkPolyData* boundary = cells != nullptr ? boundary_.Get() : nullptr;
    const bool fields = hasFields_ && cells != nullptr;
    std::shared_ptr<const render::ScenePlan> plan;
    QElapsedTimer clock;
    clock.start();
    try {
        plan = render::planScene(cells, boundary, sceneOptions(cells != nullptr, fields, shownTime_),
                                 std::max(200, widget_->height()));
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        info_->setText(lastError_);
        return;
    }
    const qint64 planning = clock.elapsed();
    showPlan(plan, cells != nullptr);
    lastCostMilliseconds_ += planning;
}

void SceneView::showPlan(const std::shared_ptr<const render::ScenePlan>& plan, bool drawsCells)
{
    QElapsedTimer clock;
    clock.start();
    try {
        scene_->setImageHeight(plan->imageHeight);
        scene_->show(plan);
        title_ = QString::fromStdString(plan->title);
        if (!cameraPlaced_) {
            // The ship alone is first seen from ahead, to starboard and above, where its
            // waterplane shows; the mesh in the preset last chosen.
            scene_->setCamera(drawsCells ? lastPreset_ : render::CameraPreset::Iso);
            cameraPlaced_ = true;
        }
        ++builds_;
        lastError_.clear();
        QString shown = drawsCells && cells_ ? tr("%1 cells%2").arg(cells_->GetNumberOfCells())
                                     .arg(scene_->isTwoDimensional() ? tr(", 2D (one cell thick)") : QString())
                               : QString();
        if (!ship_.surfaces.empty()) {
            shown += (shown.isEmpty() ? QString() : QStringLiteral(", ")) +
                     tr("%n surface(s)", nullptr, int(ship_.surfaces.size()));
        }
        if (!drawsCells && ship_.domain && ship_.domain->halfDomain) {
            shown += tr("; half domain: the water and the tank cover y \u2265 0");
        }
        info_->setText(shown);
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        info_->setText(lastError_);
    }
    lastCostMilliseconds_ = clock.elapsed();
    sinceRefresh_.start();
    requestRender();
}

void SceneView::requestRender()
{
    if (renderPending_) return;
    renderPending_ = true;
    QTimer::singleShot(0, this, [this] {
        renderPending_ = false;
        QElapsedTimer clock;
        clock.start();
        window_->Render();
        lastCostMilliseconds_ += clock.elapsed();
    });
}

void SceneView::setCamera(render::CameraPreset preset)
{
    if (preset != render::CameraPreset::Fit) lastPreset_ = preset;
    if (!cells_ && ship_.empty()) return;
    scene_->setCamera(preset);
    cameraPlaced_ = true;
    requestRender();
}

bool SceneView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == widget_) {
        if (event->type() == QEvent::MouseButtonPress) {
            pressAt_ = static_cast<QMouseEvent*>(event)->pos();
        } else if (event->type() == QEvent::MouseButtonRelease) {
            const auto* mouse = static_cast<QMouseEvent*>(event);
            // A click, not the end of a drag that turned the camera.
            if (mouse->button() == Qt::LeftButton && (mouse->pos() - pressAt_).manhattanLength() < 4) {
                pick(mouse->pos().x(), mouse->pos().y());
            }
        } else if (event->type() == QEvent::Resize && (cells_ || !ship_.empty())) {
            scene_->setImageHeight(std::max(200, widget_->height()));
        }
    }
    return QWidget::eventFilter(watched, event);
}

void SceneView::pick(int x, int y)
{
    if (!boundary_) return;
    const double ratio = widget_->devicePixelRatioF();
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.01);
    const int* size = window_->GetSize();
    if (picker->Pick(x * ratio, size[1] - 1 - y * ratio, 0, renderer_) == 0) return;
    vtkDataSet* data = picker->GetDataSet();
    if (data == nullptr || picker->GetCellId() < 0) return;
    vtkDataArray* patch = data->GetCellData()->GetArray("patch");
    auto* names = vtkStringArray::SafeDownCast(boundary_->GetFieldData()->GetAbstractArray("patchNames"));
    auto* types = vtkStringArray::SafeDownCast(boundary_->GetFieldData()->GetAbstractArray("patchTypes"));
    if (patch == nullptr || names == nullptr) return;
    const auto index = static_cast<vtkIdType>(patch->GetTuple1(picker->GetCellId()));
    if (index < 0 || index >= names->GetNumberOfValues()) return;
    const QString name = QString::fromStdString(names->GetValue(index));
    const QString type = types != nullptr && index < types->GetNumberOfValues()
                             ? QString::fromStdString(types->GetValue(index)) : QString();
    info_->setText(tr("patch %1 (%2)").arg(name, type));
    highlightPatch(name);
    emit patchPicked(name, type);
}

bool SceneView::highlightPatch(const QString& name)
{
    if (highlight_) {
        renderer_->RemoveActor(highlight_);
        highlight_ = nullptr;
    }
    highlighted_.clear();
    if (name.isEmpty() || !boundary_ || !cells_) {
        requestRender();
        return name.isEmpty();
    }
    int index = -1;
    for (const render::layers::PatchInfo& patch : render::layers::patchInfo(boundary_)) {
        if (QString::fromStdString(patch.name) == name) index = patch.index;
    }
    if (index < 0) return false;
    vtkSmartPointer<vtkPolyData> shape = render::layers::selectPatches(boundary_, {index});
    if (scene_->isTwoDimensional()) {
        // Seen along the thickness a 2D patch is its trace on the mid-plane, as the scene draws it.
        double b[6];
        cells_->GetBounds(b);
        const Vec3 centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
        shape = render::layers::planeCut(shape, centre, scene_->frame().transverse);
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(shape);
    mapper->ScalarVisibilityOff();
    highlight_ = vtkSmartPointer<vtkActor>::New();
    highlight_->SetMapper(mapper);
    highlight_->GetProperty()->SetColor(0.90, 0.38, 0.0);  // orange: stands out on viridis and grey
    highlight_->GetProperty()->SetLineWidth(5);
    highlight_->GetProperty()->SetLighting(false);
    highlight_->PickableOff();
    renderer_->AddActor(highlight_);
    highlighted_ = name;
    requestRender();
    return true;
}

}  // namespace keelson::gui
