#pragma once
// The case's ship as the workbench shows it (issue 8): its /geometry/surfaces imported, the
// hull made ready for hydrostatics, its floating position at /hydrostatics/draft (with the
// waterplane section for the 3D view), the hydrostatic curves of the panel and the
// towing-tank domain of /domain. Read through io/ship as keelson-batch reads them, so the
// window and the batch tool say the same.
//
// Everything is computed in a background thread (a large STL must not freeze the window);
// requests made while one is under way are coalesced and the latest runs next. A surface is
// imported again only when its entry, its resolved file or the file's size or time change;
// the hull is rebuilt only when its surface or the water density change.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>

#include <nlohmann/json.hpp>
#include <vtkSmartPointer.h>

#include "io/geometry/GeometryImport.h"
#include "io/render/ShipDrawing.h"
#include "io/ship/DomainFromCase.h"
#include "solver/geometry/HydrostaticHull.h"

class QThread;
class vtkPolyData;

namespace keelson::gui {

struct ShipSurfaceState {
    std::string name;
    std::string key;  // what the import depended on (entry, file, its size and time)
    std::shared_ptr<const ImportedSurface> imported;  // null when the import failed
    vtkSmartPointer<vtkPolyData> drawing;
    QString problem;  // why the import failed
};

struct ShipPreviewResult {
    std::vector<ShipSurfaceState> surfaces;
    int hullIndex = -1;  // in /geometry/surfaces; -1 when no hull can be chosen
    std::string hullKey;
    std::shared_ptr<const HydrostaticHull> hull;  // null when not closed (hullProblem)
    vtkSmartPointer<vtkPolyData> hullDrawing;     // the closed (mirrored) hull
    QString hullProblem;

    std::optional<Scalar> draft;  // /hydrostatics/draft
    std::optional<HydrostaticProperties> atDraft;
    QString draftProblem;

    std::vector<HydrostaticProperties> curves;  // against hydrostaticDrafts (HydrostaticsTable.h)
    bool withKg = false;
    QString curvesProblem;

    std::optional<CaseDomain> domain;
    QString domainProblem;

    // Import reports of the surfaces read by this build (not those taken from the cache).
    QStringList importReports;
    render::ShipDrawing drawing;

    // The hull's size (bounding-box diagonal) for tableValue(); 0 without a hull.
    Scalar scale() const;
};
using ShipPreviewResultPtr = std::shared_ptr<const ShipPreviewResult>;

// The whole computation for one request, in the calling thread; `cache` supplies surfaces
// and the hull already imported (matched by key). For the worker and for tests.
ShipPreviewResult computeShipPreview(const nlohmann::json& caseDocument, const std::string& caseFile,
                                     const ShipPreviewResult* cache = nullptr);

class ShipPreview : public QObject {
    Q_OBJECT
public:
    explicit ShipPreview(QObject* parent = nullptr);
    ~ShipPreview() override;  // waits for a build under way

    void request(const nlohmann::json& caseDocument, const QString& caseFile);
    bool isBuilding() const { return thread_ != nullptr; }
    // The last result (null before the first).
    const ShipPreviewResultPtr& result() const { return last_; }

signals:
    void ready(const keelson::gui::ShipPreviewResultPtr& result);
    // The import reports of surfaces read anew (also of a result superseded before shown).
    void surfacesImported(const QStringList& reports);

private:
    void startNext();

    struct Request {
        nlohmann::json document;
        QString caseFile;
    };
    QThread* thread_ = nullptr;
    std::optional<Request> pending_;
    ShipPreviewResultPtr last_;
};

}  // namespace keelson::gui

Q_DECLARE_METATYPE(keelson::gui::ShipPreviewResultPtr)
