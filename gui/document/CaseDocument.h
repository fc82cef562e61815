#pragma once
// The case being edited in the workbench (STYLE.md, Tiled): the JSON document that
// keelson-batch runs, its file, and a QUndoStack of small commands (CaseCommands.h).
// Every edit goes through setValue / removeValue / insertEntry / removeEntry, which check
// the edited document with validateCase() before pushing the command: an edit that would
// make the case invalid in a new way is refused, and the reason (the validator's message,
// with its JSON pointer) is returned for the editor to show.
//
// The document is kept as it was written: loading does not fill in the schema's
// defaults (the editor shows them instead), so saving changes only what was edited.
// A run is given a copy with the defaults filled in (runnableCase()).
//
// An edit guard (setEditGuard) lets the run controller refuse, with a reason, edits that
// cannot apply to a running case.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <nlohmann/json.hpp>

#include "io/case/CaseProblem.h"

namespace keelson::gui {

struct EditOutcome {
    bool accepted = false;
    QString reason;  // why it was refused; empty when accepted
    explicit operator bool() const { return accepted; }
};

class CaseDocument : public QObject {
    Q_OBJECT
public:
    // Returns a refusal reason for an edit at the pointer, or an empty string.
    using EditGuard = std::function<QString(const std::string& pointer, const nlohmann::json* value)>;

    explicit CaseDocument(QObject* parent = nullptr);

    // The example case new documents start from (resources/cases/damBreak/damBreak.json).
    static QString templateCasePath();

    // A new, untitled case from the template. Clears the undo stack.
    void newCase();
    // Reads and parses `path` (throws CaseError when it cannot be read or parsed). A file
    // with problems opens anyway; problems() lists them. Clears the undo stack.
    void open(const QString& path);
    // Replaces the document (for tests and drops of text); clears the undo stack.
    void reset(nlohmann::json document, const QString& path);
    // saveCase() to `path` (throws CaseError); marks the document clean.
    void saveAs(const QString& path);
    void save() { saveAs(filePath_); }

    const nlohmann::json& caseJson() const { return document_; }
    // A copy with the schema's defaults filled in, as loadCase() gives it to a run.
    nlohmann::json runnableCase() const;
    QString filePath() const { return filePath_; }
    bool hasFile() const { return !filePath_.isEmpty(); }
    // The case's "name", else the file name, else "untitled".
    QString caseName() const;
    bool isModified() const { return !undoStack_.isClean(); }
    QUndoStack* undoStack() { return &undoStack_; }
    std::vector<CaseProblem> problems() const;

    // Each accepted edit is one command on the undo stack, named for the Edit menu
    // ("Set solver.maxCo").
    EditOutcome setValue(const std::string& pointer, nlohmann::json value);
    EditOutcome removeValue(const std::string& pointer);
    EditOutcome insertEntry(const std::string& arrayPointer, std::size_t index,
                            nlohmann::json value);
    EditOutcome removeEntry(const std::string& arrayPointer, std::size_t index);

    void setEditGuard(EditGuard guard) { guard_ = std::move(guard); }

    // For the commands (CaseCommands.h): change the document without checks and signal.
    void applyAssign(const std::string& pointer, const std::optional<nlohmann::json>& value);
    void applyInsert(const std::string& arrayPointer, std::size_t index, const nlohmann::json& value);
    void applyErase(const std::string& arrayPointer, std::size_t index);

signals:
    // After every edit, undo and redo; `pointer` is the part of the document that changed.
    void changed(const QString& pointer);
    // After newCase(), open() and reset(): everything may have changed.
    void documentReset();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

private:
    // Refusal reason when `candidate` has a problem that the current document lacks.
    QString newProblem(const nlohmann::json& candidate) const;
    EditOutcome check(const std::string& pointer, const nlohmann::json* value,
                      const nlohmann::json& candidate) const;
    std::string fileLabel() const;

    nlohmann::json document_;
    QString filePath_;
    QUndoStack undoStack_;
    EditGuard guard_;
};

// "/solver/maxCo" -> "solver.maxCo" (for command names and messages).
QString readablePointer(const std::string& pointer);

}  // namespace keelson::gui
