#include "io/case/JsonText.h"

#include <algorithm>
#include <optional>
#include <set>
#include <vector>

namespace keelson {

std::string jsonPointerChild(const std::string& pointer, std::string_view key)
{
    std::string result = pointer + "/";
    for (const char c : key) {
        if (c == '~') {
            result += "~0";
        } else if (c == '/') {
            result += "~1";
        } else {
            result += c;
        }
    }
    return result;
}

std::string jsonPointerChild(const std::string& pointer, std::size_t index)
{
    return pointer + "/" + std::to_string(index);
}

namespace {

template <typename To, typename From>
To convertJson(const From& value)
{
    switch (value.type()) {
        case From::value_t::object: {
            To result = To::object();
            for (auto it = value.begin(); it != value.end(); ++it) {
                result[it.key()] = convertJson<To>(it.value());
            }
            return result;
        }
        case From::value_t::array: {
            To result = To::array();
            for (const auto& item : value) {
                result.push_back(convertJson<To>(item));
            }
            return result;
        }
        case From::value_t::string:
            return value.template get<std::string>();
        case From::value_t::boolean:
            return value.template get<bool>();
        case From::value_t::number_integer:
            return value.template get<std::int64_t>();
        case From::value_t::number_unsigned:
            return value.template get<std::uint64_t>();
        case From::value_t::number_float:
            return value.template get<double>();
        default:
            return nullptr;  // null; binary and discarded values do not come from text
    }
}

}  // namespace

nlohmann::json toSortedJson(const nlohmann::ordered_json& value)
{
    return convertJson<nlohmann::json>(value);
}

nlohmann::ordered_json toOrderedJson(const nlohmann::json& value)
{
    return convertJson<nlohmann::ordered_json>(value);
}

namespace {

// Tracks where the parser is, through nlohmann's parse callback, to name the object that
// holds a duplicate key.
class DuplicateKeyFinder {
public:
    bool onEvent(nlohmann::json::parse_event_t event, const nlohmann::json& parsed)
    {
        using Event = nlohmann::json::parse_event_t;
        switch (event) {
            case Event::object_start:
            case Event::array_start:
                frames_.push_back({event == Event::object_start, pointerOfNextValue(), {}, {}, 0});
                break;
            case Event::key: {
                Frame& frame = frames_.back();
                frame.key = parsed.get<std::string>();
                if (!frame.keys.insert(frame.key).second && !duplicate_) {
                    duplicate_ =
                        JsonParseFailure{0, 0, frame.pointer, "duplicate key '" + frame.key + "'"};
                }
                break;
            }
            case Event::object_end:
            case Event::array_end:
                frames_.pop_back();
                valueDone();
                break;
            case Event::value:
                valueDone();
                break;
        }
        return true;
    }

    const std::optional<JsonParseFailure>& duplicate() const { return duplicate_; }

private:
    struct Frame {
        bool isObject;
        std::string pointer;
        std::set<std::string> keys;
        std::string key;
        std::size_t index;
    };

    std::string pointerOfNextValue() const
    {
        if (frames_.empty()) {
            return "";
        }
        const Frame& parent = frames_.back();
        return parent.isObject ? jsonPointerChild(parent.pointer, parent.key)
                               : jsonPointerChild(parent.pointer, parent.index);
    }

    void valueDone()
    {
        if (!frames_.empty() && !frames_.back().isObject) {
            ++frames_.back().index;
        }
    }

