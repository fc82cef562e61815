#pragma once
// Two uses of the schema beyond validation: filling in the defaults of absent optional
// keys, so that code reading a case can rely on every defaulted key being there, and
// ordering keys as the schema lists them, so that a saved case reads like the schema.

#include <nlohmann/json.hpp>

#include "io/case/SchemaChecker.h"

namespace keelson {

// Inserts the "default" of every absent property, recursively, in the branches of allOf,
// if/then/else and of the oneOf/anyOf branch that the value matches. A default beside a
// "$ref" wins over the referenced definition's own default. An object default such as
// {} is filled in turn, so {"solver": {}} gains solver.pressure.tolerance. Meant for a
// document that has passed validation; on others it fills what it can.
void fillDefaults(nlohmann::json& value, const nlohmann::ordered_json& schema,
                  const SchemaChecker& checker);

// A copy of `value` whose object keys follow the order of the schema's "properties"
// (those of every branch, in order); keys the schema does not list (patch names) follow
// in alphabetical order.
nlohmann::ordered_json orderLikeSchema(const nlohmann::json& value,
                                       const nlohmann::ordered_json& schema,
                                       const SchemaChecker& checker);

}  // namespace keelson
