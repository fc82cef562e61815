#pragma once
// The one case schema, resources/schema/keelson-case.schema.json, read and compiled once
// per process.
//
// It is looked for in $KEELSON_RESOURCE_DIR/schema when that variable is set (an
// installed or relocated Keelson), else in the source tree's resources/ folder that the
// build names in KEELSON_RESOURCE_DIR.

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/case/CaseProblem.h"
#include "io/case/SchemaChecker.h"

namespace keelson {

std::filesystem::path caseSchemaPath();

// Throw std::runtime_error naming the path when the schema cannot be read or compiled
// (a broken installation, not a problem of any case).
const nlohmann::ordered_json& caseSchema();
const SchemaChecker& caseSchemaChecker();

// valijson's verdict on `document`: empty when valid, else the deepest error it reports,
// with valijson's own wording (CaseErrorKind::Other). The authority on validity; the
// SchemaChecker words the messages.
std::vector<CaseProblem> validateWithValijson(const nlohmann::json& document);

}  // namespace keelson
