#include "gui/window/CaseTree.h"

#include <algorithm>

#include <QHeaderView>
#include <QScrollBar>
#include <QTimer>

#include "gui/document/CaseDocument.h"
#include "gui/document/JsonPointerEdit.h"
#include "gui/document/SchemaProperty.h"
#include "gui/editors/BoundaryConditionTypes.h"
#include "io/case/JsonText.h"

namespace keelson::gui {

using nlohmann::json;

namespace {

constexpr int SectionRole = Qt::UserRole;
constexpr int PointerRole = Qt::UserRole + 1;
constexpr int PatchRole = Qt::UserRole + 2;

QString nameOf(const json& entry, std::size_t index)
{
    if (entry.is_object() && entry.contains("name") && entry["name"].is_string()) {
        return QString::fromStdString(entry["name"].get<std::string>());
    }
    return QObject::tr("entry %1").arg(index + 1);
}

}  // namespace

CaseTree::CaseTree(CaseDocument& document, QWidget* parent) : QTreeWidget(parent), document_(document)
{
    setHeaderHidden(true);
    setColumnCount(1);
    setSelectionMode(QAbstractItemView::SingleSelection);
    connect(this, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (item != nullptr) emit selected(selection());
    });
    auto later = [this] { QTimer::singleShot(0, this, &CaseTree::rebuild); };
    connect(&document_, &CaseDocument::documentReset, this, later);
    connect(&document_, &CaseDocument::changed, this, [later](const QString& pointer) {
        // Only these change the tree's children; other edits leave it as it is.
        if (pointer.isEmpty() || pointer.startsWith("/geometry") || pointer.startsWith("/mesh") ||
            pointer.startsWith("/hydrostatics") || pointer.startsWith("/domain") ||
            pointer.startsWith("/boundaryConditions") || pointer.startsWith("/motion") ||
            pointer.startsWith("/propulsion")) {
            later();
        }
    });
    rebuild();
}

QSize CaseTree::sizeHint() const
{
    const int contents =
        sizeHintForColumn(0) + 2 * frameWidth() + verticalScrollBar()->sizeHint().width();
    return {std::clamp(contents, 160, 360), QTreeWidget::sizeHint().height()};
}

QTreeWidgetItem* CaseTree::addItem(QTreeWidgetItem* parent, const QString& title, CaseSection section,
                                   const std::string& pointer, const std::string& patch)
{
    auto* item = parent != nullptr ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
    item->setText(0, title);
    item->setData(0, SectionRole, static_cast<int>(section));
    item->setData(0, PointerRole, QString::fromStdString(pointer));
    item->setData(0, PatchRole, QString::fromStdString(patch));
    const json& doc = document_.caseJson();
    if (section == CaseSection::Properties && !pointer.empty()) {
        if (!valueAt(doc, pointer)) {
            item->setForeground(0, QColor(140, 140, 140));
            item->setToolTip(0, tr("Not in this case yet"));
        } else {
            item->setToolTip(0, QString::fromStdString(describeProperty(doc, pointer).description));
        }
    }
    return item;
}

void CaseTree::rebuild()
{
    const CaseTreeSelection before = currentItem() != nullptr ? selection() : CaseTreeSelection{};
    const QSignalBlocker block(this);
    clear();
    const json& doc = document_.caseJson();

    QTreeWidgetItem* geometry = addItem(nullptr, tr("Geometry"), CaseSection::Properties, "/geometry");
    if (const auto surfaces = valueAt(doc, "/geometry/surfaces"); surfaces && surfaces->is_array()) {
        for (std::size_t i = 0; i < surfaces->size(); ++i) {
            addItem(geometry, nameOf((*surfaces)[i], i), CaseSection::Properties,
                    jsonPointerChild("/geometry/surfaces", i));
        }
    }
    addItem(geometry, tr("Hydrostatics"), CaseSection::Properties, "/hydrostatics");
    QTreeWidgetItem* mesh = addItem(nullptr, tr("Domain & Mesh"), CaseSection::Properties, "/mesh");
    addItem(mesh, tr("Towing tank"), CaseSection::Properties, "/domain");
    if (const auto patches = valueAt(doc, "/mesh/patches"); patches && patches->is_array()) {
        addItem(mesh, tr("Patches"), CaseSection::Properties, "/mesh/patches");
    }
    QTreeWidgetItem* physics = addItem(nullptr, tr("Fluids & Physics"), CaseSection::Properties, "/fluids");
    addItem(physics, tr("Fluids"), CaseSection::Properties, "/fluids");
    addItem(physics, tr("Turbulence"), CaseSection::Properties, "/turbulence");
    addItem(physics, tr("Initial conditions"), CaseSection::Properties, "/initialConditions");
    addItem(physics, tr("Wave damping"), CaseSection::Properties, "/waveDamping");
    QTreeWidgetItem* conditions = addItem(nullptr, tr("Boundary Conditions"), CaseSection::BoundaryConditions,
                                          "/boundaryConditions");
    for (const CasePatch& patch : casePatches(doc)) {
        addItem(conditions, QString::fromStdString(patch.name), CaseSection::BoundaryConditions,
                jsonPointerChild("/boundaryConditions", patch.name), patch.name);
    }
    addItem(nullptr, tr("Motion"), CaseSection::Properties, "/motion");
    addItem(nullptr, tr("Propulsion"), CaseSection::Properties, "/propulsion");
    QTreeWidgetItem* solver = addItem(nullptr, tr("Solver"), CaseSection::Properties, "/solver");
    addItem(solver, tr("Output"), CaseSection::Properties, "/output");
    QTreeWidgetItem* monitors = addItem(nullptr, tr("Monitors"), CaseSection::Properties, "/monitors");
    addItem(monitors, tr("Figures"), CaseSection::Properties, "/figures");
    addItem(nullptr, tr("Results"), CaseSection::Results, "/output");
    expandAll();

    if (!before.patch.empty() && selectPatch(before.patch)) return;
    if (!before.title.isEmpty()) {
        for (QTreeWidgetItemIterator it(this); *it != nullptr; ++it) {
            if ((*it)->text(0) == before.title &&
                (*it)->data(0, PointerRole).toString().toStdString() == before.pointer) {
                setCurrentItem(*it);
                return;
            }
        }
    }
}

bool CaseTree::selectPointer(const std::string& pointer)
{
    for (QTreeWidgetItemIterator it(this); *it != nullptr; ++it) {
        if ((*it)->data(0, PointerRole).toString().toStdString() == pointer) {
            setCurrentItem(*it);
            return true;
        }
    }
    return false;
}

bool CaseTree::selectPatch(const std::string& patch)
{
    for (QTreeWidgetItemIterator it(this); *it != nullptr; ++it) {
        if ((*it)->data(0, PatchRole).toString().toStdString() == patch) {
            setCurrentItem(*it);
            return true;
        }
    }
    return false;
}

CaseTreeSelection CaseTree::selection() const
{
    CaseTreeSelection s;
    const QTreeWidgetItem* item = currentItem();
    if (item == nullptr) return s;
    s.section = static_cast<CaseSection>(item->data(0, SectionRole).toInt());
    s.pointer = item->data(0, PointerRole).toString().toStdString();
    s.patch = item->data(0, PatchRole).toString().toStdString();
    s.title = item->text(0);
    return s;
}

}  // namespace keelson::gui
