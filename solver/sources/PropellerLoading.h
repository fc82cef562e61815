#pragma once
// How an actuator disk's thrust T and torque Q are set: either prescribed, or from the
// propeller's open-water curves at the advance ratio of the flow it sees
// (reference eqs. 26-27):
//   J = U_a / (n D),  T = rho n^2 D^4 K_T(J),  Q = rho n^2 D^5 K_Q(J).
// U_a comes from ActuatorDisk::advanceSpeed(relative inflow velocity).
//
// Example (KP458, D = 0.090 m, at n = 17.95 rps in fresh water):
//   auto loading = PropellerLoading::fromOpenWater(kp458Table, 0.090, 17.95, 998.2);
//   PropellerLoad load = loading.load(disk.advanceSpeed(inflow));
//   VectorList force = disk.distribute(mesh, load.thrust, load.torque);

#include <optional>

#include "solver/core/Types.h"
#include "solver/sources/OpenWaterTable.h"

namespace keelson {

struct PropellerLoad {
    Scalar thrust = 0;  // T [N]
    Scalar torque = 0;  // Q [N m]
    // Set when the load comes from the open-water table.
    std::optional<Scalar> advanceRatio;       // J
    std::optional<Scalar> thrustCoefficient;  // K_T(J)
    std::optional<Scalar> torqueCoefficient;  // K_Q(J)
};

class PropellerLoading {
public:
    // Fixed T and Q (finite; otherwise std::invalid_argument).
    static PropellerLoading prescribed(Scalar thrust, Scalar torque);
    // From the open-water table with diameter D [m], rate n [1/s] and density rho
    // [kg/m^3], all positive (otherwise std::invalid_argument).
    static PropellerLoading fromOpenWater(OpenWaterTable table, Scalar diameter,
                                          Scalar revolutionsPerSecond, Scalar density);

    bool isPrescribed() const { return !table_; }
    const std::optional<OpenWaterTable>& table() const { return table_; }

    // T and Q for speed of advance U_a [m/s] (ignored when prescribed). A J outside the
    // table without extrapolation throws std::out_of_range (from OpenWaterTable).
    PropellerLoad load(Scalar advanceSpeed) const;

private:
    PropellerLoading() = default;

    Scalar thrust_ = 0;
    Scalar torque_ = 0;
    std::optional<OpenWaterTable> table_;
    Scalar diameter_ = 0;
    Scalar revolutionsPerSecond_ = 0;
    Scalar density_ = 0;
};

}  // namespace keelson
