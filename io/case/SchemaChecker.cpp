#include "io/case/SchemaChecker.h"

#include <regex>
#include <stdexcept>
#include <unordered_map>

#include "io/case/JsonText.h"
#include "io/case/KeySuggestion.h"

namespace keelson {

namespace {

using Json = nlohmann::json;
using OJson = nlohmann::ordered_json;

CaseProblem makeProblem(const std::string& pointer, std::string reason, CaseErrorKind kind)
{
    CaseProblem problem;
    problem.jsonPointer = pointer;
    problem.reason = std::move(reason);
    problem.kind = kind;
    return problem;
}

std::string quoted(const std::string& text)
{
    std::string result;
    result.reserve(text.size() + 2);
    return result.append(1, '\'').append(text).append(1, '\'');
}

template <typename AnyJson>
std::string shown(const AnyJson& value)
{
    return value.is_string() ? quoted(value.template get<std::string>()) : value.dump();
}

std::string listed(const OJson& values)
{
    std::string text;
    for (const auto& value : values) {
        text += (text.empty() ? "" : ", ") + shown(value);
    }
    return text;
}

std::string typeNoun(const Json& value)
{
    switch (value.type()) {
        case Json::value_t::object:
            return "an object";
        case Json::value_t::array:
            return "an array";
        case Json::value_t::string:
            return "a string";
        case Json::value_t::boolean:
            return "a boolean";
        case Json::value_t::null:
            return "null";
        default:
            return "a number";
    }
}

std::string expectedNoun(const std::string& type)
{
    if (type == "object" || type == "array" || type == "integer") {
        return "an " + type;
    }
    if (type == "null") {
        return "null";
    }
    return "a " + type;
}

bool hasType(const Json& value, const std::string& type)
{
    if (type == "object") return value.is_object();
    if (type == "array") return value.is_array();
    if (type == "string") return value.is_string();
    if (type == "boolean") return value.is_boolean();
    if (type == "null") return value.is_null();
    if (type == "number") return value.is_number();
    // valijson (strict types) takes 3.0 for a number but not an integer; so does Keelson.
    if (type == "integer") return value.is_number_integer();
    throw std::logic_error("case schema: unknown type '" + type + "'");
}

bool equalValues(const Json& a, const OJson& b)
{
    if (a.is_number() && b.is_number()) {
        if (a.is_number_integer() && b.is_number_integer()) {
            return a.get<std::int64_t>() == b.get<std::int64_t>();
        }
        return a.get<double>() == b.get<double>();
    }
    if (a.is_string() && b.is_string()) return a.get<std::string>() == b.get<std::string>();
    if (a.is_boolean() && b.is_boolean()) return a.get<bool>() == b.get<bool>();
    if (a.is_null() && b.is_null()) return true;
    if (a.is_array() && b.is_array()) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (!equalValues(a[i], b[i])) return false;
        }
        return true;
    }
    if (a.is_object() && b.is_object()) {
        if (a.size() != b.size()) return false;
        for (auto it = b.begin(); it != b.end(); ++it) {
            if (!a.contains(it.key()) || !equalValues(a.at(it.key()), it.value())) return false;
        }
        return true;
    }
    return false;
}

const std::regex& cachedRegex(const std::string& pattern)
{
    thread_local std::unordered_map<std::string, std::regex> cache;
    auto it = cache.find(pattern);
    if (it == cache.end()) {
        it = cache.emplace(pattern, std::regex(pattern, std::regex::ECMAScript)).first;
    }
    return it->second;
}

// JSON Schema patterns are unanchored.
bool matchesPattern(const std::string& text, const std::string& pattern)
{
    return std::regex_search(text, cachedRegex(pattern));
}

std::size_t codePoints(const std::string& text)
{
    std::size_t count = 0;
    for (const char c : text) {
        count += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
    }
    return count;
}

std::string items(std::size_t n)
{
    return std::to_string(n) + (n == 1 ? " item" : " items");
}

std::vector<std::string> keysOf(const OJson& object)
{
    std::vector<std::string> keys;
    for (auto it = object.begin(); it != object.end(); ++it) {
        keys.push_back(it.key());
    }
    return keys;
}

