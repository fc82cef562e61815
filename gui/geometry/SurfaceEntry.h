#pragma once
// The /geometry/surfaces entry an import makes (issue 8, item 5): the name (a unique word
// of the schema), the file (relative to the case file's folder once the case is saved, so
// the case and its surfaces move together; absolute for an untitled case), the length unit
// and the axes the user chose. Appending it is one undoable edit of the case document.

#include <optional>
#include <string>

#include <QString>

#include <nlohmann/json_fwd.hpp>

#include "gui/document/CaseDocument.h"
#include "io/geometry/GeometryImportOptions.h"

namespace keelson::gui {

struct SurfaceImportChoice {
    QString file;  // as the user picked it (absolute)
    std::string name;
    LengthUnit unit = LengthUnit::Metre;
    Axis upAxis = Axis::PlusZ;
    Axis forwardAxis = Axis::PlusX;
};

// The file name without its extensions ("DTC-scaled.stl.gz" -> "DTC-scaled") made a word
// (other characters become '_', a leading digit gets a '_' before it) and unique among the
// case's surfaces ("hull", "hull_2", ...).
std::string defaultSurfaceName(const QString& file, const nlohmann::json& caseDocument);

// Why `name` cannot name a new surface of the case (not a word, or taken); empty if it can.
QString surfaceNameProblem(const std::string& name, const nlohmann::json& caseDocument);

// The path stored in the entry: relative to the folder of `caseFile` when it is not empty,
// else the absolute path.
std::string storedSurfacePath(const QString& file, const QString& caseFile);

// {name, file, lengthUnit, upAxis, forwardAxis}.
nlohmann::json surfaceEntry(const SurfaceImportChoice& choice, const QString& caseFile);

// Appends the entry to /geometry/surfaces (creating /geometry when the case has none) as one
// command on the document's undo stack; refused (with the reason) when the case would
// become invalid in a new way.
EditOutcome appendSurface(CaseDocument& document, const nlohmann::json& entry);

}  // namespace keelson::gui
