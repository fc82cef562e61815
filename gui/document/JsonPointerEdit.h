#pragma once
// Exact, reversible edits of a JSON document at an RFC 6901 pointer: the primitives the
// case document's undo commands are made of. Each edit returns what it needs to be undone,
// so that undo restores the document exactly (including keys that were absent).

#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace keelson::gui {

// The value at `pointer`, or nullopt when it (or a parent) is absent.
std::optional<nlohmann::json> valueAt(const nlohmann::json& document, const std::string& pointer);

// The longest prefix of `pointer` whose parent exists in `document` (an object member or
// an array element within range), with `value` wrapped in objects for the missing levels.
// Setting the result is then a single insertion that undo can take back exactly:
//   document {"solver": {}}, pointer /solver/alpha/cAlpha, value 0.5
//   -> {"/solver/alpha", {"cAlpha": 0.5}}
// Throws std::invalid_argument when a parent is not an object or array, or an array index
// is out of range.
std::pair<std::string, nlohmann::json> anchorEdit(const nlohmann::json& document,
                                                  const std::string& pointer,
                                                  nlohmann::json value);

// Puts `value` at `pointer` (its parent must exist), or removes the member when `value` is
// nullopt. Throws std::invalid_argument when the parent is missing or the pointer names
// an array element for removal (use eraseArrayEntry) or out of range.
void assignAt(nlohmann::json& document, const std::string& pointer,
              const std::optional<nlohmann::json>& value);

// Inserts `value` before element `index` (index == size appends) of the array at
// `arrayPointer`, and removes element `index`. Throw std::invalid_argument when the
// pointer names no array or the index is out of range.
void insertArrayEntry(nlohmann::json& document, const std::string& arrayPointer,
                      std::size_t index, nlohmann::json value);
nlohmann::json eraseArrayEntry(nlohmann::json& document, const std::string& arrayPointer,
                               std::size_t index);

// The parent pointer and last token of `pointer` ("/a/b" -> "/a", "b"). Throws
// std::invalid_argument for "" (the whole document has no parent).
std::pair<std::string, std::string> splitLastToken(const std::string& pointer);

}  // namespace keelson::gui