void appendWithContext(std::vector<CaseProblem>& from, const OJson& branch,
                       std::vector<CaseProblem>& to)
{
    const std::string context = branch.is_object() && branch.contains("description")
                                    ? " (" + branch["description"].get<std::string>() + ")"
                                    : "";
    for (CaseProblem& problem : from) {
        problem.reason += context;
        to.push_back(std::move(problem));
    }
}

}  // namespace

SchemaChecker::SchemaChecker(const nlohmann::ordered_json& rootSchema) : root_(rootSchema) {}

const OJson& SchemaChecker::resolve(const OJson& schema) const
{
    const OJson* node = &schema;
    for (int hops = 0; node->is_object() && node->contains("$ref"); ++hops) {
        const std::string reference = (*node)["$ref"].get<std::string>();
        if (hops > 32 || reference.empty() || reference[0] != '#') {
            throw std::logic_error("case schema: cannot follow $ref '" + reference + "'");
        }
        try {
            node = &root_.at(OJson::json_pointer(reference.substr(1)));
        } catch (const nlohmann::json::exception&) {
            throw std::logic_error("case schema: $ref '" + reference + "' does not resolve");
        }
    }
    return *node;
}

std::vector<CaseProblem> SchemaChecker::check(const Json& document) const
{
    std::vector<CaseProblem> problems;
    check(document, root_, "", problems);
    return problems;
}

bool SchemaChecker::matches(const Json& value, const OJson& schema) const
{
    std::vector<CaseProblem> problems;
    check(value, schema, "", problems);
    return problems.empty();
}

void SchemaChecker::check(const Json& value, const OJson& schema, const std::string& pointer,
                          std::vector<CaseProblem>& problems) const
{
    if (schema.is_boolean()) {
        if (!schema.get<bool>()) {
            problems.push_back(
                makeProblem(pointer, "no value is allowed here", CaseErrorKind::Other));
        }
        return;
    }
    const OJson& node = resolve(schema);
    const std::size_t before = problems.size();
    checkType(value, node, pointer, problems);
    if (problems.size() > before) {
        return;
    }
    checkValue(value, node, pointer, problems);
    if (problems.size() > before) {
        return;
    }
    if (value.is_number()) {
        checkNumber(value, node, pointer, problems);
    } else if (value.is_string()) {
        checkString(value, node, pointer, problems);
    } else if (value.is_array()) {
        checkArray(value, node, pointer, problems);
    } else if (value.is_object()) {
        checkObject(value, node, pointer, problems);
    }
    checkCombinations(value, node, pointer, problems);
}

void SchemaChecker::checkType(const Json& value, const OJson& node, const std::string& pointer,
                              std::vector<CaseProblem>& problems) const
{
    if (!node.contains("type")) {
        return;
    }
    const OJson& type = node["type"];
    std::vector<std::string> types;
    if (type.is_string()) {
        types.push_back(type.get<std::string>());
    } else {
        for (const auto& t : type) {
            types.push_back(t.get<std::string>());
        }
    }
    for (const std::string& t : types) {
        if (hasType(value, t)) {
            return;
        }
    }
    std::string expected;
    for (std::size_t i = 0; i < types.size(); ++i) {
        expected += (i == 0 ? "" : i + 1 == types.size() ? " or " : ", ") + expectedNoun(types[i]);
    }
    const std::string got = types.size() == 1 && types[0] == "integer" && value.is_number()
                                ? value.dump()
                                : typeNoun(value);
    problems.push_back(
        makeProblem(pointer, "expected " + expected + ", got " + got, CaseErrorKind::WrongType));
}

void SchemaChecker::checkValue(const Json& value, const OJson& node, const std::string& pointer,
                               std::vector<CaseProblem>& problems) const
{
    if (node.contains("const") && !equalValues(value, node["const"])) {
        problems.push_back(makeProblem(pointer,
                                       "expected " + shown(node["const"]) + ", got " + shown(value),
                                       CaseErrorKind::InvalidValue));
        return;
    }
    if (!node.contains("enum")) {
        return;
    }
    const OJson& allowed = node["enum"];
    bool allStrings = true;
    std::vector<std::string> words;
    for (const auto& candidate : allowed) {
        if (equalValues(value, candidate)) {
            return;
        }
        allStrings = allStrings && candidate.is_string();
        if (candidate.is_string()) {
            words.push_back(candidate.get<std::string>());
        }
    }
    if (allStrings && !value.is_string()) {
        problems.push_back(
            makeProblem(pointer, "expected one of " + listed(allowed) + ", got " + typeNoun(value),
                        CaseErrorKind::WrongType));
        return;
    }
    const std::string hint = value.is_string() ? didYouMean(value.get<std::string>(), words) : "";
    problems.push_back(makeProblem(pointer,
                                   shown(value) + " is not one of " + listed(allowed) + hint,
                                   CaseErrorKind::InvalidValue));
}

