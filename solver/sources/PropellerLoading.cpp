#include "solver/sources/PropellerLoading.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "solver/analysis/OpenWater.h"

namespace keelson {

PropellerLoading PropellerLoading::prescribed(Scalar thrust, Scalar torque)
{
    if (!std::isfinite(thrust) || !std::isfinite(torque)) {
        std::ostringstream s;
        s << "PropellerLoading: the prescribed thrust and torque must be finite, got T = "
          << thrust << " N, Q = " << torque << " N m";
        throw std::invalid_argument(s.str());
    }
    PropellerLoading loading;
    loading.thrust_ = thrust;
    loading.torque_ = torque;
    return loading;
}

PropellerLoading PropellerLoading::fromOpenWater(OpenWaterTable table, Scalar diameter,
                                                 Scalar revolutionsPerSecond, Scalar density)
{
    auto requirePositive = [](Scalar value, const char* name) {
        if (!std::isfinite(value) || !(value > 0)) {
            std::ostringstream s;
            s << "PropellerLoading: " << name << " must be positive and finite, got " << value;
            throw std::invalid_argument(s.str());
        }
    };
    requirePositive(diameter, "the propeller diameter D [m]");
    requirePositive(revolutionsPerSecond, "the rate of revolution n [1/s]");
    requirePositive(density, "the density rho [kg/m^3]");
    PropellerLoading loading;
    loading.table_ = std::move(table);
    loading.diameter_ = diameter;
    loading.revolutionsPerSecond_ = revolutionsPerSecond;
    loading.density_ = density;
    return loading;
}

PropellerLoad PropellerLoading::load(Scalar advanceSpeed) const
{
    PropellerLoad result;
    if (!table_) {
        result.thrust = thrust_;
        result.torque = torque_;
        return result;
    }
    const Scalar j = advanceRatio(advanceSpeed, revolutionsPerSecond_, diameter_);  // (26)
    const Scalar kt = table_->thrustCoefficient(j);
    const Scalar kq = table_->torqueCoefficient(j);
    result.advanceRatio = j;
    result.thrustCoefficient = kt;
    result.torqueCoefficient = kq;
    result.thrust = thrustFromCoefficient(kt, density_, revolutionsPerSecond_, diameter_);  // (27)
    result.torque = torqueFromCoefficient(kq, density_, revolutionsPerSecond_, diameter_);
    return result;
}

}  // namespace keelson
