#pragma once
// The case being edited as it will start, for the 3D view and the boundary-condition
// editor before any run: a valid case is set up exactly as a run sets it up (CaseRun, into
// a temporary folder that is removed again), giving its mesh and initial fields; a case
// that is not valid yet gives its mesh alone (io/setup/MeshFromCase.h). Built in a
// background thread, so a large mesh does not freeze the window; requests made while a
// build is under way are coalesced, and the latest is built next.

#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include <nlohmann/json.hpp>

#include "gui/run/RunSnapshot.h"
#include "solver/mesh/PolyMesh.h"

class QThread;

namespace keelson::gui {

class MeshPreview : public QObject {
    Q_OBJECT
public:
    explicit MeshPreview(QObject* parent = nullptr);
    ~MeshPreview() override;  // waits for a build under way

    // `runnable` is the case with defaults filled in when it is valid, else null.
    void request(const nlohmann::json& document, const nlohmann::json* runnable, const QString& caseFile);
    bool isBuilding() const { return thread_ != nullptr; }

signals:
    // `initial` is null when the case could not be set up (failed() says why).
    void ready(const keelson::gui::MeshSnapshotPtr& mesh, const keelson::gui::FieldSnapshotPtr& initial,
               const std::vector<keelson::Patch>& patches);
    void failed(const QString& reason);

private:
    struct Request {
        nlohmann::json mesh;
        nlohmann::json runnable;  // null when the case is not valid
        Vec3 gravity;
        std::string caseName;
        QString caseFile;
    };
    void startNext();

    QThread* thread_ = nullptr;
    std::optional<Request> pending_;
    nlohmann::json lastBuilt_;  // {mesh, runnable} of the last build
};

}  // namespace keelson::gui

Q_DECLARE_METATYPE(std::vector<keelson::Patch>)