void SchemaChecker::checkNumber(const Json& value, const OJson& node, const std::string& pointer,
                                std::vector<CaseProblem>& problems) const
{
    const double x = value.get<double>();
    const auto fail = [&](const char* phrase, const OJson& limit) {
        problems.push_back(
            makeProblem(pointer, value.dump() + phrase + limit.dump(), CaseErrorKind::OutOfRange));
    };
    if (node.contains("minimum") && x < node["minimum"].get<double>()) {
        fail(" is below the minimum ", node["minimum"]);
    } else if (node.contains("exclusiveMinimum") && x <= node["exclusiveMinimum"].get<double>()) {
        fail(" must be greater than ", node["exclusiveMinimum"]);
    } else if (node.contains("maximum") && x > node["maximum"].get<double>()) {
        fail(" is above the maximum ", node["maximum"]);
    } else if (node.contains("exclusiveMaximum") && x >= node["exclusiveMaximum"].get<double>()) {
        fail(" must be less than ", node["exclusiveMaximum"]);
    }
}

void SchemaChecker::checkString(const Json& value, const OJson& node, const std::string& pointer,
                                std::vector<CaseProblem>& problems) const
{
    const std::string text = value.get<std::string>();
    const std::size_t length = codePoints(text);
    if (node.contains("minLength") && length < node["minLength"].get<std::size_t>()) {
        const std::size_t minimum = node["minLength"].get<std::size_t>();
        problems.push_back(makeProblem(pointer,
                                       minimum == 1 ? "must not be empty"
                                                    : "'" + text + "' is shorter than " +
                                                          std::to_string(minimum) + " characters",
                                       CaseErrorKind::OutOfRange));
        return;
    }
    if (node.contains("maxLength") && length > node["maxLength"].get<std::size_t>()) {
        problems.push_back(makeProblem(pointer,
                                       "is longer than " + node["maxLength"].dump() + " characters",
                                       CaseErrorKind::OutOfRange));
        return;
    }
    if (node.contains("pattern")) {
        const std::string pattern = node["pattern"].get<std::string>();
        if (!matchesPattern(text, pattern)) {
            std::string reason = "'" + text + "' does not match the pattern '" + pattern + "'";
            if (node.contains("description")) {
                reason += ": " + node["description"].get<std::string>();
            }
            problems.push_back(makeProblem(pointer, reason, CaseErrorKind::InvalidValue));
        }
    }
}

void SchemaChecker::checkArray(const Json& value, const OJson& node, const std::string& pointer,
                               std::vector<CaseProblem>& problems) const
{
    const std::size_t size = value.size();
    const bool hasMin = node.contains("minItems");
    const bool hasMax = node.contains("maxItems");
    const std::size_t minimum = hasMin ? node["minItems"].get<std::size_t>() : 0;
    const std::size_t maximum = hasMax ? node["maxItems"].get<std::size_t>() : 0;
    if (hasMin && hasMax && minimum == maximum && size != minimum) {
        problems.push_back(
            makeProblem(pointer, "expected " + items(minimum) + ", got " + std::to_string(size),
                        CaseErrorKind::WrongType));
        return;
    }
    if (hasMin && size < minimum) {
        problems.push_back(makeProblem(
            pointer, "has " + items(size) + ", fewer than the minimum " + std::to_string(minimum),
            CaseErrorKind::OutOfRange));
        return;
    }
    if (hasMax && size > maximum) {
        problems.push_back(makeProblem(
            pointer, "has " + items(size) + ", more than the maximum " + std::to_string(maximum),
            CaseErrorKind::OutOfRange));
        return;
    }
    if (node.value("uniqueItems", false)) {
        for (std::size_t j = 1; j < size; ++j) {
            for (std::size_t i = 0; i < j; ++i) {
                if (value[i] == value[j]) {
                    problems.push_back(makeProblem(jsonPointerChild(pointer, j),
                                                   shown(value[j]) +
                                                       " is listed twice (also at index " +
                                                       std::to_string(i) + ")",
                                                   CaseErrorKind::InvalidValue));
                    return;
                }
            }
        }
    }
    if (!node.contains("items")) {
        return;
    }
    const OJson& itemSchema = node["items"];
    for (std::size_t i = 0; i < size; ++i) {
        if (itemSchema.is_array()) {
            if (i < itemSchema.size()) {
                check(value[i], itemSchema[i], jsonPointerChild(pointer, i), problems);
            }
        } else {
            check(value[i], itemSchema, jsonPointerChild(pointer, i), problems);
        }
    }
}

