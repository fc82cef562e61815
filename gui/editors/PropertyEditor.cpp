#include "gui/editors/PropertyEditor.h"

#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QScrollBar>
#include <QStyledItemDelegate>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "gui/document/CaseDocument.h"
#include "gui/document/JsonPointerEdit.h"
#include "gui/document/SchemaProperty.h"
#include "gui/document/ValueText.h"
#include "io/case/JsonText.h"

namespace keelson::gui {

using nlohmann::json;

namespace {

constexpr int PointerRole = Qt::UserRole;
constexpr int EditableRole = Qt::UserRole + 1;
constexpr int ArrayRole = Qt::UserRole + 2;       // the row is an array (entries can be added)
constexpr int EntryRole = Qt::UserRole + 3;       // the row is an array entry (index)
constexpr int MaxDepth = 8;
constexpr int LargeArray = 8;  // arrays longer than this start closed

std::string pointerOf(const QTreeWidgetItem* item)
{
    return item->data(0, PointerRole).toString().toStdString();
}

bool isFlat(const json& value)
{
    if (!value.is_array()) return !value.is_object();
    return std::none_of(value.begin(), value.end(), [](const json& v) { return v.is_structured(); });
}

bool isLeaf(const PropertySchema& schema, const std::optional<json>& value)
{
    if (value) return isFlat(*value);
    if (schema.allows("object")) return false;
    if (schema.allows("array")) {
        return std::none_of(schema.itemTypes.begin(), schema.itemTypes.end(),
                            [](const std::string& t) { return t == "array" || t == "object"; });
    }
    return true;
}

QString qs(const std::string& s) { return QString::fromStdString(s); }

// Edits the value column in place; the text goes to PropertyEditor::commitText, never into
// the item (the tree is rebuilt from the document once the command is on the stack).
class ValueDelegate : public QStyledItemDelegate {
public:
    ValueDelegate(PropertyEditor& editor, CaseDocument& document)
        : QStyledItemDelegate(&editor), editor_(editor), document_(document) {}

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex& index) const override
    {
        const std::string pointer = index.siblingAtColumn(0).data(PointerRole).toString().toStdString();
        const PropertySchema schema = describeProperty(document_.caseJson(), pointer);
        if (!schema.choices.empty() || (schema.types.size() == 1 && schema.types[0] == "boolean")) {
            auto* box = new QComboBox(parent);
            if (!schema.choices.empty()) {
                for (const json& c : schema.choices) box->addItem(qs(formatValue(c)));
            } else {
                box->addItems({"true", "false"});
            }
            return box;
        }
        return new QLineEdit(parent);
    }

    void setEditorData(QWidget* widget, const QModelIndex& index) const override
    {
        const QString text = index.data(Qt::EditRole).toString();
        if (auto* box = qobject_cast<QComboBox*>(widget)) {
            box->setCurrentText(text);
        } else if (auto* line = qobject_cast<QLineEdit*>(widget)) {
            line->setText(text);
            line->selectAll();
        }
    }

    void setModelData(QWidget* widget, QAbstractItemModel*, const QModelIndex& index) const override
    {
        const std::string pointer = index.siblingAtColumn(0).data(PointerRole).toString().toStdString();
        QString text;
        if (auto* box = qobject_cast<QComboBox*>(widget)) text = box->currentText();
        if (auto* line = qobject_cast<QLineEdit*>(widget)) text = line->text();
        if (text == index.data(Qt::EditRole).toString() && index.data(Qt::ForegroundRole).isNull()) {
            return;  // unchanged present value
        }
        editor_.commitText(pointer, text);
    }

private:
    PropertyEditor& editor_;
    CaseDocument& document_;
};

// Only the value column is editable.
class ReadOnlyDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    QWidget* createEditor(QWidget*, const QStyleOptionViewItem&, const QModelIndex&) const override
    {
        return nullptr;
    }
};

}  // namespace

