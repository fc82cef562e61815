#include "gui/document/CaseCommands.h"

#include "gui/document/CaseDocument.h"

namespace keelson::gui {

AssignValueCommand::AssignValueCommand(CaseDocument& document, std::string pointer,
                                       std::optional<nlohmann::json> before,
                                       std::optional<nlohmann::json> after)
    : CaseCommand(document, std::move(pointer)), before_(std::move(before)), after_(std::move(after))
{
    const QString where = readablePointer(pointer_);
    setText(after_ ? QObject::tr("Set %1").arg(where) : QObject::tr("Remove %1").arg(where));
}

void AssignValueCommand::undo() { document_.applyAssign(pointer_, before_); }
void AssignValueCommand::redo() { document_.applyAssign(pointer_, after_); }

InsertEntryCommand::InsertEntryCommand(CaseDocument& document, std::string arrayPointer,
                                       std::size_t index, nlohmann::json value)
    : CaseCommand(document, std::move(arrayPointer)), index_(index), value_(std::move(value))
{
    setText(QObject::tr("Add to %1").arg(readablePointer(pointer_)));
}

void InsertEntryCommand::undo() { document_.applyErase(pointer_, index_); }
void InsertEntryCommand::redo() { document_.applyInsert(pointer_, index_, value_); }

RemoveEntryCommand::RemoveEntryCommand(CaseDocument& document, std::string arrayPointer,
                                       std::size_t index, nlohmann::json removed)
    : CaseCommand(document, std::move(arrayPointer)), index_(index), removed_(std::move(removed))
{
    setText(QObject::tr("Remove %1 entry %2").arg(readablePointer(pointer_)).arg(index_ + 1));
}

void RemoveEntryCommand::undo() { document_.applyInsert(pointer_, index_, removed_); }
void RemoveEntryCommand::redo() { document_.applyErase(pointer_, index_); }

}  // namespace keelson::gui
