#pragma once
// Walks a JSON document alongside a JSON Schema (draft-07) and words each violation for a
// person: "unknown key 'maxCourant'; did you mean 'maxCo'?", "expected a number, got a
// string", "-1 must be greater than 0".
//
// valijson decides whether a case is valid; this walker exists for the messages, which a
// generic validator cannot word well (it reports every failed branch of a oneOf, and does
// not know which key was meant). It understands the keywords Keelson's schema uses:
// $ref (local), type, enum, const, minimum, maximum, exclusiveMinimum, exclusiveMaximum,
// minLength, maxLength, pattern, minItems, maxItems, uniqueItems, items, required,
// properties, patternProperties, additionalProperties, propertyNames, allOf, anyOf,
// oneOf, if/then/else, and the annotations description and default. A "description" in
// a then/else branch is added to the reasons found in it ("missing required key 'value'
// (a fixedValue condition gives its value)").
//
// oneOf is reported through the branch that was meant: the one whose "const" property
// (a discriminator such as "type": "blocks") the value carries, or, when the branches
// only require different keys, as "give exactly one of 'box', 'halfSpace'", or else the
// branch with the fewest problems.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/case/CaseProblem.h"

namespace keelson {

class SchemaChecker {
public:
    // Keeps a reference: `rootSchema` must outlive the checker.
    explicit SchemaChecker(const nlohmann::ordered_json& rootSchema);

    // Appends the problems of `value` (at `pointer` in its document) against `schema`, a
    // node of the root schema. CaseProblem::file is left empty.
    void check(const nlohmann::json& value, const nlohmann::ordered_json& schema,
               const std::string& pointer, std::vector<CaseProblem>& problems) const;

    std::vector<CaseProblem> check(const nlohmann::json& document) const;

    bool matches(const nlohmann::json& value, const nlohmann::ordered_json& schema) const;

    // Follows "$ref" until a node without one. Throws std::logic_error for a reference
    // that is not a local JSON pointer into the root schema or does not resolve.
    const nlohmann::ordered_json& resolve(const nlohmann::ordered_json& schema) const;

    const nlohmann::ordered_json& root() const { return root_; }

private:
    void checkType(const nlohmann::json& value, const nlohmann::ordered_json& node,
                   const std::string& pointer, std::vector<CaseProblem>& problems) const;
    void checkValue(const nlohmann::json& value, const nlohmann::ordered_json& node,
                    const std::string& pointer, std::vector<CaseProblem>& problems) const;
    void checkNumber(const nlohmann::json& value, const nlohmann::ordered_json& node,
                     const std::string& pointer, std::vector<CaseProblem>& problems) const;
    void checkString(const nlohmann::json& value, const nlohmann::ordered_json& node,
                     const std::string& pointer, std::vector<CaseProblem>& problems) const;
    void checkArray(const nlohmann::json& value, const nlohmann::ordered_json& node,
                    const std::string& pointer, std::vector<CaseProblem>& problems) const;
    void checkObject(const nlohmann::json& value, const nlohmann::ordered_json& node,
                     const std::string& pointer, std::vector<CaseProblem>& problems) const;
    void checkCombinations(const nlohmann::json& value, const nlohmann::ordered_json& node,
                           const std::string& pointer, std::vector<CaseProblem>& problems) const;
    void checkOneOf(const nlohmann::json& value, const nlohmann::ordered_json& branches,
                    const std::string& pointer, std::vector<CaseProblem>& problems) const;
    void checkBestBranch(const nlohmann::json& value, const nlohmann::ordered_json& branches,
                         const std::string& pointer, std::vector<CaseProblem>& problems) const;

    const nlohmann::ordered_json& root_;
};

}  // namespace keelson