PropertyEditor::PropertyEditor(CaseDocument& document, QWidget* parent)
    : QWidget(parent), document_(document), title_(new QLabel(this)), description_(new QLabel(this)),
      tree_(new QTreeWidget(this)), message_(new QLabel(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    QFont bold = title_->font();
    bold.setBold(true);
    title_->setFont(bold);
    description_->setWordWrap(true);
    message_->setWordWrap(true);
    message_->setStyleSheet(QStringLiteral("color: #b00020;"));
    message_->hide();
    tree_->setColumnCount(3);
    tree_->setHeaderLabels({tr("Property"), tr("Value"), tr("Unit")});
    tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    tree_->header()->setSectionResizeMode(1, QHeaderView::Stretch);
    tree_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    tree_->header()->setStretchLastSection(false);
    tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked);
    tree_->setItemDelegateForColumn(0, new ReadOnlyDelegate(tree_));
    tree_->setItemDelegateForColumn(1, new ValueDelegate(*this, document_));
    tree_->setItemDelegateForColumn(2, new ReadOnlyDelegate(tree_));
    tree_->setContextMenuPolicy(Qt::CustomContextMenu);
    tree_->setAlternatingRowColors(true);
    layout->addWidget(title_);
    layout->addWidget(description_);
    layout->addWidget(tree_, 1);
    layout->addWidget(message_);

    connect(tree_, &QTreeWidget::customContextMenuRequested, this, &PropertyEditor::showContextMenu);
    connect(tree_, &QTreeWidget::itemExpanded, this,
            [this](QTreeWidgetItem* item) { expanded_[pointerOf(item)] = true; });
    connect(tree_, &QTreeWidget::itemCollapsed, this,
            [this](QTreeWidgetItem* item) { expanded_[pointerOf(item)] = false; });
    connect(&document_, &CaseDocument::changed, this, &PropertyEditor::onDocumentChanged);
    connect(&document_, &CaseDocument::documentReset, this, [this] {
        expanded_.clear();
        QTimer::singleShot(0, this, &PropertyEditor::rebuild);
    });
}

void PropertyEditor::showPointer(const std::string& pointer, const QString& title)
{
    pointer_ = pointer;
    title_->setText(title);
    message_->hide();
    rebuild();
}

QString PropertyEditor::refusal() const { return message_->isHidden() ? QString() : message_->text(); }

void PropertyEditor::onDocumentChanged(const QString&)
{
    // Later, not now: the change may come from inside the tree's own editor commit.
    QTimer::singleShot(0, this, &PropertyEditor::rebuild);
}

void PropertyEditor::rebuild()
{
    const int scroll = tree_->verticalScrollBar()->value();
    tree_->clear();
    const PropertySchema schema = describeProperty(document_.caseJson(), pointer_);
    description_->setText(qs(schema.description));
    description_->setVisible(!schema.description.empty());
    const std::optional<json> value = valueAt(document_.caseJson(), pointer_);
    if (!isLeaf(schema, value)) {
        addObjectRows(tree_->invisibleRootItem(), pointer_, 0);
    } else {
        const std::string name = pointer_.empty() ? "" : splitLastToken(pointer_).second;
        addRow(tree_->invisibleRootItem(), pointer_, qs(name), 0);
    }
    tree_->verticalScrollBar()->setValue(scroll);
}

void PropertyEditor::addObjectRows(QTreeWidgetItem* parent, const std::string& pointer, int depth)
{
    const json& doc = document_.caseJson();
    const PropertySchema schema = describeProperty(doc, pointer);
    const std::optional<json> value = valueAt(doc, pointer);
    if (value && value->is_array()) {
        for (std::size_t i = 0; i < value->size(); ++i) {
            const json& entry = (*value)[i];
            QString name = QStringLiteral("%1").arg(i + 1);
            if (entry.is_object() && entry.contains("name") && entry["name"].is_string()) {
                name += QStringLiteral("  ") + qs(entry["name"].get<std::string>());
            }
            QTreeWidgetItem* row = addRow(parent, jsonPointerChild(pointer, i), name, depth);
            row->setData(0, EntryRole, static_cast<qulonglong>(i));
        }
        return;
    }
    std::vector<std::string> keys = schema.namedMembers ? std::vector<std::string>{} : schema.properties;
    if (value && value->is_object()) {
        for (auto it = value->begin(); it != value->end(); ++it) {
            if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
        }
    }
    for (const std::string& key : keys) {
        const std::string child = jsonPointerChild(pointer, key);
        if (!showsUnsetKeys_ && !valueAt(doc, child) && !schema.isRequired(key) &&
            !describeProperty(doc, child).defaultValue) {
            continue;
        }
        addRow(parent, child, qs(key), depth);
    }
}

