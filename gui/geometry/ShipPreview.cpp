#include "gui/geometry/ShipPreview.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include <QPointer>
#include <QThread>

#include <vtkPolyData.h>

#include "io/case/CaseFile.h"
#include "io/ship/HullFromCase.h"
#include "io/ship/HydrostaticsTable.h"

namespace keelson::gui {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr Scalar degree = std::numbers::pi / 180.0;

// What an import of the entry depends on: the entry, the file it resolves to, and that
// file's size and time, so a file written again is read again.
std::string surfaceKey(const json& entry, const std::string& caseFile)
{
    json key = {{"entry", entry}};
    if (entry.is_object() && entry.contains("file") && entry["file"].is_string()) {
        const fs::path file = resolveCasePath(caseFile, entry["file"].get<std::string>());
        key["file"] = file.string();
        std::error_code error;
        const auto size = fs::file_size(file, error);
        if (!error) key["size"] = size;
        const auto time = fs::last_write_time(file, error);
        if (!error) key["time"] = time.time_since_epoch().count();
    }
    return key.dump();
}

std::optional<Scalar> numberAt(const json& doc, const char* section, const char* key)
{
    if (!doc.contains(section) || !doc[section].is_object()) return std::nullopt;
    const json& s = doc[section];
    if (!s.contains(key) || !s[key].is_number()) return std::nullopt;
    return s[key].get<Scalar>();
}

void addSurfaces(const json& doc, const std::string& caseFile, const ShipPreviewResult* cache,
                 ShipPreviewResult& r)
{
    if (!doc.contains("geometry") || !doc["geometry"].is_object()) return;
    const json surfaces = doc["geometry"].value("surfaces", json::array());
    if (!surfaces.is_array()) return;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        ShipSurfaceState s;
        s.name = surfaces[i].is_object() ? surfaces[i].value("name", std::string()) : std::string();
        s.key = surfaceKey(surfaces[i], caseFile);
        const ShipSurfaceState* cached = nullptr;
        if (cache != nullptr) {
            for (const ShipSurfaceState& c : cache->surfaces) {
                if (c.key == s.key) cached = &c;
            }
        }
        if (cached != nullptr) {
            s = *cached;
        } else {
            try {
                auto imported = std::make_shared<ImportedSurface>(importCaseSurface(doc, i, caseFile));
                s.drawing = render::triSurfaceToVtk(imported->surface);
                r.importReports << QString::fromStdString(imported->report.summary());
                s.imported = std::move(imported);
            } catch (const std::exception& e) {
                s.problem = QString::fromStdString(e.what());
            }
        }
        r.surfaces.push_back(std::move(s));
    }
}

void addHull(const json& doc, const std::string& caseFile, const ShipPreviewResult* cache,
             ShipPreviewResult& r)
{
    try {
        r.hullIndex = static_cast<int>(hullSurfaceIndex(doc, "", caseFile));
    } catch (const std::exception& e) {
        r.hullProblem = QString::fromStdString(e.what());
        return;
    }
    const ShipSurfaceState& surface = r.surfaces.at(static_cast<std::size_t>(r.hullIndex));
    if (!surface.imported) {
        r.hullProblem = surface.problem;
        return;
    }
    const json density = doc.contains("fluids") && doc["fluids"].is_object() &&
                                 doc["fluids"].contains("water") && doc["fluids"]["water"].is_object()
                             ? doc["fluids"]["water"].value("density", json())
                             : json();
    r.hullKey = json{surface.key, density}.dump();
    if (cache != nullptr && cache->hullKey == r.hullKey && cache->hullIndex == r.hullIndex) {
        r.hull = cache->hull;
        r.hullDrawing = cache->hullDrawing;
        r.hullProblem = cache->hullProblem;
        return;
    }
    try {
        auto hull = std::make_shared<HydrostaticHull>(
            hydrostaticHullFromCase(doc, static_cast<std::size_t>(r.hullIndex), *surface.imported, caseFile));
        // A half model floats as the whole ship: its mirrored surface is drawn.
        r.hullDrawing = hull->mirroredHalfModel() ? render::triSurfaceToVtk(hull->surface()) : surface.drawing;
        r.hull = std::move(hull);
    } catch (const std::exception& e) {
        r.hullProblem = QString::fromStdString(e.what());
    }
}

