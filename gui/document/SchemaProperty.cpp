#include "gui/document/SchemaProperty.h"

#include <algorithm>
#include <regex>
#include <sstream>

#include "gui/document/JsonPointerEdit.h"
#include "io/case/CaseSchema.h"
#include "io/case/JsonText.h"

namespace keelson::gui {

using nlohmann::json;
using nlohmann::ordered_json;
using Nodes = std::vector<const ordered_json*>;

namespace {

// The schema nodes that apply to `value` at one place: the node, what its $ref names, the
// branches of allOf, the then/else of if, and the oneOf/anyOf branches the value takes.
void collect(const ordered_json& node, const json* value, Nodes& out)
{
    const SchemaChecker& checker = caseSchemaChecker();
    if (std::find(out.begin(), out.end(), &node) != out.end()) return;
    out.push_back(&node);
    if (!node.is_object()) return;
    if (node.contains("$ref")) collect(checker.resolve(node), value, out);
    if (node.contains("allOf")) {
        for (const ordered_json& branch : node["allOf"]) collect(branch, value, out);
    }
    if (node.contains("if") && value != nullptr) {
        const bool taken = checker.matches(*value, node["if"]);
        const char* next = taken ? "then" : "else";
        if (node.contains(next)) collect(node[next], value, out);
    }
    for (const char* key : {"oneOf", "anyOf"}) {
        if (!node.contains(key) || value == nullptr) continue;
        const ordered_json* chosen = nullptr;
        for (const ordered_json& branch : node[key]) {
            if (checker.matches(*value, branch)) {
                chosen = &branch;
                break;
            }
        }
        // An invalid value still takes the branch its discriminator names ("type": "blocks").
        for (const ordered_json& branch : node[key]) {
            if (chosen != nullptr || !value->is_object()) break;
            const ordered_json& resolved = checker.resolve(branch);
            if (!resolved.contains("properties")) continue;
            for (const auto& [name, property] : resolved["properties"].items()) {
                if (property.contains("const") && value->contains(name) &&
                    json(property["const"]) == (*value)[name]) {
                    chosen = &branch;
                }
            }
        }
        if (chosen != nullptr) collect(*chosen, value, out);
    }
}

Nodes childNodes(const Nodes& parents, const std::string& token, const json* childValue)
{
    Nodes out;
    for (const ordered_json* node : parents) {
        if (!node->is_object()) continue;
        bool named = false;
        if (node->contains("properties") && (*node)["properties"].contains(token)) {
            collect((*node)["properties"][token], childValue, out);
            named = true;
        }
        if (!named && node->contains("patternProperties")) {
            for (const auto& [pattern, schema] : (*node)["patternProperties"].items()) {
                if (std::regex_search(token, std::regex(pattern, std::regex::ECMAScript))) {
                    collect(schema, childValue, out);
                    named = true;
                }
            }
        }
        if (!named && node->contains("additionalProperties") &&
            (*node)["additionalProperties"].is_object()) {
            collect((*node)["additionalProperties"], childValue, out);
        }
        if (node->contains("items") && (*node)["items"].is_object()) {
            collect((*node)["items"], childValue, out);
        }
    }
    return out;
}

Nodes nodesAt(const json& document, const std::string& pointer)
{
    Nodes nodes;
    collect(caseSchema(), &document, nodes);
    const json::json_pointer full(pointer);
    std::vector<std::string> tokens;
    for (json::json_pointer walk = full; !walk.empty(); walk = walk.parent_pointer()) {
        tokens.insert(tokens.begin(), walk.back());
    }
    std::string here;
    for (const std::string& token : tokens) {
        here = jsonPointerChild(here, token);
        const std::optional<json> value = valueAt(document, here);
        nodes = childNodes(nodes, token, value ? &*value : nullptr);
        if (nodes.empty()) break;
    }
    return nodes;
}

std::vector<std::string> typesOf(const ordered_json& node)
{
    std::vector<std::string> types;
    if (!node.contains("type")) return types;
    if (node["type"].is_string()) {
        types.push_back(node["type"].get<std::string>());
    } else {
        for (const auto& t : node["type"]) types.push_back(t.get<std::string>());
    }
    return types;
}

std::string jsonTypeName(const json& value)
{
    if (value.is_boolean()) return "boolean";
    if (value.is_number_integer()) return "integer";
    if (value.is_number()) return "number";
    if (value.is_string()) return "string";
    if (value.is_array()) return "array";
    if (value.is_object()) return "object";
    return "null";
}

void addUnique(std::vector<std::string>& list, const std::string& item)
{
    if (std::find(list.begin(), list.end(), item) == list.end()) list.push_back(item);
}

PropertySchema describeNodes(const Nodes& nodes)
{
    PropertySchema p;
    p.known = !nodes.empty();
    for (const ordered_json* nodePtr : nodes) {
        const ordered_json& node = *nodePtr;
        if (!node.is_object()) continue;
        if (p.description.empty() && node.contains("description") && !node.contains("if")) {
            // A then-branch's description says why a key is required, not what it is.
            splitUnit(node["description"].get<std::string>(), p.description, p.unit);
        }
        for (const std::string& t : typesOf(node)) addUnique(p.types, t);
        if (node.contains("enum") && p.choices.empty()) {
            for (const auto& v : node["enum"]) p.choices.push_back(json(v));
        }
        if (node.contains("const") && p.choices.empty()) p.choices.push_back(json(node["const"]));
        if (!p.defaultValue && node.contains("default")) p.defaultValue = json(node["default"]);
        auto number = [&](const char* key, std::optional<double>& target, bool& exclusive,
                          bool isExclusive) {
            if (node.contains(key) && node[key].is_number()) {
                target = node[key].get<double>();
                exclusive = isExclusive;
            }
        };
        number("minimum", p.minimum, p.minimumExclusive, false);
        number("exclusiveMinimum", p.minimum, p.minimumExclusive, true);
        number("maximum", p.maximum, p.maximumExclusive, false);
        number("exclusiveMaximum", p.maximum, p.maximumExclusive, true);
        if (node.contains("minItems")) p.minItems = node["minItems"].get<std::size_t>();
        if (node.contains("maxItems")) p.maxItems = node["maxItems"].get<std::size_t>();
        if (node.contains("items") && node["items"].is_object()) {
            Nodes items;
            collect(node["items"], nullptr, items);
            for (const ordered_json* item : items) {
                for (const std::string& t : typesOf(*item)) addUnique(p.itemTypes, t);
                if (item->contains("enum")) addUnique(p.itemTypes, "string");
            }
        }
        if (node.contains("properties")) {
            for (const auto& [key, unused] : node["properties"].items()) addUnique(p.properties, key);
        }
        if (node.contains("required")) {
            for (const auto& key : node["required"]) addUnique(p.required, key.get<std::string>());
        }
        if ((node.contains("additionalProperties") && node["additionalProperties"].is_object()) ||
            node.contains("patternProperties")) {
            p.namedMembers = true;
        }
    }
    if (p.types.empty()) {
        for (const json& choice : p.choices) addUnique(p.types, jsonTypeName(choice));
    }
    if (p.types.empty() && !p.properties.empty()) p.types.push_back("object");
    return p;
}

std::string numberText(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

json skeletonOf(const Nodes& nodes)
{
    const PropertySchema p = describeNodes(nodes);
    if (p.defaultValue) return *p.defaultValue;
    if (!p.choices.empty()) return p.choices.front();
    if (p.allows("object")) {
        json object = json::object();
        for (const std::string& key : p.required) {
            object[key] = skeletonOf(childNodes(nodes, key, nullptr));
        }
        return object;
    }
    if (p.allows("array")) {
        json array = json::array();
        const Nodes items = childNodes(nodes, "0", nullptr);
        for (std::size_t i = 0; i < p.minItems.value_or(0); ++i) array.push_back(skeletonOf(items));
        return array;
    }
    if (p.allows("number") || p.allows("integer")) {
        // The smallest admissible round value, so a fresh entry passes its limits.
        double v = 0;
        if (p.minimum && (*p.minimum > 0 || (*p.minimum == 0 && p.minimumExclusive))) {
            v = p.minimumExclusive ? *p.minimum + 1 : *p.minimum;
        }
        if (p.allows("integer")) return static_cast<long>(v);
        return v;
    }
    if (p.allows("boolean")) return false;
    return "";
}

}  // namespace

bool PropertySchema::allows(const std::string& type) const
{
    if (std::find(types.begin(), types.end(), type) != types.end()) return true;
    return type == "number" && std::find(types.begin(), types.end(), "integer") != types.end();
}

bool PropertySchema::isRequired(const std::string& key) const
{
    return std::find(required.begin(), required.end(), key) != required.end();
}

std::string PropertySchema::rangeText() const
{
    std::string text;
    if (minimum) text += (minimumExclusive ? "> " : "\u2265 ") + numberText(*minimum);
    if (maximum) {
        text += (text.empty() ? "" : ", ") + std::string(maximumExclusive ? "< " : "\u2264 ") +
                numberText(*maximum);
    }
    return text;
}

std::string PropertySchema::tooltip() const
{
    std::string text = description;
    auto line = [&](const std::string& s) { text += (text.empty() ? "" : "\n") + s; };
    if (!unit.empty()) line("Unit: " + (unit == "-" ? std::string("dimensionless") : unit));
    if (const std::string range = rangeText(); !range.empty()) line("Range: " + range);
    if (!choices.empty()) {
        std::string words;
        for (const json& c : choices) words += (words.empty() ? "" : ", ") + (c.is_string() ? c.get<std::string>() : c.dump());
        line("One of: " + words);
    }
    if (defaultValue) line("Default: " + defaultValue->dump());
    return text;
}

void splitUnit(const std::string& description, std::string& text, std::string& unit)
{
    text = description;
    unit.clear();
    const std::size_t close = description.find_last_not_of(" \t");
    if (close == std::string::npos || description[close] != ']') return;
    const std::size_t open = description.rfind('[', close);
    if (open == std::string::npos) return;
    unit = description.substr(open + 1, close - open - 1);
    text = description.substr(0, open);
    text.erase(text.find_last_not_of(" \t") + 1);
}

PropertySchema describeProperty(const json& document, const std::string& pointer)
{
    return describeNodes(nodesAt(document, pointer));
}

json skeletonValue(const json& document, const std::string& pointer)
{
    return skeletonOf(nodesAt(document, pointer));
}

}  // namespace keelson::gui
