#include "solver/rigidBody/LinearSpringRestraint.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace keelson {

LinearSpringRestraint::LinearSpringRestraint(const LinearSpringSettings& s) : settings_(s)
{
    if (!s.anchor.allFinite() || !s.attachment.allFinite() || !std::isfinite(s.stiffness) ||
        !std::isfinite(s.damping) || !std::isfinite(s.restLength)) {
        throw std::invalid_argument("LinearSpringRestraint: the anchor, attachment, stiffness, "
                                    "damping and rest length must be finite numbers");
    }
    if (s.stiffness < 0 || s.damping < 0 || s.restLength < 0) {
        std::ostringstream m;
        m << "LinearSpringRestraint: stiffness, damping and rest length must be >= 0, got k = "
          << s.stiffness << " N/m, c = " << s.damping << " N s/m, L0 = " << s.restLength
          << " m";
        throw std::invalid_argument(m.str());
    }
}

RigidBodyLoad LinearSpringRestraint::load(const RigidBodyState& state) const
{
    const Vec3 arm = state.toEarth(settings_.attachment);
    const Vec3 d = state.position + arm - settings_.anchor;
    const Scalar length = d.norm();
    Vec3 force = Vec3::Zero();
    if (length > 0) {
        const Vec3 e = d / length;
        const Scalar extensionRate = state.pointVelocity(settings_.attachment).dot(e);
        force = -(settings_.stiffness * (length - settings_.restLength) +
                  settings_.damping * extensionRate) *
                e;
    } else if (settings_.restLength > 0 && settings_.stiffness > 0) {
        std::ostringstream m;
        m << "LinearSpringRestraint: the attachment point coincides with the anchor ("
          << settings_.anchor.transpose() << ") while the rest length is "
          << settings_.restLength << " m, so the direction of the spring force is undefined";
        throw std::runtime_error(m.str());
    }
    return {force, arm.cross(force)};
}

}  // namespace keelson
