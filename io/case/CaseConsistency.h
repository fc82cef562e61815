#pragma once
// Rules between parts of a case that JSON Schema cannot state: endTime after startTime,
// boundary conditions for exactly the mesh's patches, names that figures and the body
// refer to, non-degenerate boxes, planes and radii, open-water tables of equal lengths.
// Run on a schema-valid case with defaults filled in; the problems have kind
// Inconsistent (MissingKey/UnknownKey where a patch lacks or invents conditions).

#include <vector>

#include <nlohmann/json.hpp>

#include "io/case/CaseProblem.h"

namespace keelson {

std::vector<CaseProblem> findInconsistencies(const nlohmann::json& document);

}  // namespace keelson