void addHydrostatics(const json& doc, const std::string& caseFile, ShipPreviewResult& r)
{
    const HydrostaticHull& hull = *r.hull;
    FloatingPosition position;
    position.trim = numberAt(doc, "hydrostatics", "trim").value_or(0.0) * degree;
    position.heel = numberAt(doc, "hydrostatics", "heel").value_or(0.0) * degree;
    const std::optional<Scalar> kg = numberAt(doc, "hydrostatics", "kg");
    r.withKg = kg.has_value();
    r.draft = numberAt(doc, "hydrostatics", "draft");
    if (r.draft) {
        position.draft = *r.draft;
        try {
            r.atDraft = hull.evaluate(position, kg);
            r.drawing.waterplane = render::waterplaneSection(r.hullDrawing, r.atDraft->waterplanePoint,
                                                             r.atDraft->waterplaneNormal);
        } catch (const std::exception& e) {
            r.draftProblem = caseFile.empty() ? QString() : QString::fromStdString(caseFile + ": ");
            r.draftProblem += QStringLiteral("/hydrostatics/draft: ") + QString::fromStdString(e.what());
        }
    }
    try {
        r.curves = hull.curves(hydrostaticDrafts(doc, hull), position.trim, position.heel, kg);
    } catch (const std::exception& e) {
        r.curvesProblem = QString::fromStdString(e.what());
    }
    if (caseHasDomain(doc)) {
        try {
            r.domain = towingTankDomainFromCase(doc, hull, caseFile);
            r.drawing.domain = render::domainOutline(r.domain->domain, r.domain->settings.halfDomain);
        } catch (const std::exception& e) {
            r.domainProblem = QString::fromStdString(e.what());
        }
    }
    if (!r.atDraft) return;
    // The water over the tank, or a quarter of the hull's length around it without one.
    const BoundingBox box = hull.boundingBox();
    const double margin = 0.25 * box.span().x();
    Vec3 min = box.min - Vec3(margin, margin, 0), max = box.max + Vec3(margin, margin, 0);
    if (r.domain) {
        min = r.domain->domain.min;
        max = r.domain->domain.max;
    }
    try {
        r.drawing.water = render::waterRectangle(r.atDraft->waterplanePoint, r.atDraft->waterplaneNormal,
                                                 min.x(), max.x(), min.y(), max.y());
    } catch (const std::invalid_argument&) {
        // A waterplane heeled or trimmed to the vertical has no water to draw.
    }
}

}  // namespace

Scalar ShipPreviewResult::scale() const
{
    return hull ? hull->boundingBox().diagonal() : 0.0;
}

ShipPreviewResult computeShipPreview(const json& doc, const std::string& caseFile,
                                     const ShipPreviewResult* cache)
{
    ShipPreviewResult r;
    if (!doc.is_object()) return r;
    addSurfaces(doc, caseFile, cache, r);
    if (r.surfaces.empty()) return r;
    addHull(doc, caseFile, cache, r);
    for (std::size_t i = 0; i < r.surfaces.size(); ++i) {
        const bool isHull = static_cast<int>(i) == r.hullIndex;
        vtkSmartPointer<vtkPolyData> drawing = isHull && r.hullDrawing ? r.hullDrawing : r.surfaces[i].drawing;
        if (drawing) r.drawing.surfaces.push_back({r.surfaces[i].name, drawing, isHull});
    }
    if (r.hull) addHydrostatics(doc, caseFile, r);
    return r;
}

ShipPreview::ShipPreview(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<ShipPreviewResultPtr>();
}

ShipPreview::~ShipPreview()
{
    pending_.reset();
    if (thread_ != nullptr) {
        thread_->wait();
        delete thread_;
    }
}

void ShipPreview::request(const json& caseDocument, const QString& caseFile)
{
    Request r;
    // Only these parts of the case change what is computed.
    r.document = json::object();
    if (caseDocument.is_object()) {
        for (const char* part : {"geometry", "hydrostatics", "domain", "fluids"}) {
            if (caseDocument.contains(part)) r.document[part] = caseDocument[part];
        }
    }
    r.caseFile = caseFile;
    pending_ = std::move(r);
    if (thread_ == nullptr) startNext();
}

void ShipPreview::startNext()
{
    if (!pending_) return;
    Request r = std::move(*pending_);
    pending_.reset();
    QPointer<ShipPreview> self(this);
    ShipPreviewResultPtr cache = last_;
    thread_ = QThread::create([self, r, cache] {
        auto result = std::make_shared<const ShipPreviewResult>(
            computeShipPreview(r.document, r.caseFile.toStdString(), cache.get()));
        // The destructor waits for this thread, so `self` is alive while the call is queued.
        QMetaObject::invokeMethod(self.data(), [self, result] {
            if (!self) return;
            self->thread_->wait();
            delete self->thread_;
            self->thread_ = nullptr;
            self->last_ = result;
            if (!result->importReports.isEmpty()) emit self->surfacesImported(result->importReports);
            // A newer request supersedes this result: only the latest is shown.
            if (!self->pending_) emit self->ready(result);
            self->startNext();
        }, Qt::QueuedConnection);
    });
    thread_->start();
}

}  // namespace keelson::gui
