#pragma once
// Boundary conditions of cell-centred fields on one patch.
//
// Every condition is expressed per boundary face as an affine map from the owner-cell
// value φ_P to the face value:  φ_b = a ∘ φ_P + b  (a, b component-wise for vectors).
// The face-normal gradient then follows as snGrad = (φ_b − φ_P) / (d·n), which holds
// for value conditions and, with a = 1, b = g (d·n), for gradient conditions too. The
// matrix operators take a and b as the implicit and explicit boundary coefficients.

#include <memory>
#include <string>

#include "solver/core/Types.h"

namespace keelson {

class PolyMesh;
struct Patch;

// What a condition may need to know about the rest of the solution when it updates.
struct BoundaryContext {
    const ScalarList* faceFlux = nullptr;          // volumetric flux φ on every face [m³/s]
    const VectorList* velocityBoundary = nullptr;  // U on boundary faces (nBoundaryFaces)
    const ScalarList* densityBoundary = nullptr;   // ρ on boundary faces [kg/m³]
    const ScalarList* meshFlux = nullptr;          // flux of the moving faces [m³/s], or none
};

template <class T>
struct BoundaryCoefficients {
    std::vector<T> internal;  // a: multiplies the owner value
    std::vector<T> boundary;  // b: explicit part
};

template <class T>
class BoundaryCondition {
public:
    virtual ~BoundaryCondition() = default;
    virtual std::string type() const = 0;
    // Recomputes the coefficients of every face of the patch from the current internal
    // field and context. `coeffs` is indexed by face − patch.start.
    virtual void update(const PolyMesh& mesh, const Patch& patch, const std::vector<T>& internal,
                        const BoundaryContext& context, BoundaryCoefficients<T>& coeffs) = 0;
    // True when the condition fixes the value (a Dirichlet condition); used to decide
    // whether a pressure equation needs a reference level.
    virtual bool fixesValue() const { return false; }
    // Empty patches take no part in the discretisation.
    virtual bool isEmpty() const { return false; }
    virtual std::unique_ptr<BoundaryCondition<T>> clone() const = 0;
};

template <class T>
using BoundaryConditionPtr = std::unique_ptr<BoundaryCondition<T>>;

// --- conditions for any field -------------------------------------------------------------

template <class T>
class FixedValueCondition final : public BoundaryCondition<T> {
public:
    explicit FixedValueCondition(T value) : value_(value) {}
    std::string type() const override { return "fixedValue"; }
    void update(const PolyMesh&, const Patch& patch, const std::vector<T>&,
                const BoundaryContext&, BoundaryCoefficients<T>& coeffs) override;
    bool fixesValue() const override { return true; }
    std::unique_ptr<BoundaryCondition<T>> clone() const override
    {
        return std::make_unique<FixedValueCondition>(*this);
    }
    void setValue(T value) { value_ = value; }

private:
    T value_;
};

template <class T>
class ZeroGradientCondition final : public BoundaryCondition<T> {
public:
    std::string type() const override { return "zeroGradient"; }
    void update(const PolyMesh&, const Patch& patch, const std::vector<T>&,
                const BoundaryContext&, BoundaryCoefficients<T>& coeffs) override;
    std::unique_ptr<BoundaryCondition<T>> clone() const override
    {
        return std::make_unique<ZeroGradientCondition>(*this);
    }
};

// Value for inflow (φ < 0), zero gradient for outflow.
template <class T>
class InletOutletCondition final : public BoundaryCondition<T> {
public:
    explicit InletOutletCondition(T inletValue) : inletValue_(inletValue) {}
    std::string type() const override { return "inletOutlet"; }
    void update(const PolyMesh&, const Patch& patch, const std::vector<T>&,
                const BoundaryContext& context, BoundaryCoefficients<T>& coeffs) override;
    std::unique_ptr<BoundaryCondition<T>> clone() const override
    {
        return std::make_unique<InletOutletCondition>(*this);
    }

private:
    T inletValue_;
};

template <class T>
class EmptyCondition final : public BoundaryCondition<T> {
public:
    std::string type() const override { return "empty"; }
    void update(const PolyMesh&, const Patch& patch, const std::vector<T>&,
                const BoundaryContext&, BoundaryCoefficients<T>& coeffs) override;
    bool isEmpty() const override { return true; }
    std::unique_ptr<BoundaryCondition<T>> clone() const override
    {
        return std::make_unique<EmptyCondition>(*this);
    }
};

// A side of an axisymmetric wedge (AxisymmetricWedge.h). An axisymmetric field has the same
// cylindrical components (u_r, u_θ, u_z) at every angle, so its value on a side face at
// θ = ±β (β = angle/2) is the owner's value (at the centre plane, θ = 0) rotated about the
// axis by ±β: φ_b = φ_P for a scalar (zero gradient), U_b = R U_P for a vector, with R the
// rotation of wedgeSideRotation (OpenFOAM's wedge does the same).
//   Against symmetry (U_b = (I − n n) U_P), at the side θ = +β with n = e_θ(β):
//   - the meridian components: R (u_r e_r(0) + u_z e_z) = u_r e_r(β) + u_z e_z, and the
//     projection gives u_r cos β e_r(β) + u_z e_z: equal up to 1 − cos β = 2.4e-4 of u_r
//     at 5 degrees. Both give the viscous face gradient (U_b − U_P) δ ≈ (u_r / r) n on
//     each side (d·n = r sin β), whose sum over the two sides is the −μ u_r / r² term of
//     the radial momentum equation, and neither lets the meridian flow through a side.
//   - the swirl u_θ e_θ(0): the rotation keeps it, u_θ e_θ(β) = u_θ n, which crosses the
//     sides (in through one, out through the other) and so carries the centrifugal term
//     −ρ u_θ² / r through the convection; the projection would remove it (u_θ sin² β is all
//     it keeps): symmetry is not a wedge condition for swirling flow.
// Hence the rotation here, and the pressure equation rotates HbyA on wedge sides the same
// way (TwoPhasePimple), so no flux crosses them unless the flow swirls.
template <class T>
class WedgeCondition final : public BoundaryCondition<T> {
public:
    std::string type() const override { return "wedge"; }
    void update(const PolyMesh& mesh, const Patch& patch, const std::vector<T>& internal,
                const BoundaryContext&, BoundaryCoefficients<T>& coeffs) override;
    std::unique_ptr<BoundaryCondition<T>> clone() const override
    {
        return std::make_unique<WedgeCondition>(*this);
    }
};

template <>
void WedgeCondition<Scalar>::update(const PolyMesh&, const Patch&, const ScalarList&,
                                    const BoundaryContext&, BoundaryCoefficients<Scalar>&);
template <>
void WedgeCondition<Vec3>::update(const PolyMesh&, const Patch&, const VectorList&,
                                  const BoundaryContext&, BoundaryCoefficients<Vec3>&);

// The rotation about the wedge's axis that carries its centre plane onto the plane of a
// side face with outward unit normal n: the centre plane's normal n_c is the coordinate
// axis nearest to n, signed like it (OpenFOAM's wedge makes the same assumption: the
// centre plane is a coordinate plane and the wedge angle is small), and R is the smallest
// rotation taking n_c to n (about n_c × n, which is the wedge's axis).
Tensor3 wedgeSideRotation(const Vec3& faceNormal);

// --- scalar conditions ----------------------------------------------------------------------

// Prescribed normal gradient; fixedFluxPressure is this with the gradient set each
// pressure corrector so that the boundary flux equals the prescribed velocity's flux.
class FixedGradientCondition final : public BoundaryCondition<Scalar> {
public:
    explicit FixedGradientCondition(std::string typeName = "fixedGradient")
        : typeName_(std::move(typeName)) {}
    std::string type() const override { return typeName_; }
    void update(const PolyMesh& mesh, const Patch& patch, const ScalarList& internal,
                const BoundaryContext&, BoundaryCoefficients<Scalar>& coeffs) override;
    std::unique_ptr<BoundaryCondition<Scalar>> clone() const override
    {
        return std::make_unique<FixedGradientCondition>(*this);
    }
    // Gradient per patch face [field unit / m].
    ScalarList& gradient() { return gradient_; }

private:
    std::string typeName_;
    ScalarList gradient_;
};

// Total pressure p0 at an opening: p = p0 for outflow, p = p0 − ½ ρ|U|² for inflow.
class TotalPressureCondition final : public BoundaryCondition<Scalar> {
public:
    explicit TotalPressureCondition(Scalar p0) : p0_(p0) {}
    std::string type() const override { return "totalPressure"; }
    void update(const PolyMesh& mesh, const Patch& patch, const ScalarList&,
                const BoundaryContext& context, BoundaryCoefficients<Scalar>& coeffs) override;
    bool fixesValue() const override { return true; }
    std::unique_ptr<BoundaryCondition<Scalar>> clone() const override
    {
        return std::make_unique<TotalPressureCondition>(*this);
    }

private:
    Scalar p0_;
};

// --- vector conditions ----------------------------------------------------------------------

// Zero normal component, zero-gradient tangential components (slip walls and symmetry
// planes for vectors).
class SlipCondition final : public BoundaryCondition<Vec3> {
public:
    explicit SlipCondition(std::string typeName = "slip") : typeName_(std::move(typeName)) {}
    std::string type() const override { return typeName_; }
    void update(const PolyMesh& mesh, const Patch& patch, const VectorList& internal,
                const BoundaryContext&, BoundaryCoefficients<Vec3>& coeffs) override;
    std::unique_ptr<BoundaryCondition<Vec3>> clone() const override
    {
        return std::make_unique<SlipCondition>(*this);
    }

private:
    std::string typeName_;
};

// Zero gradient for outflow; for inflow the velocity is normal to the patch with the
// normal component from the cell (the opening of a free-surface tank).
class PressureInletOutletVelocityCondition final : public BoundaryCondition<Vec3> {
public:
    std::string type() const override { return "pressureInletOutletVelocity"; }
    void update(const PolyMesh& mesh, const Patch& patch, const VectorList& internal,
                const BoundaryContext& context, BoundaryCoefficients<Vec3>& coeffs) override;
    std::unique_ptr<BoundaryCondition<Vec3>> clone() const override
    {
        return std::make_unique<PressureInletOutletVelocityCondition>(*this);
    }
};

// Velocity of a moving wall given per face (set by mesh motion); no-slip when at rest.
// On a moving mesh the normal component is replaced by the face's own flux, φ_mesh/|S|,
// so that no fluid crosses the wall relative to it (the swept volume and the wall
// velocity differ by the change of the motion within the step).
class MovingWallVelocityCondition final : public BoundaryCondition<Vec3> {
public:
    std::string type() const override { return "movingWallVelocity"; }
    void update(const PolyMesh& mesh, const Patch& patch, const VectorList&,
                const BoundaryContext& context, BoundaryCoefficients<Vec3>& coeffs) override;
    bool fixesValue() const override { return true; }
    std::unique_ptr<BoundaryCondition<Vec3>> clone() const override
    {
        return std::make_unique<MovingWallVelocityCondition>(*this);
    }
    VectorList& wallVelocity() { return wallVelocity_; }

private:
    VectorList wallVelocity_;
};

// Component-wise helpers so one template serves scalars and vectors.
inline Scalar one(Scalar) { return 1.0; }
inline Vec3 one(const Vec3&) { return Vec3::Ones(); }
inline Scalar zero(Scalar) { return 0.0; }
inline Vec3 zero(const Vec3&) { return Vec3::Zero(); }
template <class T>
T zeroValue() { return zero(T{}); }
template <>
inline Vec3 zeroValue<Vec3>() { return Vec3::Zero(); }
template <class T>
T oneValue() { return one(T{}); }
template <>
inline Vec3 oneValue<Vec3>() { return Vec3::Ones(); }

}  // namespace keelson
