#include "gui/document/ValueText.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace keelson::gui {

using nlohmann::json;

namespace {

std::string trimmed(const std::string& s)
{
    const std::size_t b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::optional<double> parseNumber(const std::string& text)
{
    const std::string t = trimmed(text);
    if (t.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<long long> parseInteger(const std::string& text)
{
    const std::string t = trimmed(text);
    if (t.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (end != t.c_str() + t.size() || errno == ERANGE) return std::nullopt;
    return v;
}

std::optional<json> parseScalar(const std::string& text, const std::vector<std::string>& types)
{
    auto allows = [&](const char* t) {
        return std::find(types.begin(), types.end(), t) != types.end();
    };
    if (allows("integer")) {
        if (auto i = parseInteger(text)) return json(*i);
    }
    if (allows("number")) {
        if (auto n = parseNumber(text)) {
            // Keep integral values integral, as a person typing "2" means (and JSON writes).
            if (std::floor(*n) == *n && std::abs(*n) < 1e15 && text.find_first_of(".eE") == std::string::npos) {
                return json(static_cast<long long>(*n));
            }
            return json(*n);
        }
    }
    if (allows("boolean")) {
        const std::string t = trimmed(text);
        if (t == "true" || t == "yes" || t == "on") return json(true);
        if (t == "false" || t == "no" || t == "off") return json(false);
    }
    if (allows("string")) return json(trimmed(text));
    return std::nullopt;
}

std::string typeWords(const std::vector<std::string>& types)
{
    std::string words;
    for (const std::string& t : types) {
        const std::string w = t == "integer" ? "a whole number" : t == "number" ? "a number"
                              : t == "boolean" ? "true or false" : t == "string" ? "text"
                              : t == "array" ? "a list" : t == "object" ? "an object" : t;
        words += (words.empty() ? "" : " or ") + w;
    }
    return words.empty() ? "a value" : words;
}

}  // namespace

std::string formatValue(const json& value)
{
    if (value.is_string()) return value.get<std::string>();
    if (value.is_array()) {
        bool flat = true;
        for (const json& v : value) flat = flat && !v.is_structured();
        if (flat) {
            std::string text;
            for (const json& v : value) text += (text.empty() ? "" : ", ") + formatValue(v);
            return text;
        }
    }
    return value.dump();
}

ParsedValue parseValue(const std::string& text, const PropertySchema& schema)
{
    const std::string t = trimmed(text);
    for (const json& choice : schema.choices) {
        if ((choice.is_string() && choice.get<std::string>() == t) || (!choice.is_string() && choice.dump() == t)) {
            return {choice, {}};
        }
    }
    if (!schema.choices.empty()) {
        std::string words;
        for (const json& c : schema.choices) words += (words.empty() ? "" : ", ") + formatValue(c);
        return {std::nullopt, "'" + t + "' is not one of " + words};
    }
    if (schema.allows("array") && !schema.allows("string")) {
        if (!t.empty() && t.front() == '[') {
            try {
                json parsed = json::parse(t);
                if (parsed.is_array()) return {parsed, {}};
            } catch (const json::exception&) {
            }
            return {std::nullopt, "'" + t + "' is not a JSON list"};
        }
        // "0, -9.81, 0" or "0 -9.81 0": items separated by commas or spaces.
        std::string separated = t;
        for (char& c : separated) c = c == ',' ? ' ' : c;
        std::istringstream items(separated);
        json array = json::array();
        const std::vector<std::string> itemTypes =
            schema.itemTypes.empty() ? std::vector<std::string>{"number", "string"} : schema.itemTypes;
        for (std::string item; items >> item;) {
            auto v = parseScalar(item, itemTypes);
            if (!v) return {std::nullopt, "'" + item + "' is not " + typeWords(itemTypes)};
            array.push_back(*v);
        }
        return {array, {}};
    }
    if (schema.allows("object")) {
        try {
            json parsed = json::parse(t);
            if (parsed.is_object()) return {parsed, {}};
        } catch (const json::exception&) {
        }
        return {std::nullopt, "'" + t + "' is not a JSON object"};
    }
    const std::vector<std::string> types =
        schema.types.empty() ? std::vector<std::string>{"number", "boolean", "string"} : schema.types;
    if (auto v = parseScalar(t, types)) return {*v, {}};
    return {std::nullopt, "'" + t + "' is not " + typeWords(types)};
}

}  // namespace keelson::gui
