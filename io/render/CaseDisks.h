#pragma once
// The actuator disks a case file places (its /propulsion/actuatorDisks), as the scene draws
// them. Disks on a moving body are where the case puts them at the start.
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "io/render/DiskOutline.h"

namespace keelson::render {

// Entries without a centre or tip radius are skipped (the case checks report them).
std::vector<DiskOutline> caseDiskOutlines(const nlohmann::json& caseDocument);

}  // namespace keelson::render