void SchemaChecker::checkObject(const Json& value, const OJson& node, const std::string& pointer,
                                std::vector<CaseProblem>& problems) const
{
    if (node.contains("required")) {
        for (const auto& key : node["required"]) {
            if (!value.contains(key.get<std::string>())) {
                problems.push_back(
                    makeProblem(pointer, "missing required key '" + key.get<std::string>() + "'",
                                CaseErrorKind::MissingKey));
            }
        }
    }
    const OJson empty = OJson::object();
    const OJson& properties = node.contains("properties") ? node["properties"] : empty;
    const OJson& patterns = node.contains("patternProperties") ? node["patternProperties"] : empty;
    const OJson* additional =
        node.contains("additionalProperties") ? &node["additionalProperties"] : nullptr;
    const auto matchesSomePattern = [&](const std::string& key) {
        for (auto it = patterns.begin(); it != patterns.end(); ++it) {
            if (matchesPattern(key, it.key())) return true;
        }
        return false;
    };

    for (auto it = value.begin(); it != value.end(); ++it) {
        const std::string& key = it.key();
        if (node.contains("propertyNames")) {
            std::vector<CaseProblem> nameProblems;
            check(Json(key), node["propertyNames"], jsonPointerChild(pointer, key), nameProblems);
            for (CaseProblem& problem : nameProblems) {
                problem.reason = "key " + problem.reason;
                problem.kind = CaseErrorKind::InvalidValue;
                problems.push_back(std::move(problem));
            }
        }
        const bool declared = properties.contains(key) || matchesSomePattern(key);
        if (!declared && additional && additional->is_boolean() && !additional->get<bool>()) {
            problems.push_back(makeProblem(
                pointer, "unknown key '" + key + "'" + didYouMean(key, keysOf(properties)),
                CaseErrorKind::UnknownKey));
        }
    }
    for (auto it = properties.begin(); it != properties.end(); ++it) {
        if (value.contains(it.key())) {
            check(value.at(it.key()), it.value(), jsonPointerChild(pointer, it.key()), problems);
        }
    }
    for (auto it = value.begin(); it != value.end(); ++it) {
        const std::string childPointer = jsonPointerChild(pointer, it.key());
        bool declared = properties.contains(it.key());
        for (auto p = patterns.begin(); p != patterns.end(); ++p) {
            if (matchesPattern(it.key(), p.key())) {
                declared = true;
                check(it.value(), p.value(), childPointer, problems);
            }
        }
        if (!declared && additional && additional->is_object()) {
            check(it.value(), *additional, childPointer, problems);
        }
    }
}

void SchemaChecker::checkCombinations(const Json& value, const OJson& node,
                                      const std::string& pointer,
                                      std::vector<CaseProblem>& problems) const
{
    if (node.contains("allOf")) {
        for (const auto& branch : node["allOf"]) {
            check(value, branch, pointer, problems);
        }
    }
    if (node.contains("anyOf")) {
        bool any = false;
        for (const auto& branch : node["anyOf"]) {
            any = any || matches(value, branch);
        }
        if (!any) {
            checkBestBranch(value, node["anyOf"], pointer, problems);
        }
    }
    if (node.contains("oneOf")) {
        checkOneOf(value, node["oneOf"], pointer, problems);
    }
    if (node.contains("if")) {
        const char* branchName = matches(value, node["if"]) ? "then" : "else";
        if (node.contains(branchName)) {
            std::vector<CaseProblem> branchProblems;
            check(value, node[branchName], pointer, branchProblems);
            appendWithContext(branchProblems, node[branchName], problems);
        }
    }
    if (node.contains("not") && matches(value, node["not"])) {
        problems.push_back(
            makeProblem(pointer, "matches a form that is not allowed here", CaseErrorKind::Other));
    }
}

