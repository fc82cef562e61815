#include "io/case/SchemaDefaults.h"

#include <regex>
#include <string>
#include <vector>

#include "io/case/JsonText.h"

namespace keelson {

namespace {

using Json = nlohmann::json;
using OJson = nlohmann::ordered_json;

const OJson* defaultOf(const OJson& propertySchema, const SchemaChecker& checker)
{
    if (!propertySchema.is_object()) {
        return nullptr;
    }
    if (propertySchema.contains("default")) {
        return &propertySchema["default"];
    }
    const OJson& resolved = checker.resolve(propertySchema);
    return resolved.is_object() && resolved.contains("default") ? &resolved["default"] : nullptr;
}

// The schema of `key` in an object schema node: a property, a pattern property, or the
// schema for additional properties; null when the key is not described there.
const OJson* memberSchema(const OJson& node, const std::string& key)
{
    if (node.contains("properties") && node["properties"].contains(key)) {
        return &node["properties"][key];
    }
    if (node.contains("patternProperties")) {
        const OJson& patterns = node["patternProperties"];
        for (auto it = patterns.begin(); it != patterns.end(); ++it) {
            if (std::regex_search(key, std::regex(it.key(), std::regex::ECMAScript))) {
                return &it.value();
            }
        }
    }
    if (node.contains("additionalProperties") && node["additionalProperties"].is_object()) {
        return &node["additionalProperties"];
    }
    return nullptr;
}

// The branches whose constraints apply to `value`: all of allOf, the taken side of
// if/then/else, and the first matching branch of oneOf and anyOf.
std::vector<const OJson*> applicableBranches(const Json& value, const OJson& node,
                                             const SchemaChecker& checker)
{
    std::vector<const OJson*> branches;
    if (node.contains("allOf")) {
        for (const auto& branch : node["allOf"]) {
            branches.push_back(&branch);
        }
    }
    for (const char* keyword : {"oneOf", "anyOf"}) {
        if (!node.contains(keyword)) {
            continue;
        }
        for (const auto& branch : node[keyword]) {
            if (checker.matches(value, branch)) {
                branches.push_back(&branch);
                break;
            }
        }
    }
    if (node.contains("if")) {
        const char* taken = checker.matches(value, node["if"]) ? "then" : "else";
        if (node.contains(taken)) {
            branches.push_back(&node[taken]);
        }
    }
    return branches;
}

// Every branch, for ordering: the order of keys does not depend on which branch matched.
void allBranches(const OJson& node, const SchemaChecker& checker, std::vector<const OJson*>& nodes)
{
    const OJson& resolved = checker.resolve(node);
    if (!resolved.is_object()) {
        return;
    }
    nodes.push_back(&resolved);
    for (const char* keyword : {"allOf", "oneOf", "anyOf"}) {
        if (resolved.contains(keyword)) {
            for (const auto& branch : resolved[keyword]) {
                allBranches(branch, checker, nodes);
            }
        }
    }
    for (const char* keyword : {"then", "else"}) {
        if (resolved.contains(keyword)) {
            allBranches(resolved[keyword], checker, nodes);
        }
    }
}

}  // namespace

void fillDefaults(Json& value, const OJson& schema, const SchemaChecker& checker)
{
    const OJson& node = checker.resolve(schema);
    if (!node.is_object()) {
        return;
    }
    if (value.is_object() && node.contains("properties")) {
        const OJson& properties = node["properties"];
        for (auto it = properties.begin(); it != properties.end(); ++it) {
            if (!value.contains(it.key())) {
                if (const OJson* fallback = defaultOf(it.value(), checker)) {
                    value[it.key()] = toSortedJson(*fallback);
                }
            }
        }
    }
    for (const OJson* branch : applicableBranches(value, node, checker)) {
        fillDefaults(value, *branch, checker);
    }
    if (value.is_object()) {
        for (auto it = value.begin(); it != value.end(); ++it) {
            if (const OJson* member = memberSchema(node, it.key())) {
                fillDefaults(it.value(), *member, checker);
            }
        }
    } else if (value.is_array() && node.contains("items")) {
        const OJson& itemSchema = node["items"];
        for (std::size_t i = 0; i < value.size(); ++i) {
            if (itemSchema.is_array()) {
                if (i < itemSchema.size()) {
                    fillDefaults(value[i], itemSchema[i], checker);
                }
            } else {
                fillDefaults(value[i], itemSchema, checker);
            }
        }
    }
}

OJson orderLikeSchema(const Json& value, const OJson& schema, const SchemaChecker& checker)
{
    std::vector<const OJson*> nodes;
    allBranches(schema, checker, nodes);

    if (value.is_array()) {
        OJson result = OJson::array();
        for (std::size_t i = 0; i < value.size(); ++i) {
            const OJson* itemSchema = nullptr;
            for (const OJson* node : nodes) {
                if (node->contains("items")) {
                    const OJson& items = (*node)["items"];
                    itemSchema =
                        items.is_array() ? (i < items.size() ? &items[i] : nullptr) : &items;
                    break;
                }
            }
            result.push_back(
                orderLikeSchema(value[i], itemSchema ? *itemSchema : OJson(true), checker));
        }
        return result;
    }
    if (!value.is_object()) {
        return toOrderedJson(value);
    }

    OJson result = OJson::object();
    const auto add = [&](const std::string& key) {
        const OJson* member = nullptr;
        for (const OJson* node : nodes) {
            if ((member = memberSchema(*node, key)) != nullptr) {
                break;
            }
        }
        result[key] = orderLikeSchema(value.at(key), member ? *member : OJson(true), checker);
    };
    for (const OJson* node : nodes) {
        if (!node->contains("properties")) {
            continue;
        }
        const OJson& properties = (*node)["properties"];
        for (auto it = properties.begin(); it != properties.end(); ++it) {
            if (value.contains(it.key()) && !result.contains(it.key())) {
                add(it.key());
            }
        }
    }
    for (auto it = value.begin(); it != value.end(); ++it) {  // alphabetical: std::map
        if (!result.contains(it.key())) {
            add(it.key());
        }
    }
    return result;
}

}  // namespace keelson
