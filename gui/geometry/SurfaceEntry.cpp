#include "gui/geometry/SurfaceEntry.h"

#include <cctype>
#include <filesystem>
#include <set>

#include <QDir>
#include <QFileInfo>

#include <nlohmann/json.hpp>

#include "gui/document/JsonPointerEdit.h"

namespace keelson::gui {

using nlohmann::json;

namespace {

std::set<std::string> surfaceNames(const json& doc)
{
    std::set<std::string> names;
    const std::optional<json> surfaces = valueAt(doc, "/geometry/surfaces");
    if (!surfaces || !surfaces->is_array()) return names;
    for (const json& s : *surfaces) {
        if (s.is_object() && s.contains("name") && s["name"].is_string()) names.insert(s["name"].get<std::string>());
    }
    return names;
}

// The schema's word: ^[A-Za-z_][A-Za-z0-9_.-]*$.
bool isWord(const std::string& text)
{
    if (text.empty()) return false;
    const auto first = static_cast<unsigned char>(text.front());
    if (!std::isalpha(first) || first > 127) {
        if (text.front() != '_') return false;
    }
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (u > 127 || !(std::isalnum(u) || c == '_' || c == '.' || c == '-')) return false;
    }
    return true;
}

}  // namespace

std::string defaultSurfaceName(const QString& file, const json& caseDocument)
{
    // "hull.stl.gz" and "hull.stl" alike: every extension goes.
    std::string base = QFileInfo(file).fileName().section('.', 0, 0).toStdString();
    std::string word;
    for (const char c : base) {
        const auto u = static_cast<unsigned char>(c);
        word += (u < 128 && (std::isalnum(u) || c == '_' || c == '-')) ? c : '_';
    }
    if (word.empty()) word = "surface";
    if (std::isdigit(static_cast<unsigned char>(word.front())) || word.front() == '-') word = "_" + word;
    const std::set<std::string> taken = surfaceNames(caseDocument);
    if (taken.count(word) == 0) return word;
    for (int k = 2;; ++k) {
        const std::string candidate = word + "_" + std::to_string(k);
        if (taken.count(candidate) == 0) return candidate;
    }
}

QString surfaceNameProblem(const std::string& name, const json& caseDocument)
{
    if (!isWord(name)) {
        return QObject::tr("'%1' is not a name: it must start with a letter or '_' and hold only "
                           "letters, digits, '_', '.' and '-'")
            .arg(QString::fromStdString(name));
    }
    if (surfaceNames(caseDocument).count(name) != 0) {
        return QObject::tr("the case has a surface named '%1' already").arg(QString::fromStdString(name));
    }
    return {};
}

std::string storedSurfacePath(const QString& file, const QString& caseFile)
{
    const QString absolute = QFileInfo(file).absoluteFilePath();
    if (caseFile.isEmpty()) return QDir::cleanPath(absolute).toStdString();
    return QFileInfo(caseFile).absoluteDir().relativeFilePath(absolute).toStdString();
}

json surfaceEntry(const SurfaceImportChoice& choice, const QString& caseFile)
{
    return json{{"name", choice.name},
                {"file", storedSurfacePath(choice.file, caseFile)},
                {"lengthUnit", toString(choice.unit)},
                {"upAxis", toString(choice.upAxis)},
                {"forwardAxis", toString(choice.forwardAxis)}};
}

EditOutcome appendSurface(CaseDocument& document, const json& entry)
{
    const std::optional<json> surfaces = valueAt(document.caseJson(), "/geometry/surfaces");
    if (surfaces && surfaces->is_array()) {
        return document.insertEntry("/geometry/surfaces", surfaces->size(), entry);
    }
    // The first surface: /geometry (or its surfaces) made in the same single command.
    return document.setValue("/geometry/surfaces", json::array({entry}));
}

}  // namespace keelson::gui
