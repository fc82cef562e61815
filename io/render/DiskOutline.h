#pragma once
// An actuator disk as the scene draws it: the annulus between hub and tip radius in the
// plane through `centre` normal to `axis` (earth axes, where it is at the time drawn).
#include "solver/core/Types.h"

namespace keelson::render {

struct DiskOutline {
    Vec3 centre = Vec3::Zero();
    Vec3 axis = Vec3::UnitX();
    double hubRadius = 0, tipRadius = 0;  // [m]
};

}  // namespace keelson::render
