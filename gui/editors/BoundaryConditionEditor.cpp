#include "gui/editors/BoundaryConditionEditor.h"

#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "gui/document/CaseDocument.h"
#include "gui/document/JsonPointerEdit.h"
#include "gui/editors/PropertyEditor.h"
#include "io/case/JsonText.h"

namespace keelson::gui {

using nlohmann::json;

namespace {

std::string conditionPointer(const std::string& patch, const std::string& field)
{
    return jsonPointerChild(jsonPointerChild("/boundaryConditions", patch), field);
}

QString patchLabel(const CasePatch& patch)
{
    const QString name = QString::fromStdString(patch.name);
    if (!patch.type) return name;
    return QStringLiteral("%1 (%2)").arg(name, QString::fromLatin1(toString(*patch.type)));
}

}  // namespace

BoundaryConditionEditor::BoundaryConditionEditor(CaseDocument& document, QWidget* parent)
    : QWidget(parent), document_(document), table_(new QTableWidget(this)),
      message_(new QLabel(this)), parameters_(new PropertyEditor(document, this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    parameters_->setShowsUnsetKeys(false);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    splitter->addWidget(table_);
    splitter->addWidget(parameters_);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 1);
    message_->setWordWrap(true);
    message_->setStyleSheet(QStringLiteral("color: #b00020;"));
    message_->hide();
    layout->addWidget(splitter, 1);
    layout->addWidget(message_);

    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int column) {
        if (rebuilding_ || row < 0 || column < 0 || row >= int(patches_.size()) || column >= int(fields_.size())) return;
        selectCondition(patches_[std::size_t(row)].name, fields_[std::size_t(column)]);
    });
    connect(parameters_, &PropertyEditor::editRefused, this, &BoundaryConditionEditor::editRefused);
    auto later = [this] { QTimer::singleShot(0, this, &BoundaryConditionEditor::rebuild); };
    connect(&document_, &CaseDocument::documentReset, this, later);
    connect(&document_, &CaseDocument::changed, this, [this, later](const QString& pointer) {
        if (pointer.startsWith("/boundaryConditions") || pointer.startsWith("/mesh") ||
            pointer.startsWith("/turbulence") || pointer.isEmpty()) {
            later();
        }
    });
    rebuild();
}

void BoundaryConditionEditor::setMeshPatches(std::vector<Patch> patches)
{
    meshPatches_ = std::move(patches);
    rebuild();
}

QStringList BoundaryConditionEditor::offeredTypes(const std::string& patch, const std::string& field) const
{
    std::optional<PatchType> type;
    for (const CasePatch& p : patches_) {
        if (p.name == patch) type = p.type;
    }
    QStringList list;
    for (const std::string& t : sensibleConditionTypes(document_.caseJson(), field, type)) {
        list << QString::fromStdString(t);
    }
    return list;
}

void BoundaryConditionEditor::rebuild()
{
    rebuilding_ = true;
    const json& doc = document_.caseJson();
    patches_ = casePatches(doc, meshPatches_);
    fields_ = conditionFields(doc);
    const int currentRow = table_->currentRow(), currentColumn = table_->currentColumn();
    table_->clear();
    table_->setRowCount(static_cast<int>(patches_.size()));
    table_->setColumnCount(static_cast<int>(fields_.size()));
    QStringList columns, rows;
    for (const std::string& f : fields_) columns << QString::fromStdString(f);
    for (const CasePatch& p : patches_) rows << patchLabel(p);
    table_->setHorizontalHeaderLabels(columns);
    table_->setVerticalHeaderLabels(rows);

    for (std::size_t r = 0; r < patches_.size(); ++r) {
        for (std::size_t c = 0; c < fields_.size(); ++c) {
            const std::string& patch = patches_[r].name;
            const std::string& field = fields_[c];
            const std::optional<json> condition = valueAt(doc, conditionPointer(patch, field));
            const std::string current = condition && condition->is_object() && condition->contains("type") &&
                                                (*condition)["type"].is_string()
                                            ? (*condition)["type"].get<std::string>() : std::string();
            auto* box = new QComboBox(table_);
            box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
            const QStringList offered = offeredTypes(patch, field);
            if (current.empty()) {
                box->addItem(tr("(none)"));
                box->setToolTip(tr("No condition for %1 on %2").arg(QString::fromStdString(field),
                                                                    QString::fromStdString(patch)));
            }
            box->addItems(offered);
            if (!current.empty() && !offered.contains(QString::fromStdString(current))) {
                // What the file says is shown even when it does not suit the patch.
                box->addItem(QString::fromStdString(current));
                box->setToolTip(tr("'%1' is unusual for %2 on a %3 patch")
                                    .arg(QString::fromStdString(current), QString::fromStdString(field),
                                         patches_[r].type ? toString(*patches_[r].type) : "?"));
            } else if (!current.empty()) {
                box->setToolTip(tr("Types that suit %1 here: %2").arg(QString::fromStdString(field), offered.join(", ")));
            }
            box->setCurrentText(current.empty() ? tr("(none)") : QString::fromStdString(current));
            connect(box, &QComboBox::textActivated, this, [this, patch, field](const QString& type) {
                if (!chooseType(patch, field, type.toStdString())) QTimer::singleShot(0, this, &BoundaryConditionEditor::rebuild);
            });
            table_->setCellWidget(static_cast<int>(r), static_cast<int>(c), box);
        }
    }
    rebuilding_ = false;
    if (currentRow >= 0 && currentRow < table_->rowCount() && currentColumn >= 0 &&
        currentColumn < table_->columnCount()) {
        table_->setCurrentCell(currentRow, currentColumn);
    } else if (table_->rowCount() > 0) {
        table_->setCurrentCell(0, 0);
    }
}

bool BoundaryConditionEditor::chooseType(const std::string& patch, const std::string& field,
                                         const std::string& type)
{
    if (type.empty() || type.front() == '(') return false;
    const std::string pointer = conditionPointer(patch, field);
    const std::optional<json> previous = valueAt(document_.caseJson(), pointer);
    if (previous && previous->is_object() && previous->value("type", "") == type) return true;
    const json condition = conditionOfType(document_.caseJson(), patch, field, type, previous.value_or(json::object()));
    const EditOutcome outcome = document_.setValue(pointer, condition);
    if (!outcome) {
        showRefusal(outcome.reason);
        return false;
    }
    message_->hide();
    selectCondition(patch, field);
    return true;
}

void BoundaryConditionEditor::selectCondition(const std::string& patch, const std::string& field)
{
    parameters_->showPointer(conditionPointer(patch, field),
                             tr("%1 on %2").arg(QString::fromStdString(field), QString::fromStdString(patch)));
}

void BoundaryConditionEditor::showRefusal(const QString& reason)
{
    message_->setText(tr("Not changed: %1").arg(reason));
    message_->show();
    emit editRefused(reason);
}

}  // namespace keelson::gui
