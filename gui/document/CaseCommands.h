#pragma once
// The undo commands of the case document: each is one small, exactly reversible edit of
// the JSON (JsonPointerEdit.h). They change the document only through CaseDocument's
// apply* functions, which signal the change.

#include <cstddef>
#include <optional>
#include <string>

#include <QUndoCommand>

#include <nlohmann/json.hpp>

namespace keelson::gui {

class CaseDocument;

// What every case command shares: the place in the document it changes (the array for
// entry commands), so that a running case can refuse to undo an edit it cannot take.
class CaseCommand : public QUndoCommand {
public:
    explicit CaseCommand(CaseDocument& document, std::string pointer)
        : document_(document), pointer_(std::move(pointer)) {}
    const std::string& pointer() const { return pointer_; }

protected:
    CaseDocument& document_;
    std::string pointer_;
};

// Sets the value at a pointer, or removes the object member (nullopt); undo puts back
// what was there, absence included.
class AssignValueCommand : public CaseCommand {
public:
    AssignValueCommand(CaseDocument& document, std::string pointer,
                       std::optional<nlohmann::json> before, std::optional<nlohmann::json> after);
    void undo() override;
    void redo() override;

private:
    std::optional<nlohmann::json> before_;
    std::optional<nlohmann::json> after_;
};

// Inserts an array entry before `index`; undo removes it.
class InsertEntryCommand : public CaseCommand {
public:
    InsertEntryCommand(CaseDocument& document, std::string arrayPointer, std::size_t index,
                       nlohmann::json value);
    void undo() override;
    void redo() override;

private:
    std::size_t index_;
    nlohmann::json value_;
};

// Removes array entry `index`; undo puts it back in its place.
class RemoveEntryCommand : public CaseCommand {
public:
    RemoveEntryCommand(CaseDocument& document, std::string arrayPointer, std::size_t index,
                       nlohmann::json removed);
    void undo() override;
    void redo() override;

private:
    std::size_t index_;
    nlohmann::json removed_;
};

}  // namespace keelson::gui