    std::vector<Frame> frames_;
    std::optional<JsonParseFailure> duplicate_;
};

// nlohmann's text is "[json.exception.parse_error.101] parse error at line 3, column 1:
// syntax error while parsing object - unexpected '}'; expected string literal"; the part
// after " - " is the reason a user needs.
std::string reasonOf(const nlohmann::json::parse_error& error)
{
    const std::string what = error.what();
    const std::size_t syntax = what.find("syntax error");
    if (syntax != std::string::npos) {
        const std::size_t dash = what.find("- ", syntax);
        if (dash != std::string::npos) {
            return what.substr(dash + 2);
        }
    }
    const std::size_t colon = what.find(": ");
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

// The offset of the first character of the token that ends at `last`: the parser reads a
// whole token before it finds the token out of place, and a user looks for its start.
std::size_t tokenStart(std::string_view text, std::size_t last, const std::string& reason)
{
    if (last >= text.size()) {
        return last;
    }
    if (reason.rfind("unexpected string literal", 0) == 0 && text[last] == '"') {
        for (std::size_t i = last; i-- > 0;) {
            std::size_t backslashes = 0;
            while (backslashes < i && text[i - 1 - backslashes] == '\\') {
                ++backslashes;
            }
            if (text[i] == '"' && backslashes % 2 == 0) {
                return i;
            }
        }
    }
    const bool literal = reason.rfind("unexpected number literal", 0) == 0 ||
                         reason.rfind("unexpected 'true'", 0) == 0 ||
                         reason.rfind("unexpected 'false'", 0) == 0 ||
                         reason.rfind("unexpected 'null'", 0) == 0;
    if (literal) {
        std::size_t start = last;
        while (start > 0 && std::string_view("0123456789+-.eEtruefalsn").find(text[start - 1]) !=
                                std::string_view::npos) {
            --start;
        }
        return start;
    }
    return last;
}

// error.byte counts the characters read, the offending one included.
void locate(std::string_view text, std::size_t byte, const std::string& reason, int& line,
            int& column)
{
    const std::size_t last = std::min(byte == 0 ? 0 : byte - 1, text.size());
    const std::size_t offset = tokenStart(text, last, reason);
    line = 1 + static_cast<int>(
                   std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
    const std::size_t lastNewline =
        offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
    const std::size_t lineStart = lastNewline == std::string_view::npos ? 0 : lastNewline + 1;
    column = static_cast<int>(offset - lineStart) + 1;
}

}  // namespace

std::variant<nlohmann::json, JsonParseFailure> parseJsonText(std::string_view text)
{
    DuplicateKeyFinder finder;
    try {
        nlohmann::json document = nlohmann::json::parse(
            text.begin(), text.end(),
            [&finder](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
                return finder.onEvent(event, parsed);
            });
        if (finder.duplicate()) {
            return *finder.duplicate();
        }
        return document;
    } catch (const nlohmann::json::parse_error& error) {
        JsonParseFailure failure;
        failure.reason = reasonOf(error);
        locate(text, error.byte, failure.reason, failure.line, failure.column);
        return failure;
    }
}

namespace {

// Nesting depth: 0 for a scalar or an empty container, 1 for a container of scalars.
int depthOf(const nlohmann::ordered_json& value)
{
    if (!value.is_structured() || value.empty()) {
        return 0;
    }
    int deepest = 0;
    for (const auto& member : value) {
        deepest = std::max(deepest, depthOf(member));
    }
    return deepest + 1;
}

std::string scalarText(const nlohmann::ordered_json& value)
{
    return value.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::strict);
}

std::string oneLine(const nlohmann::ordered_json& value)
{
    if (!value.is_structured()) {
        return scalarText(value);
    }
    const bool isObject = value.is_object();
    std::string text(1, isObject ? '{' : '[');
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
        text += first ? "" : ", ";
        first = false;
        if (isObject) {
            text += scalarText(nlohmann::ordered_json(it.key())) + ": ";
        }
        text += oneLine(*it);
    }
    return text + (isObject ? '}' : ']');
}

void write(const nlohmann::ordered_json& value, std::size_t indent, std::size_t prefixLength,
           std::size_t maxColumns, std::string& out)
{
    if (!value.is_structured() || value.empty()) {
        out += value.is_structured() ? (value.is_object() ? "{}" : "[]") : scalarText(value);
        return;
    }
    // The trailing comma a member may need counts towards the width.
    const std::string inline_ = oneLine(value);
    if (depthOf(value) <= 2 && indent + prefixLength + inline_.size() + 1 <= maxColumns) {
        out += inline_;
        return;
    }
    const bool isObject = value.is_object();
    const std::string memberIndent(indent + 2, ' ');
    out += isObject ? "{\n" : "[\n";
    std::size_t remaining = value.size();
    for (auto it = value.begin(); it != value.end(); ++it) {
        out += memberIndent;
        std::size_t memberPrefix = 0;
        if (isObject) {
            const std::string key = scalarText(nlohmann::ordered_json(it.key())) + ": ";
            out += key;
            memberPrefix = key.size();
        }
        write(*it, indent + 2, memberPrefix, maxColumns, out);
        out += --remaining > 0 ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + (isObject ? '}' : ']');
}

}  // namespace

std::string formatJson(const nlohmann::ordered_json& value, std::size_t maxColumns)
{
    std::string out;
    write(value, 0, 0, maxColumns, out);
    out += '\n';
    return out;
}

}  // namespace keelson