void SchemaChecker::checkOneOf(const Json& value, const OJson& branches, const std::string& pointer,
                               std::vector<CaseProblem>& problems) const
{
    std::size_t matching = 0;
    for (const auto& branch : branches) {
        matching += matches(value, branch) ? 1 : 0;
    }
    if (matching == 1) {
        return;
    }

    // Branches that differ only in which key they require: {"required": ["box"]}, ...
    bool requiredOnly = true;
    std::string requiredKeys;
    for (const auto& branch : branches) {
        const OJson& resolved = resolve(branch);
        requiredOnly = requiredOnly && resolved.is_object() && resolved.size() == 1 &&
                       resolved.contains("required");
        if (requiredOnly) {
            requiredKeys += (requiredKeys.empty() ? "" : ", ") + listed(resolved["required"]);
        }
    }
    if (requiredOnly) {
        problems.push_back(matching == 0
                               ? makeProblem(pointer, "missing one of the keys " + requiredKeys,
                                             CaseErrorKind::MissingKey)
                               : makeProblem(pointer, "give only one of the keys " + requiredKeys,
                                             CaseErrorKind::InvalidValue));
        return;
    }
    if (matching > 1) {
        problems.push_back(makeProblem(pointer, "fits more than one of the alternative forms",
                                       CaseErrorKind::Other));
        return;
    }

    // A discriminator: a key that every branch fixes with "const".
    std::string discriminator;
    const OJson& first = resolve(branches[0]);
    if (first.is_object() && first.contains("properties")) {
        for (auto it = first["properties"].begin(); it != first["properties"].end(); ++it) {
            bool everyBranch = true;
            for (const auto& branch : branches) {
                const OJson& resolved = resolve(branch);
                everyBranch = everyBranch && resolved.contains("properties") &&
                              resolved["properties"].contains(it.key()) &&
                              resolve(resolved["properties"][it.key()]).contains("const");
            }
            if (everyBranch) {
                discriminator = it.key();
                break;
            }
        }
    }
    if (discriminator.empty() || !value.is_object()) {
        checkBestBranch(value, branches, pointer, problems);
        return;
    }
    OJson words = OJson::array();
    std::vector<std::string> names;
    for (const auto& branch : branches) {
        const OJson& word = resolve(resolve(branch)["properties"][discriminator])["const"];
        words.push_back(word);
        if (word.is_string()) {
            names.push_back(word.get<std::string>());
        }
        if (value.contains(discriminator) && equalValues(value[discriminator], word)) {
            check(value, branch, pointer, problems);
            return;
        }
    }
    if (!value.contains(discriminator)) {
        problems.push_back(makeProblem(
            pointer, "missing required key '" + discriminator + "' (one of " + listed(words) + ")",
            CaseErrorKind::MissingKey));
        return;
    }
    const Json& given = value[discriminator];
    const std::string hint = given.is_string() ? didYouMean(given.get<std::string>(), names) : "";
    problems.push_back(makeProblem(jsonPointerChild(pointer, discriminator),
                                   shown(given) + " is not one of " + listed(words) + hint,
                                   CaseErrorKind::InvalidValue));
}

void SchemaChecker::checkBestBranch(const Json& value, const OJson& branches,
                                    const std::string& pointer,
                                    std::vector<CaseProblem>& problems) const
{
    std::vector<CaseProblem> best;
    bool first = true;
    for (const auto& branch : branches) {
        std::vector<CaseProblem> candidate;
        check(value, branch, pointer, candidate);
        if (first || candidate.size() < best.size()) {
            best = std::move(candidate);
            first = false;
        }
    }
    problems.insert(problems.end(), best.begin(), best.end());
}

}  // namespace keelson
