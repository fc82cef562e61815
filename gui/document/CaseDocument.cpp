#include "gui/document/CaseDocument.h"

#include <set>
#include <utility>

#include <QFileInfo>

#include "gui/document/CaseCommands.h"
#include "gui/document/JsonPointerEdit.h"
#include "io/case/CaseFile.h"

namespace keelson::gui {

using nlohmann::json;

QString readablePointer(const std::string& pointer)
{
    if (pointer.empty()) return QObject::tr("the case");
    try {
        const json::json_pointer p(pointer);
        QStringList parts;
        json::json_pointer walk = p;
        while (!walk.empty()) {
            parts.prepend(QString::fromStdString(walk.back()));
            walk = walk.parent_pointer();
        }
        return parts.join('.');
    } catch (const json::exception&) {
        return QString::fromStdString(pointer);
    }
}

CaseDocument::CaseDocument(QObject* parent) : QObject(parent)
{
    connect(&undoStack_, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit modifiedChanged(!clean); });
}

QString CaseDocument::templateCasePath()
{
    const QString resources =
        qEnvironmentVariable("KEELSON_RESOURCE_DIR", QStringLiteral(KEELSON_RESOURCE_DIR));
    return resources + QStringLiteral("/cases/damBreak/damBreak.json");
}

void CaseDocument::newCase()
{
    open(templateCasePath());
    filePath_.clear();
    emit filePathChanged(filePath_);
}

void CaseDocument::open(const QString& path)
{
    json document = readCase(path.toStdString());
    reset(std::move(document), QFileInfo(path).absoluteFilePath());
}

void CaseDocument::reset(json document, const QString& path)
{
    document_ = std::move(document);
    filePath_ = path;
    undoStack_.clear();
    undoStack_.setClean();
    emit filePathChanged(filePath_);
    emit documentReset();
    emit modifiedChanged(false);
}

void CaseDocument::saveAs(const QString& path)
{
    saveCase(document_, path.toStdString());
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (absolute != filePath_) {
        filePath_ = absolute;
        emit filePathChanged(filePath_);
    }
    undoStack_.setClean();
}

json CaseDocument::runnableCase() const
{
    json copy = document_;
    fillCaseDefaults(copy);
    return copy;
}

QString CaseDocument::caseName() const
{
    if (document_.is_object() && document_.contains("name") && document_["name"].is_string()) {
        return QString::fromStdString(document_["name"].get<std::string>());
    }
    if (hasFile()) return QFileInfo(filePath_).completeBaseName();
    return tr("untitled");
}

std::string CaseDocument::fileLabel() const
{
    if (hasFile()) return QFileInfo(filePath_).fileName().toStdString();
    return caseName().toStdString() + ".json";
}

std::vector<CaseProblem> CaseDocument::problems() const
{
    return validateCase(document_, fileLabel());
}

QString CaseDocument::newProblem(const json& candidate) const
{
    std::set<std::pair<std::string, std::string>> existing;
    for (const CaseProblem& p : problems()) existing.emplace(p.jsonPointer, p.reason);
    for (const CaseProblem& p : validateCase(candidate, fileLabel())) {
        if (existing.count({p.jsonPointer, p.reason}) == 0) {
            return readablePointer(p.jsonPointer) + ": " + QString::fromStdString(p.reason);
        }
    }
    return {};
}

EditOutcome CaseDocument::check(const std::string& pointer, const json* value,
                                const json& candidate) const
{
    if (guard_) {
        const QString refusal = guard_(pointer, value);
        if (!refusal.isEmpty()) return {false, refusal};
    }
    const QString problem = newProblem(candidate);
    if (!problem.isEmpty()) return {false, problem};
    return {true, {}};
}

EditOutcome CaseDocument::setValue(const std::string& pointer, json value)
{
    std::pair<std::string, json> anchored;
    try {
        anchored = anchorEdit(document_, pointer, value);
    } catch (const std::invalid_argument& e) {
        return {false, QString::fromStdString(e.what())};
    }
    const auto& [where, newValue] = anchored;
    std::optional<json> before = valueAt(document_, where);
    if (before && *before == newValue) return {true, {}};  // nothing to undo
    json candidate = document_;
    assignAt(candidate, where, newValue);
    EditOutcome outcome = check(pointer, &value, candidate);
    if (outcome) {
        undoStack_.push(new AssignValueCommand(*this, where, std::move(before), newValue));
    }
    return outcome;
}

EditOutcome CaseDocument::removeValue(const std::string& pointer)
{
    std::optional<json> before = valueAt(document_, pointer);
    if (!before) return {true, {}};
    json candidate = document_;
    try {
        assignAt(candidate, pointer, std::nullopt);
    } catch (const std::invalid_argument& e) {
        return {false, QString::fromStdString(e.what())};
    }
    EditOutcome outcome = check(pointer, nullptr, candidate);
    if (outcome) {
        undoStack_.push(new AssignValueCommand(*this, pointer, std::move(before), std::nullopt));
    }
    return outcome;
}

EditOutcome CaseDocument::insertEntry(const std::string& arrayPointer, std::size_t index,
                                      json value)
{
    json candidate = document_;
    try {
        insertArrayEntry(candidate, arrayPointer, index, value);
    } catch (const std::invalid_argument& e) {
        return {false, QString::fromStdString(e.what())};
    }
    EditOutcome outcome = check(arrayPointer, &value, candidate);
    if (outcome) {
        undoStack_.push(new InsertEntryCommand(*this, arrayPointer, index, std::move(value)));
    }
    return outcome;
}

EditOutcome CaseDocument::removeEntry(const std::string& arrayPointer, std::size_t index)
{
    json candidate = document_;
    json removed;
    try {
        removed = eraseArrayEntry(candidate, arrayPointer, index);
    } catch (const std::invalid_argument& e) {
        return {false, QString::fromStdString(e.what())};
    }
    EditOutcome outcome = check(arrayPointer, nullptr, candidate);
    if (outcome) {
        undoStack_.push(new RemoveEntryCommand(*this, arrayPointer, index, std::move(removed)));
    }
    return outcome;
}

void CaseDocument::applyAssign(const std::string& pointer, const std::optional<json>& value)
{
    assignAt(document_, pointer, value);
    emit changed(QString::fromStdString(pointer));
}

void CaseDocument::applyInsert(const std::string& arrayPointer, std::size_t index,
                               const json& value)
{
    insertArrayEntry(document_, arrayPointer, index, value);
    emit changed(QString::fromStdString(arrayPointer));
}

void CaseDocument::applyErase(const std::string& arrayPointer, std::size_t index)
{
    eraseArrayEntry(document_, arrayPointer, index);
    emit changed(QString::fromStdString(arrayPointer));
}

}  // namespace keelson::gui
