#include "gui/view/MeshPreview.h"

#include <QPointer>
#include <QTemporaryDir>
#include <QThread>

#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include "io/results/MeshToVtk.h"
#include "io/setup/CaseRun.h"
#include "io/setup/MeshFromCase.h"

namespace keelson::gui {

MeshPreview::MeshPreview(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<MeshSnapshotPtr>();
    qRegisterMetaType<std::vector<Patch>>();
}

MeshPreview::~MeshPreview()
{
    pending_.reset();
    if (thread_ != nullptr) {
        thread_->wait();
        delete thread_;
    }
}

void MeshPreview::request(const nlohmann::json& document, const nlohmann::json* runnable,
                          const QString& caseFile)
{
    if (!document.is_object() || !document.contains("mesh")) return;
    Request r;
    r.mesh = document["mesh"];
    if (runnable != nullptr) r.runnable = *runnable;
    r.gravity = Vec3(0, 0, -9.81);
    try {
        const auto& g = document.at("fluids").at("gravity");
        r.gravity = Vec3(g.at(0).get<double>(), g.at(1).get<double>(), g.at(2).get<double>());
    } catch (const nlohmann::json::exception&) {
        // The scene's default gravity serves a case that does not give one yet.
    }
    r.caseName = document.value("name", std::string("case"));
    r.caseFile = caseFile;
    if (nlohmann::json{r.mesh, r.runnable} == lastBuilt_ && thread_ == nullptr) return;
    pending_ = std::move(r);
    if (thread_ == nullptr) startNext();
}

void MeshPreview::startNext()
{
    if (!pending_) return;
    Request r = std::move(*pending_);
    pending_.reset();
    lastBuilt_ = nlohmann::json{r.mesh, r.runnable};
    QPointer<MeshPreview> self(this);
    thread_ = QThread::create([self, r] {
        MeshSnapshotPtr snapshot;
        FieldSnapshotPtr initial;
        std::vector<Patch> patches;
        QString error;
        auto describe = [&](const PolyMesh& mesh) {
            auto s = std::make_shared<MeshSnapshot>();
            s->cells = results::cellsToVtk(mesh);
            s->boundary = results::boundaryToVtk(mesh);
            s->gravity = r.gravity;
            s->caseName = r.caseName;
            patches = mesh.patches();
            snapshot = std::move(s);
        };
        try {
            if (!r.runnable.is_null()) {
                QTemporaryDir scratch;  // the run's outputs (a copy of the case, monitors) go here
                CaseRunOptions options;
                options.resultsDirectory = scratch.path().toStdString();
                options.threads = 1;
                options.writeFields = false;
                CaseRun run(r.runnable, r.caseFile.toStdString(), options);
                describe(run.mesh());
                auto fields = std::make_shared<FieldSnapshot>();
                fields->alpha = run.model().alpha().internal();
                fields->pRgh = run.model().pRgh().internal();
                fields->p = run.model().p();
                fields->U = run.model().U().internal();
                fields->time = run.simulation().time();
                initial = std::move(fields);
            }
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        try {
            if (!snapshot) describe(meshFromCase(r.mesh, r.caseFile.toStdString()));
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        // The destructor waits for this thread, so `self` is alive while the call is queued.
        QMetaObject::invokeMethod(self.data(), [self, snapshot, initial, patches, error] {
            if (!self) return;
            self->thread_->wait();
            delete self->thread_;
            self->thread_ = nullptr;
            if (snapshot) emit self->ready(snapshot, initial, patches);
            if (!error.isEmpty()) emit self->failed(error);
            self->startNext();
        }, Qt::QueuedConnection);
    });
    thread_->start();
}

}  // namespace keelson::gui
