#include "solver/rigidBody/RigidBody.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace keelson {

namespace {

bool finite(const RigidBodyState& s)
{
    return s.position.allFinite() && std::isfinite(s.orientation.eta()) &&
           s.orientation.epsilon().allFinite() && s.linearVelocity.allFinite() &&
           s.angularVelocity.allFinite();
}

}  // namespace

RigidBody::RigidBody(RigidBodyDynamics dynamics, const RigidBodyState& initialState,
                     const std::string& integratorName)
    : dynamics_(std::move(dynamics)), integrator_(makeRigidBodyIntegrator(integratorName))
{
    if (!finite(initialState)) {
        throw std::invalid_argument("RigidBody: the initial state contains a non-finite number");
    }
    RigidBodyState s = initialState;
    s.orientation = s.orientation.normalised();
    dynamics_.constraint().constrainVelocity(s);
    const Scalar violation = std::max((s.linearVelocity - initialState.linearVelocity).norm(),
                                      (s.angularVelocity - initialState.angularVelocity).norm());
    const Scalar scale =
        std::max(initialState.linearVelocity.norm(), initialState.angularVelocity.norm());
    if (violation > 1e-9 * scale) {
        std::ostringstream m;
        m << "RigidBody: the initial velocity (v1 = " << initialState.linearVelocity.transpose()
          << " m/s, v2 = " << initialState.angularVelocity.transpose()
          << " rad/s, body axes) moves constrained degrees of freedom ("
          << dynamics_.constraint().describe() << ")";
        throw std::invalid_argument(m.str());
    }
    start_.state = s;
    start_.acceleration = dynamics_.acceleration(s, start_.externalLoad);
    state_ = s;
    acceleration_ = start_.acceleration;
}

void RigidBody::requireNoStepInProgress(const char* what) const
{
    if (stepInProgress_) {
        throw std::logic_error(std::string("RigidBody::") + what +
                               " is not allowed between update() and commit()");
    }
}

void RigidBody::setAccelerationRelaxation(Scalar alpha)
{
    if (!(alpha > 0 && alpha <= 1)) {
        throw std::invalid_argument("RigidBody: the acceleration relaxation factor must be in "
                                    "(0, 1], got " +
                                    std::to_string(alpha));
    }
    relaxation_ = alpha;
}

void RigidBody::setExternalLoad(const RigidBodyLoad& load)
{
    requireNoStepInProgress("setExternalLoad");
    if (!load.force.allFinite() || !load.moment.allFinite()) {
        throw std::invalid_argument("RigidBody::setExternalLoad: the load is not finite");
    }
    start_.externalLoad = load;
    start_.acceleration = dynamics_.acceleration(start_.state, load);
    externalLoad_ = load;
    relaxedLoad_ = load;
    acceleration_ = start_.acceleration;
}

void RigidBody::addRestraint(std::shared_ptr<const RigidBodyRestraint> restraint)
{
    requireNoStepInProgress("addRestraint");
    dynamics_.addRestraint(std::move(restraint));
    start_.acceleration = dynamics_.acceleration(start_.state, start_.externalLoad);
    acceleration_ = start_.acceleration;
}

const RigidBodyState& RigidBody::update(const RigidBodyLoad& load, Scalar dt)
{
    if (!load.force.allFinite() || !load.moment.allFinite()) {
        std::ostringstream m;
        m << "RigidBody::update: the external load is not finite (F = " << load.force.transpose()
          << " N, M = " << load.moment.transpose() << " N m)";
        throw std::invalid_argument(m.str());
    }
    if (stepInProgress_ && dt != dt_) {
        std::ostringstream m;
        m << "RigidBody::update: dt = " << dt << " s differs from dt = " << dt_
          << " s of the earlier outer iterations of this time step";
        throw std::invalid_argument(m.str());
    }
    if (!stepInProgress_) relaxedLoad_ = start_.externalLoad;
    relaxedLoad_ = relaxation_ * load + (1 - relaxation_) * relaxedLoad_;
    state_ = integrator_->advance(dynamics_, start_, relaxedLoad_, dt);
    acceleration_ = dynamics_.acceleration(state_, relaxedLoad_);
    externalLoad_ = load;
    dt_ = dt;
    stepInProgress_ = true;
    return state_;
}

void RigidBody::commit()
{
    if (!stepInProgress_) {
        throw std::logic_error("RigidBody::commit: no update() since the last commit()");
    }
    start_ = {state_, relaxedLoad_, acceleration_};
    time_ += dt_;
    stepInProgress_ = false;
}

Vector6 RigidBody::constraintReaction() const
{
    return keelson::constraintReaction(dynamics_.properties(), state_,
                                       relaxedLoad_ + dynamics_.ownLoad(state_), acceleration_);
}

Vec3 RigidBody::translation() const
{
    return state_.position - state_.toEarth(properties().centreOfRotation());
}

Vec3 RigidBody::transformReferencePoint(const Vec3& referencePoint) const
{
    return state_.pointToEarth(referencePoint - properties().centreOfRotation());
}

Vec3 RigidBody::referencePointVelocity(const Vec3& referencePoint) const
{
    return state_.pointVelocity(referencePoint - properties().centreOfRotation());
}

std::vector<std::pair<std::string, Scalar>> RigidBody::monitorValues() const
{
    constexpr Scalar degrees = 180.0 / std::numbers::pi;
    const EulerAngles e = state_.eulerAngles();
    const Vec3& x = state_.position;
    const UnitQuaternion& q = state_.orientation;
    const Vec3& v = state_.linearVelocity;
    const Vec3& w = state_.angularVelocity;
    const Vec3& f = externalLoad_.force;
    const Vec3& m = externalLoad_.moment;
    return {{"x [m]", x.x()},
            {"y [m]", x.y()},
            {"z [m]", x.z()},
            {"roll [deg]", e.roll * degrees},
            {"pitch [deg]", e.pitch * degrees},
            {"yaw [deg]", e.yaw * degrees},
            {"eta [-]", q.eta()},
            {"eps1 [-]", q.eps1()},
            {"eps2 [-]", q.eps2()},
            {"eps3 [-]", q.eps3()},
            {"u [m/s]", v.x()},
            {"v [m/s]", v.y()},
            {"w [m/s]", v.z()},
            {"p [rad/s]", w.x()},
            {"q [rad/s]", w.y()},
            {"r [rad/s]", w.z()},
            {"Fx [N]", f.x()},
            {"Fy [N]", f.y()},
            {"Fz [N]", f.z()},
            {"Mx [N m]", m.x()},
            {"My [N m]", m.y()},
            {"Mz [N m]", m.z()}};
}

}  // namespace keelson