QTreeWidgetItem* PropertyEditor::addRow(QTreeWidgetItem* parent, const std::string& pointer,
                                        const QString& name, int depth)
{
    const json& doc = document_.caseJson();
    const PropertySchema schema = describeProperty(doc, pointer);
    const std::optional<json> value = valueAt(doc, pointer);
    auto* item = new QTreeWidgetItem(parent);
    item->setText(0, name);
    item->setData(0, PointerRole, qs(pointer));
    item->setText(2, qs(schema.unit));
    QString tip = qs(schema.tooltip());
    if (!schema.known) tip = tr("Not a key of the case schema: keelson-batch will refuse the case");
    for (int c = 0; c < 3; ++c) item->setToolTip(c, tip);
    if (!schema.known) item->setForeground(0, QColor(176, 0, 32));

    const bool leaf = isLeaf(schema, value);
    item->setData(0, EditableRole, leaf);
    item->setData(0, ArrayRole, schema.allows("array") || (value && value->is_array()));
    if (leaf) {
        item->setFlags(item->flags() | Qt::ItemIsEditable);
        if (value) {
            item->setText(1, qs(formatValue(*value)));
        } else if (schema.defaultValue) {
            item->setText(1, qs(formatValue(*schema.defaultValue)));
            item->setForeground(1, QColor(128, 128, 128));
            item->setToolTip(1, tip + tr("\n(not in the file: the default applies)"));
        } else {
            item->setForeground(1, QColor(128, 128, 128));
        }
        return item;
    }
    if (value && value->is_array()) {
        item->setText(1, tr("%n entries", nullptr, static_cast<int>(value->size())));
    } else if (!value) {
        item->setText(1, schema.defaultValue ? tr("(defaults)") : tr("(not set)"));
        item->setForeground(1, QColor(128, 128, 128));
    }
    // Absent sections show one level of their keys, so a person sees what can be set.
    if (depth < MaxDepth && (value || depth == 0)) addObjectRows(item, pointer, depth + 1);
    const auto remembered = expanded_.find(pointer);
    const bool large = value && value->is_array() && value->size() > LargeArray;
    item->setExpanded(remembered != expanded_.end() ? remembered->second : (!large && value.has_value()));
    return item;
}

bool PropertyEditor::commitText(const std::string& pointer, const QString& text)
{
    const PropertySchema schema = describeProperty(document_.caseJson(), pointer);
    const ParsedValue parsed = parseValue(text.toStdString(), schema);
    if (!parsed.value) {
        showOutcome(false, readablePointer(pointer) + ": " + qs(parsed.reason));
        return false;
    }
    const EditOutcome outcome = document_.setValue(pointer, *parsed.value);
    showOutcome(outcome.accepted, outcome.reason);
    return outcome.accepted;
}

void PropertyEditor::showOutcome(bool accepted, const QString& reason)
{
    if (accepted) {
        message_->hide();
        return;
    }
    message_->setText(tr("Not changed: %1").arg(reason));
    message_->show();
    emit editRefused(reason);
}

void PropertyEditor::showContextMenu(const QPoint& position)
{
    QTreeWidgetItem* item = tree_->itemAt(position);
    if (item == nullptr) return;
    const std::string pointer = pointerOf(item);
    const json& doc = document_.caseJson();
    const std::optional<json> value = valueAt(doc, pointer);
    const PropertySchema schema = describeProperty(doc, pointer);
    QMenu menu(this);
    if (item->data(0, ArrayRole).toBool() && !item->data(0, EditableRole).toBool()) {
        menu.addAction(tr("Add entry"), this, [this, pointer, value] {
            const std::size_t index = value && value->is_array() ? value->size() : 0;
            json entry = value && value->is_array() && !value->empty()
                             ? value->back() : skeletonValue(document_.caseJson(), jsonPointerChild(pointer, index));
            EditOutcome outcome;
            if (value) {
                outcome = document_.insertEntry(pointer, index, std::move(entry));
            } else {
                outcome = document_.setValue(pointer, json::array({std::move(entry)}));
            }
            showOutcome(outcome.accepted, outcome.reason);
        });
    }
    if (item->data(0, EntryRole).isValid()) {
        const auto index = static_cast<std::size_t>(item->data(0, EntryRole).toULongLong());
        const std::string array = splitLastToken(pointer).first;
        menu.addAction(tr("Duplicate entry"), this, [this, array, index, value] {
            const EditOutcome outcome = document_.insertEntry(array, index + 1, value.value_or(json()));
            showOutcome(outcome.accepted, outcome.reason);
        });
        menu.addAction(tr("Remove entry"), this, [this, array, index] {
            const EditOutcome outcome = document_.removeEntry(array, index);
            showOutcome(outcome.accepted, outcome.reason);
        });
    }
    if (!value && !pointer.empty()) {
        const json initial = schema.defaultValue ? *schema.defaultValue : skeletonValue(doc, pointer);
        menu.addAction(schema.defaultValue ? tr("Set to the default") : tr("Add"), this, [this, pointer, initial] {
            const EditOutcome outcome = document_.setValue(pointer, initial);
            showOutcome(outcome.accepted, outcome.reason);
        });
    } else if (value && !pointer.empty() && !item->data(0, EntryRole).isValid()) {
        const auto [parent, key] = splitLastToken(pointer);
        const bool required = describeProperty(doc, parent).isRequired(key);
        if (!required) {
            menu.addAction(schema.defaultValue ? tr("Reset to the default") : tr("Remove"), this, [this, pointer] {
                const EditOutcome outcome = document_.removeValue(pointer);
                showOutcome(outcome.accepted, outcome.reason);
            });
        }
    }
    if (!menu.isEmpty()) menu.exec(tree_->viewport()->mapToGlobal(position));
}

}  // namespace keelson::gui
