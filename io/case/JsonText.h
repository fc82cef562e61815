#pragma once
// JSON text in and out for case files: strict parsing that reports where it failed, JSON
// pointers, and a pretty printer that keeps short arrays and objects on one line.

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json.hpp>

namespace keelson {

// RFC 6901: "~" is written "~0" and "/" is written "~1" inside a token.
std::string jsonPointerChild(const std::string& pointer, std::string_view key);
std::string jsonPointerChild(const std::string& pointer, std::size_t index);

struct JsonParseFailure {
    int line = 0;             // 1-based; 0 when the failure has no position (duplicate key)
    int column = 0;           // 1-based: the character, or the start of the token, out of place
    std::string jsonPointer;  // the object holding a duplicate key, else ""
    std::string reason;       // "unexpected '}'; expected string literal"
};

// Parses strict JSON (RFC 8259: no comments, no trailing commas). A key given twice in one
// object is a failure too: the standard leaves its meaning open, and in a hand-edited case
// it is nearly always a copy-and-paste slip.
std::variant<nlohmann::json, JsonParseFailure> parseJsonText(std::string_view text);

// Exact copies between the sorted (std::map) and the insertion-ordered flavours.
nlohmann::json toSortedJson(const nlohmann::ordered_json& value);
nlohmann::ordered_json toOrderedJson(const nlohmann::json& value);

// Two-space indentation. An array or object stays on one line when it nests at most two
// levels deep and the line fits in `maxColumns`; otherwise it opens one line per member.
// Numbers are written as nlohmann writes them, the shortest text that reads back to the
// same double, so text -> value -> text is exact. Ends with a newline.
std::string formatJson(const nlohmann::ordered_json& value, std::size_t maxColumns = 100);

}  // namespace keelson
