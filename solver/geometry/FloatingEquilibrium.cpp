#include "solver/geometry/FloatingEquilibrium.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

namespace keelson {

namespace {

struct Residual {
    Eigen::Vector2d value;
    HydrostaticProperties properties;
};

Residual residual(const HydrostaticHull& hull, const FloatingPosition& position, Scalar mass,
                  const Vec3& g, Scalar length)
{
    Residual r;
    r.properties = hull.evaluate(position);
    const auto& h = r.properties;
    const Vec3 lever = (h.centreOfBuoyancy - g).cross(h.waterplaneNormal);
    r.value = {(h.displacement - mass) / mass, lever.y() / length};
    return r;
}

// ∂F/∂(T, θ) from the waterplane integrals (see the header).
Eigen::Matrix2d jacobian(const HydrostaticProperties& h, Scalar density, Scalar mass, const Vec3& g,
                         Scalar length)
{
    const Vec3& n = h.waterplaneNormal;
    const Vec3& u = h.waterplaneAxisU;
    const Vec3& v = h.waterplaneAxisV;
    const Scalar area = h.waterplaneArea;
    const Scalar sF = (h.centreOfFlotation - h.waterplanePoint).dot(u);
    const Scalar dVolumedT = area * n.z();
    const Scalar dVolumedTrim = area * sF;
    const Vec3 dMomentdT = n.z() * area * h.centreOfFlotation;
    const Vec3 dMomentdTrim = area * sF * h.centreOfFlotation +
                              h.waterplaneInertiaLongitudinal * u +
                              h.waterplaneProductOfInertia * v;
    const Vec3& b = h.centreOfBuoyancy;
    const Vec3 dBdT = (dMomentdT - b * dVolumedT) / h.volume;
    const Vec3 dBdTrim = (dMomentdTrim - b * dVolumedTrim) / h.volume;
    Eigen::Matrix2d j;
    j(0, 0) = density * dVolumedT / mass;
    j(0, 1) = density * dVolumedTrim / mass;
    j(1, 0) = dBdT.cross(n).y() / length;
    j(1, 1) = (dBdTrim.cross(n) - (b - g).cross(u)).y() / length;
    return j;
}

std::string describe(const FloatingPosition& p)
{
    std::ostringstream out;
    out << "draft " << p.draft << " m, trim " << p.trim * 180.0 / std::numbers::pi << " deg, heel "
        << p.heel * 180.0 / std::numbers::pi << " deg";
    return out.str();
}

}  // namespace

FloatingEquilibrium findFloatingEquilibrium(const HydrostaticHull& hull, Scalar mass,
                                            const Vec3& centreOfGravity,
                                            const FloatingEquilibriumOptions& options)
{
    const std::string& name = hull.options().name;
    if (!(mass > 0.0) || !std::isfinite(mass) || !centreOfGravity.allFinite()) {
        std::ostringstream message;
        message << "floating equilibrium of '" << name << "': the mass (" << mass
                << " kg) must be positive and the centre of gravity finite";
        throw std::invalid_argument(message.str());
    }
    const Scalar density = hull.options().waterDensity;
    const Scalar buoyancyLimit = density * hull.totalVolume();
    if (mass >= buoyancyLimit) {
        std::ostringstream message;
        message << "floating equilibrium of '" << name << "': the mass " << mass
                << " kg is not less than the buoyancy of the fully submerged hull ("
                << buoyancyLimit << " kg at " << density << " kg/m^3): it does not float";
        throw std::domain_error(message.str());
    }
    const BoundingBox& box = hull.boundingBox();
    const Scalar length = box.span().x();
    const Scalar depth = box.max.z() - hull.keelHeight();

    // Level draft with ρ∇ = m: Newton on the draft, kept inside a bisection bracket.
    Scalar low = 0.0;
    Scalar high = depth;
    Scalar draft = 0.5 * depth;
    for (int i = 0; i < 200 && high - low > 1e-15 * depth; ++i) {
        HydrostaticProperties h;
        try {
            h = hull.evaluate({draft, 0.0, options.heel});
        } catch (const std::domain_error&) {
            low = draft;  // nothing submerged yet
            draft = 0.5 * (low + high);
            continue;
        }
        const Scalar f = h.displacement - mass;
        (f > 0.0 ? high : low) = draft;
        const Scalar slope = density * h.waterplaneArea * h.waterplaneNormal.z();
        Scalar next = slope > 0.0 ? draft - f / slope : 0.5 * (low + high);
        if (!(next > low && next < high)) {
            next = 0.5 * (low + high);
        }
        if (std::abs(next - draft) <= 1e-14 * depth) {
            draft = next;
            break;
        }
        draft = next;
    }

    FloatingPosition position{draft, 0.0, options.heel};
    Residual current = residual(hull, position, mass, centreOfGravity, length);
    for (int iteration = 0; iteration <= options.maxIterations; ++iteration) {
        if (std::abs(current.value[0]) <= options.tolerance &&
            std::abs(current.value[1]) <= options.tolerance) {
            FloatingEquilibrium result;
            result.position = position;
            result.properties = current.properties;
            result.iterations = iteration;
            result.massResidual = current.properties.displacement - mass;
            result.trimmingLever = current.value[1] * length;
            return result;
        }
        if (iteration == options.maxIterations) {
            break;
        }
        const Eigen::Matrix2d j =
            jacobian(current.properties, density, mass, centreOfGravity, length);
        if (!(std::abs(j.determinant()) > 0.0)) {
            break;
        }
        const Eigen::Vector2d step = -j.partialPivLu().solve(current.value);
        Scalar alpha = 1.0;
        bool accepted = false;
        for (int halving = 0; halving < 30; ++halving, alpha *= 0.5) {
            const FloatingPosition trial{position.draft + alpha * step[0],
                                         position.trim + alpha * step[1], options.heel};
            if (!(std::abs(trial.trim) < 0.45 * std::numbers::pi)) {
                continue;
            }
            try {
                Residual next = residual(hull, trial, mass, centreOfGravity, length);
                if (next.value.norm() < current.value.norm()) {
                    position = trial;
                    current = std::move(next);
                    accepted = true;
                    break;
                }
            } catch (const std::domain_error&) {
                // Nothing submerged at the trial position: shorten the step.
            }
        }
        if (!accepted) {
            break;
        }
    }
    std::ostringstream message;
    message << "floating equilibrium of '" << name << "' (mass " << mass << " kg, G = ("
            << centreOfGravity.x() << ", " << centreOfGravity.y() << ", " << centreOfGravity.z()
            << ")) did not converge in " << options.maxIterations << " Newton iterations: at "
            << describe(position) << " the buoyancy differs from the weight by "
            << current.value[0] * mass << " kg and B lies " << current.value[1] * length
            << " m from the vertical through G";
    throw std::runtime_error(message.str());
}

}  // namespace keelson
