#include "gui/geometry/HydrostaticsPanel.h"

#include <stdexcept>

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "io/ship/HydrostaticsTable.h"

namespace keelson::gui {

namespace {

QString number(double value, int digits = 4)
{
    return QString::number(value, 'g', digits);
}

// "name: N triangles, closed" and what stands between the surface and hydrostatics.
QString surfaceState(const ShipSurfaceState& s, bool isHull, const ShipPreviewResult& r)
{
    const QString name = QString::fromStdString(s.name);
    if (!s.imported) return QObject::tr("<b>%1</b>: not imported: %2").arg(name, s.problem.toHtmlEscaped());
    const SurfaceCleanupReport& c = s.imported->report.cleanup;
    QString text = QObject::tr("<b>%1</b>%2: %3 triangles, ")
                       .arg(name, isHull ? QObject::tr(" (hull)") : QString())
                       .arg(s.imported->surface.nTriangles());
    if (c.closed) {
        text += QObject::tr("closed");
    } else if (c.halfModel) {
        text += QObject::tr("half model, open along the centre plane y = 0");
    } else {
        text += QObject::tr("<span style='color:#b00'>%n open edge(s)", nullptr, c.openEdges) +
                QObject::tr(", %n non-manifold edge(s)</span>", nullptr, c.nonManifoldEdges);
    }
    if (isHull && r.hull && r.hull->mirroredHalfModel()) text += QObject::tr("; mirrored for hydrostatics");
    if (isHull && !r.hull) {
        text += QObject::tr("<br><span style='color:#b00'>Hydrostatics need a closed hull: %1</span>")
                    .arg(r.hullProblem.toHtmlEscaped());
    }
    return text;
}

QString row(const QString& label, const QString& value)
{
    return QStringLiteral("<tr><td>%1</td><td align='right'>&nbsp;&nbsp;%2</td></tr>").arg(label, value);
}

}  // namespace

HydrostaticsPanel::HydrostaticsPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    state_ = new QLabel(this);
    state_->setWordWrap(true);
    state_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    dimensions_ = new QLabel(this);
    dimensions_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    domain_ = new QLabel(this);
    domain_->setWordWrap(true);
    domain_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* figures = new QHBoxLayout();
    figures->addWidget(dimensions_, 1, Qt::AlignTop);
    figures->addWidget(domain_, 1, Qt::AlignTop);
    table_ = new QTableWidget(this);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->setVisible(false);
    table_->setMinimumHeight(140);
    export_ = new QPushButton(tr("Export CSV..."), this);
    export_->setToolTip(tr("The hydrostatic curves as CSV, as keelson-batch hydrostatics writes them"));
    export_->setEnabled(false);
    connect(export_, &QPushButton::clicked, this, &HydrostaticsPanel::askAndExport);
    auto* title = new QLabel(tr("<b>Hydrostatic curves</b> (trim and heel of /hydrostatics)"), this);
    auto* tableBar = new QHBoxLayout();
    tableBar->addWidget(title, 1);
    tableBar->addWidget(export_);
    layout->addWidget(state_);
    layout->addLayout(figures);
    layout->addLayout(tableBar);
    layout->addWidget(table_, 1);
    showResult(nullptr);
}

void HydrostaticsPanel::showBusy(const QString& what)
{
    state_->setText(what);
}

