#include "gui/document/JsonPointerEdit.h"

#include <stdexcept>

namespace keelson::gui {

using nlohmann::json;

namespace {

json::json_pointer parsePointer(const std::string& pointer)
{
    try {
        return json::json_pointer(pointer);
    } catch (const json::exception& e) {
        throw std::invalid_argument("'" + pointer + "' is not a JSON pointer: " + e.what());
    }
}

// An array index token as RFC 6901 writes it: digits without leading zeros.
std::optional<std::size_t> arrayIndex(const std::string& token)
{
    if (token.empty() || (token.size() > 1 && token[0] == '0')) return std::nullopt;
    for (char c : token) {
        if (c < '0' || c > '9') return std::nullopt;
    }
    return static_cast<std::size_t>(std::stoull(token));
}

json& arrayAt(json& document, const std::string& arrayPointer)
{
    const json::json_pointer p = parsePointer(arrayPointer);
    if (!document.contains(p) || !document.at(p).is_array()) {
        throw std::invalid_argument("'" + arrayPointer + "' names no array in the case");
    }
    return document.at(p);
}

}  // namespace

std::pair<std::string, std::string> splitLastToken(const std::string& pointer)
{
    const json::json_pointer p = parsePointer(pointer);
    if (p.empty()) throw std::invalid_argument("the whole document has no parent");
    return {p.parent_pointer().to_string(), p.back()};
}

std::optional<json> valueAt(const json& document, const std::string& pointer)
{
    const json::json_pointer p = parsePointer(pointer);
    try {
        if (!document.contains(p)) return std::nullopt;
        return document.at(p);
    } catch (const json::exception&) {
        return std::nullopt;  // a token that is no valid index into an array on the way
    }
}

std::pair<std::string, json> anchorEdit(const json& document, const std::string& pointer,
                                        json value)
{
    json::json_pointer p = parsePointer(pointer);
    while (!p.empty()) {
        const json::json_pointer parent = p.parent_pointer();
        const std::optional<json> parentValue = valueAt(document, parent.to_string());
        if (parentValue) {
            if (parentValue->is_array()) {
                const auto index = arrayIndex(p.back());
                if (!index || *index >= parentValue->size()) {
                    throw std::invalid_argument("'" + p.to_string() +
                                                "' is outside the array it points into");
                }
            } else if (!parentValue->is_object()) {
                throw std::invalid_argument("'" + parent.to_string() +
                                            "' holds a value, not an object or array");
            }
            return {p.to_string(), std::move(value)};
        }
        value = json{{p.back(), std::move(value)}};
        p = parent;
    }
    return {"", std::move(value)};
}

void assignAt(json& document, const std::string& pointer, const std::optional<json>& value)
{
    if (pointer.empty()) {
        if (!value) throw std::invalid_argument("the whole document cannot be removed");
        document = *value;
        return;
    }
    const auto [parentPointer, key] = splitLastToken(pointer);
    const json::json_pointer parentPtr = parsePointer(parentPointer);
    if (!document.contains(parentPtr)) {
        throw std::invalid_argument("'" + parentPointer + "' does not exist in the case");
    }
    json& parent = document.at(parentPtr);
    if (parent.is_object()) {
        if (value) {
            parent[key] = *value;
        } else {
            parent.erase(key);
        }
        return;
    }
    if (parent.is_array()) {
        const auto index = arrayIndex(key);
        if (!index || *index >= parent.size()) {
            throw std::invalid_argument("'" + pointer + "' is outside the array");
        }
        if (!value) {
            throw std::invalid_argument("'" + pointer + "': remove array entries with "
                                        "eraseArrayEntry, which shifts the others");
        }
        parent[*index] = *value;
        return;
    }
    throw std::invalid_argument("'" + parentPointer + "' is not an object or array");
}

void insertArrayEntry(json& document, const std::string& arrayPointer, std::size_t index,
                      json value)
{
    json& array = arrayAt(document, arrayPointer);
    if (index > array.size()) {
        throw std::invalid_argument("cannot insert at " + std::to_string(index) + " into '" +
                                    arrayPointer + "' of " + std::to_string(array.size()) +
                                    " entries");
    }
    array.insert(array.begin() + static_cast<std::ptrdiff_t>(index), std::move(value));
}

json eraseArrayEntry(json& document, const std::string& arrayPointer, std::size_t index)
{
    json& array = arrayAt(document, arrayPointer);
    if (index >= array.size()) {
        throw std::invalid_argument("'" + arrayPointer + "' has no entry " +
                                    std::to_string(index));
    }
    json removed = std::move(array[index]);
    array.erase(index);
    return removed;
}

}  // namespace keelson::gui
