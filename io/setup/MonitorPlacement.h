#pragma once
// Where a case's monitors sample: a probe or a line outside the mesh would report the
// value of whichever cell centre lies nearest, a number from somewhere else that looks
// like a measurement. Such a monitor is refused before the first step, with its JSON path.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "solver/mesh/PolyMesh.h"

namespace keelson {

// Throws CaseSetupError when a probe's location or a gauge's or front's start or end
// lies outside the mesh's bounding box (by more than a millionth of its size). The
// empty direction of a 2D mesh is not checked: its one cell spans it whatever the
// coordinate.
void checkMonitorsInsideMesh(const nlohmann::json& monitors, const PolyMesh& mesh,
                             const std::filesystem::path& caseFile);

}  // namespace keelson