void HydrostaticsPanel::showResult(const ShipPreviewResultPtr& result)
{
    result_ = result;
    dimensions_->clear();
    domain_->clear();
    table_->clear();
    table_->setRowCount(0);
    table_->setColumnCount(0);
    export_->setEnabled(false);
    if (!result || result->surfaces.empty()) {
        state_->setText(tr("No surfaces yet: <b>File \u2192 Import geometry...</b> (Ctrl+I), or drop a "
                           "hull file (STL, OBJ, ...) on the window."));
        return;
    }
    const ShipPreviewResult& r = *result;
    QStringList states;
    for (std::size_t i = 0; i < r.surfaces.size(); ++i) {
        states << surfaceState(r.surfaces[i], static_cast<int>(i) == r.hullIndex, r);
    }
    if (r.hullIndex < 0) states << tr("<span style='color:#b00'>%1</span>").arg(r.hullProblem.toHtmlEscaped());
    state_->setText(states.join(QStringLiteral("<br>")));

    // Principal dimensions: the closed hull's box, else the surface's as imported.
    const ShipSurfaceState* hullSurface =
        r.hullIndex >= 0 ? &r.surfaces[static_cast<std::size_t>(r.hullIndex)] : nullptr;
    if (hullSurface != nullptr && hullSurface->imported) {
        const BoundingBox box = r.hull ? r.hull->boundingBox() : hullSurface->imported->surface.boundingBox();
        const double keel = r.hull ? r.hull->keelHeight() : box.min.z();
        QString t = QStringLiteral("<table>");
        t += row(tr("<b>Principal dimensions</b>"), QString());
        t += row(tr("L_oa [m]"), number(box.span().x()));
        t += row(tr("B [m]"), number(box.span().y()));
        t += row(tr("depth D [m]"), number(box.max.z() - keel));
        if (r.atDraft) {
            const HydrostaticProperties& p = *r.atDraft;
            t += row(tr("<b>at T = %1 m</b>").arg(number(*r.draft)), QString());
            t += row(tr("L_wl [m]"), number(p.waterlineLength));
            t += row(tr("B_wl [m]"), number(p.waterlineBeam));
            t += row(tr("T_max [m]"), number(p.maximumDraft));
            t += row(tr("volume [m\u00b3]"), number(p.volume));
            t += row(tr("mass [kg]"), number(p.displacement));
            t += row(tr("A_wp [m\u00b2]"), number(p.waterplaneArea));
            t += row(tr("C_b [-]"), number(p.blockCoefficient, 3));
        } else if (r.hull && !r.draft) {
            t += row(tr("<i>set /hydrostatics/draft for the waterplane</i>"), QString());
        }
        t += QStringLiteral("</table>");
        if (!r.draftProblem.isEmpty()) {
            t += QStringLiteral("<span style='color:#b00'>%1</span>").arg(r.draftProblem.toHtmlEscaped());
        }
        dimensions_->setText(t);
    }

    if (r.domain) {
        const CaseDomain& d = *r.domain;
        const Vec3 size = d.domain.max - d.domain.min;
        QString t = QStringLiteral("<table>");
        t += row(tr("<b>Towing tank</b>"), QString());
        t += row(tr("U [m/s]"), number(d.speed.velocity));
        t += row(tr("Fr [-]"), number(d.speed.froude, 3));
        t += row(tr("Re [-]"), number(d.speed.reynolds, 3));
        t += row(tr("L_pp [m]"), number(d.domain.length));
        t += row(tr("box [m]"), tr("%1 \u00d7 %2 \u00d7 %3").arg(number(size.x()), number(size.y()), number(size.z())));
        // The 3D view draws the water over the box: over y >= 0 alone for a half domain.
        t += row(tr("domain"), d.settings.halfDomain
                                   ? tr("half (y \u2265 0, symmetry at the centre plane); the water is drawn over it")
                                   : tr("full (both sides of the hull)"));
        t += row(tr("\u03bb = 2\u03c0 Fr\u00b2 L [m]"), number(d.domain.wavelength));
        t += row(tr("refinement regions"), QString::number(d.domain.refinements.size()));
        t += QStringLiteral("</table>");
        domain_->setText(t);
    } else if (!r.domainProblem.isEmpty()) {
        domain_->setText(QStringLiteral("<span style='color:#b00'>%1</span>").arg(r.domainProblem.toHtmlEscaped()));
    } else if (r.hull) {
        domain_->setText(tr("<i>No towing tank yet: set /domain/speed</i>"));
    }
    fillTable(r);
}

void HydrostaticsPanel::fillTable(const ShipPreviewResult& r)
{
    if (r.curves.empty()) {
        if (!r.curvesProblem.isEmpty()) {
            state_->setText(state_->text() + QStringLiteral("<br><span style='color:#b00'>%1</span>")
                                                 .arg(r.curvesProblem.toHtmlEscaped()));
        }
        return;
    }
    std::vector<const HydrostaticsColumn*> columns;
    QStringList headers;
    for (const HydrostaticsColumn& c : hydrostaticsColumns()) {
        if (c.needsKg && !r.withKg) continue;
        columns.push_back(&c);
        headers << QString::fromUtf8(c.header);
    }
    table_->setColumnCount(static_cast<int>(columns.size()));
    table_->setRowCount(static_cast<int>(r.curves.size()));
    table_->setHorizontalHeaderLabels(headers);
    const Scalar scale = r.scale();
    for (int i = 0; i < table_->rowCount(); ++i) {
        for (int j = 0; j < table_->columnCount(); ++j) {
            const double value = tableValue(columns[static_cast<std::size_t>(j)]->value(
                                                r.curves[static_cast<std::size_t>(i)]), scale);
            auto* item = new QTableWidgetItem(QString::number(value, 'g', 6));
            item->setData(Qt::UserRole, value);  // the full value, for copying and tests
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(i, j, item);
        }
    }
    table_->resizeColumnsToContents();
    export_->setEnabled(true);
}

void HydrostaticsPanel::exportCsv(const QString& file) const
{
    if (!result_ || result_->curves.empty()) {
        throw std::runtime_error(file.toStdString() + ": there is no hydrostatic table to export");
    }
    writeHydrostaticsCsv(file.toStdString(), result_->curves, result_->withKg, result_->scale());
}

void HydrostaticsPanel::askAndExport()
{
    const QString file = QFileDialog::getSaveFileName(this, tr("Export hydrostatic curves"),
                                                      QStringLiteral("hydrostatics.csv"), tr("CSV (*.csv)"));
    if (file.isEmpty()) return;
    try {
        exportCsv(file);
        emit message(tr("Hydrostatic curves written to %1").arg(file));
    } catch (const std::exception& e) {
        emit message(tr("Export failed: %1").arg(QString::fromStdString(e.what())));
    }
}

QString HydrostaticsPanel::stateText() const { return state_->text(); }
QString HydrostaticsPanel::dimensionsText() const { return dimensions_->text(); }
QString HydrostaticsPanel::domainText() const { return domain_->text(); }

}  // namespace keelson::gui
