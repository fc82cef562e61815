#pragma once
// The case file's /waveDamping zones (schema: definitions/dampingZone) as solver zones.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/sources/WaveDamping.h"

namespace keelson {

// Throws CaseSetupError (io/setup/CaseRun.h) naming the file, the zone's JSON pointer and
// the reason when a zone cannot be used (e.g. end not beyond start, zero direction).
std::vector<DampingZone> dampingZonesFromCase(const nlohmann::json& zones,
                                              const std::filesystem::path& caseFile);

// One line per zone for the run log, with units.
std::string describeDampingZone(const DampingZone& zone, const std::string& name);

}  // namespace keelson
