#pragma once
// Which boundary-condition types make sense for a field on a patch, after the reference
// study's Table 2 (reference-study.md): walls take noSlip / movingWallVelocity for U,
// fixedFluxPressure for p_rgh, zeroGradient for alpha and wall functions for k, omega,
// nut; open patches (inlet, outlet, top) take fixedValue / inletOutlet /
// pressureInletOutletVelocity for U, totalPressure / zeroGradient / fixedFluxPressure for
// p_rgh, fixedValue / inletOutlet for alpha; symmetry, empty and wedge patches take only
// their own constraint type. The offered types are always a subset of what the schema
// allows for the field.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/mesh/PolyMesh.h"

namespace keelson::gui {

struct CasePatch {
    std::string name;
    std::optional<PatchType> type;  // unknown for an OpenFOAM mesh not yet read
};

// The patches a case's boundary conditions are for: a block mesh's patches (and its
// default patch when conditions are given for it), then any other patch the conditions
// name (an OpenFOAM mesh's). `meshPatches` (from a mesh already built) gives the types of
// patches the case itself does not type.
std::vector<CasePatch> casePatches(const nlohmann::json& document,
                                   const std::vector<Patch>& meshPatches = {});

// U, p_rgh, alpha; with k, omega and nut for the kOmegaSST model.
std::vector<std::string> conditionFields(const nlohmann::json& document);

// The sensible types for `field` on a patch of `patchType` (all the schema's when unknown),
// in the order of Table 2's preference.
std::vector<std::string> sensibleConditionTypes(const nlohmann::json& document,
                                                const std::string& field,
                                                std::optional<PatchType> patchType);

// The condition `previous` turned into one of `type`: the parameters the new type needs
// kept from `previous` when there, else from the schema's skeleton (zero); constraint and
// wall types (empty, symmetry, wedge, noSlip, slip, zeroGradient) drop the others.
nlohmann::json conditionOfType(const nlohmann::json& document, const std::string& patch,
                               const std::string& field, const std::string& type,
                               const nlohmann::json& previous);

}  // namespace keelson::gui
