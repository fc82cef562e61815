#pragma once
// A Hough-Ordway actuator disk in uniform inflow through a square channel with slip walls,
// run single-phase (water everywhere, no gravity) to a steady state with TwoPhasePimple,
// and the integrals that compare it with momentum theory (issue 7, verification and
// validation; ../shared/validation/analytic-checks.md). Shared by the CI verification test
// (coarse) and the validation test (resolved).
//
// Geometry (all lengths in tip radii R_P): the disk sits at the origin with its thrust on the
// ship along -x, so it pushes the water along +x, the inflow direction. The channel is
// [-upstream, downstream] x [-H, H]^2, meshed by 3 x 3 x 3 blocks: a uniform core of cell
// size h = (R_P - R_H) / cellsAcrossBlade around the disk and its slipstream
// (|y|, |z| < coreHalfWidth, x in [-coreUpstream, coreDownstream]), graded geometrically
// (at most `growth` per cell) towards the walls, the inlet and the outlet. Face planes lie at
// x = k h in the core, so the disk mid-plane x = 0 is a face plane.
//
// Momentum theory with blockage. With the channel section A_c and the disk area A = pi R_P^2
// (the hub included, as in C_T = T / (1/2 rho A U^2)), inviscid one-dimensional theory has a
// slipstream of far-wake speed u_w and area A_w and a bypass stream of speed u_b at the same
// far-wake pressure p_w:
//   continuity         u_w A_w + u_b (A_c - A_w) = U A_c
//   bypass Bernoulli   p_w - p_inf = 1/2 rho (U^2 - u_b^2)
//   disk (Bernoulli on either side of the disk, the jump T/A between)
//                      T = 1/2 rho A (u_w^2 - u_b^2)
//   axial momentum     T = rho (u_w^2 A_w + u_b^2 (A_c - A_w) - U^2 A_c) + (p_w - p_inf) A_c
// and the disk speed u_d = u_w A_w / A. As A / A_c -> 0 it returns u_b = U,
// u_d = U (1 + a), u_w = U (1 + 2a) with C_T = 4a(1 + a) (the form of analytic-checks.md).
// Same form as Garrett & Cummins (2007, J. Fluid Mech. 588) for a turbine, with the sign of
// the thrust reversed.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "solver/algorithms/TwoPhasePimple.h"
#include "solver/mesh/BlockMesher.h"
#include "solver/sources/ActuatorDisk.h"

namespace keelson::test {

struct ConfinedMomentumTheory {
    Scalar diskVelocity = 0;    // u_d
    Scalar wakeVelocity = 0;    // u_w
    Scalar bypassVelocity = 0;  // u_b
};

// Solves the four relations above for u_b: the momentum residual is -T as u_b -> U (no
// slipstream); the root is the first sign change below U (scanned, then bisected).
inline ConfinedMomentumTheory confinedMomentumTheory(Scalar thrustCoefficient, Scalar blockage,
                                                     Scalar inflowSpeed)
{
    if (!(thrustCoefficient > 0) || !(blockage > 0 && blockage < 1) || !(inflowSpeed > 0)) {
        throw std::invalid_argument("confinedMomentumTheory: need C_T > 0, 0 < A/A_c < 1, U > 0");
    }
    const Scalar U = inflowSpeed, A = 1.0, channel = A / blockage;
    const Scalar jump = thrustCoefficient * U * U;  // 2T/(rho A)
    auto wake = [&](Scalar ub) { return std::sqrt(ub * ub + jump); };
    auto wakeArea = [&](Scalar ub) { return channel * (U - ub) / (wake(ub) - ub); };
    auto residual = [&](Scalar ub) {
        const Scalar uw = wake(ub), aw = wakeArea(ub);
        const Scalar pressure = 0.5 * (U * U - ub * ub);
        return uw * uw * aw + ub * ub * (channel - aw) - U * U * channel + pressure * channel -
               0.5 * jump * A;
    };
    Scalar hi = U * (1 - 1e-15), lo = hi;
    const int scan = 100000;
    for (int i = 1; i <= scan && residual(lo) <= 0; ++i) {
        hi = lo;
        lo = U * (1 - Scalar(i) / scan);
    }
    if (!(residual(lo) > 0)) {
        throw std::runtime_error("confinedMomentumTheory: no bypass speed balances the momentum");
    }
    for (int i = 0; i < 200; ++i) {
        const Scalar mid = 0.5 * (lo + hi);
        (residual(mid) > 0 ? lo : hi) = mid;
    }
    const Scalar ub = 0.5 * (lo + hi);
    return {wake(ub) * wakeArea(ub) / A, wake(ub), ub};
}

// Unbounded flow (analytic-checks.md): a = (sqrt(1 + C_T) - 1) / 2.
inline ConfinedMomentumTheory unconfinedMomentumTheory(Scalar thrustCoefficient, Scalar inflowSpeed)
{
    const Scalar a = 0.5 * (std::sqrt(1 + thrustCoefficient) - 1);
    return {inflowSpeed * (1 + a), inflowSpeed * (1 + 2 * a), inflowSpeed};
}

struct ActuatorDiskChannelSpec {
    Scalar tipRadius = 0.1;       // R_P [m]
    Scalar hubRatio = 0.2;        // R_H / R_P
    int cellsAcrossBlade = 8;     // cells across R_P - R_H in the core
    int thicknessCells = 2;       // Delta in core cells
    Scalar halfWidth = 4.0;       // H / R_P
    Scalar coreHalfWidth = 1.25;  // / R_P
    Scalar upstream = 4.0;        // / R_P
    Scalar coreUpstream = 0.5;    // / R_P
    Scalar coreDownstream = 1.5;  // / R_P
    Scalar downstream = 8.0;      // / R_P
    Scalar growth = 1.2;          // largest ratio of neighbouring cell widths
    Scalar inflowSpeed = 1.0;     // U_inf [m/s]
    Scalar density = 1000.0;      // water [kg/m^3]
    Scalar viscosity = 1e-6;      // [m^2/s]
    Scalar thrustCoefficient = 0.5;
    Scalar torquePerThrustRadius = 0.2;  // Q / (T R_P) = 2 K_Q / K_T
    Scalar courantNumber = 2.0;          // pseudo-time step from U_inf (1 + 2a) / h
    int maxSteps = 600;
    Scalar steadyTolerance = 1e-5;  // max |U^{n+1} - U^n| / U_inf per step

    Scalar cellSize() const { return tipRadius * (1 - hubRatio) / cellsAcrossBlade; }
    Scalar diskArea() const { return std::numbers::pi * tipRadius * tipRadius; }
    Scalar thrust() const
    {
        return thrustCoefficient * 0.5 * density * diskArea() * inflowSpeed * inflowSpeed;
    }
    Scalar torque() const { return torquePerThrustRadius * thrust() * tipRadius; }
    Scalar blockage() const
    {
        const Scalar side = 2 * halfWidth * tipRadius;
        return diskArea() / (side * side);
    }
};

// Cells and simpleGrading of a block of `length` whose cell next to the core is `firstWidth`
// and whose widths grow by at most `growth` per cell (solved exactly for the length).
struct GradedEdge {
    Label cells = 1;
    Scalar expansion = 1;  // last / first, from the core outwards
};

inline GradedEdge gradedEdge(Scalar length, Scalar firstWidth, Scalar growth)
{
    auto sum = [&](Scalar r, Label n) {
        return std::abs(r - 1) < 1e-12 ? n * firstWidth
                                       : firstWidth * (std::pow(r, n) - 1) / (r - 1);
    };
    if (length <= firstWidth * 1.5) return {1, 1};
    Label n = 1;
    while (sum(growth, n) < length) ++n;
    if (n * firstWidth >= length) return {static_cast<Label>(std::lround(length / firstWidth)), 1};
    Scalar lo = 1, hi = growth;
    for (int i = 0; i < 100; ++i) {
        const Scalar mid = 0.5 * (lo + hi);
        (sum(mid, n) < length ? lo : hi) = mid;
    }
    return {n, std::pow(0.5 * (lo + hi), n - 1)};
}

struct ChannelMesh {
    PolyMesh mesh;
    Label inlet = -1, outlet = -1, walls = -1;
};

inline ChannelMesh actuatorDiskChannelMesh(const ActuatorDiskChannelSpec& s)
{
    const Scalar R = s.tipRadius, h = s.cellSize();
    // Core extents rounded to whole cells so that face planes fall on x = k h, y = k h.
    const Label nCore = 2 * static_cast<Label>(std::lround(s.coreHalfWidth * R / h));
    const Label nUp = static_cast<Label>(std::lround(s.coreUpstream * R / h));
    const Label nDown = static_cast<Label>(std::lround(s.coreDownstream * R / h));
    const Scalar c = 0.5 * nCore * h;
    const std::array<Scalar, 4> xs{-s.upstream * R, -nUp * h, nDown * h, s.downstream * R};
    const std::array<Scalar, 4> ys{-s.halfWidth * R, -c, c, s.halfWidth * R};
    if (!(xs[0] < xs[1] && xs[2] < xs[3] && ys[0] < ys[1])) {
        throw std::invalid_argument(
            "actuatorDiskChannelMesh: the core must lie inside the channel");
    }
    const GradedEdge inletSide = gradedEdge(xs[1] - xs[0], h, s.growth);
    const GradedEdge outletSide = gradedEdge(xs[3] - xs[2], h, s.growth);
    const GradedEdge wallSide = gradedEdge(ys[1] - ys[0], h, s.growth);
    // Per block index 0, 1, 2 along each direction: cells and last/first width ratio.
    const std::array<Label, 3> nx{inletSide.cells, nUp + nDown, outletSide.cells};
    const std::array<Scalar, 3> gx{1 / inletSide.expansion, 1, outletSide.expansion};
    const std::array<Label, 3> ny{wallSide.cells, nCore, wallSide.cells};
    const std::array<Scalar, 3> gy{1 / wallSide.expansion, 1, wallSide.expansion};

    BlockMeshDescription d;
    auto vertex = [](int i, int j, int k) { return static_cast<Label>(i + 4 * j + 16 * k); };
    for (int k = 0; k < 4; ++k) {
        for (int j = 0; j < 4; ++j) {
            for (int i = 0; i < 4; ++i) d.vertices.emplace_back(xs[i], ys[j], ys[k]);
        }
    }
    for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < 3; ++j) {
            for (int i = 0; i < 3; ++i) {
                d.blocks.push_back(
                    {{vertex(i, j, k), vertex(i + 1, j, k), vertex(i + 1, j + 1, k),
                      vertex(i, j + 1, k), vertex(i, j, k + 1), vertex(i + 1, j, k + 1),
                      vertex(i + 1, j + 1, k + 1), vertex(i, j + 1, k + 1)},
                     {nx[i], ny[j], ny[k]},
                     {gx[i], gy[j], gy[k]}});
            }
        }
    }
    BlockPatchDescription inlet{"inlet", PatchType::Patch, {}};
    BlockPatchDescription outlet{"outlet", PatchType::Patch, {}};
    BlockPatchDescription walls{"walls", PatchType::Wall, {}};
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
            inlet.faces.push_back({vertex(0, a, b), vertex(0, a + 1, b), vertex(0, a + 1, b + 1),
                                   vertex(0, a, b + 1)});
            outlet.faces.push_back({vertex(3, a, b), vertex(3, a + 1, b), vertex(3, a + 1, b + 1),
                                    vertex(3, a, b + 1)});
            for (int wall : {0, 3}) {
                walls.faces.push_back({vertex(a, wall, b), vertex(a + 1, wall, b),
                                       vertex(a + 1, wall, b + 1), vertex(a, wall, b + 1)});
                walls.faces.push_back({vertex(a, b, wall), vertex(a + 1, b, wall),
                                       vertex(a + 1, b + 1, wall), vertex(a, b + 1, wall)});
            }
        }
    }
    d.patches = {inlet, outlet, walls};
    ChannelMesh result{generateBlockMesh(d)};
    result.inlet = result.mesh.findPatch("inlet");
    result.outlet = result.mesh.findPatch("outlet");
    result.walls = result.mesh.findPatch("walls");
    return result;
}

inline ActuatorDisk channelDisk(const ActuatorDiskChannelSpec& s)
{
    // Thrust on the ship along -x: the disk pushes the water along +x, with the inflow.
    return ActuatorDisk({.centre = Vec3::Zero(),
                         .axis = -Vec3::UnitX(),
                         .rotation = RotationSense::RightHanded,
                         .hubRadius = s.hubRatio * s.tipRadius,
                         .tipRadius = s.tipRadius,
                         .thickness = s.thicknessCells * s.cellSize()});
}

struct SteadyRun {
    int steps = 0;
    Scalar finalChange = 0;  // max |U^{n+1} - U^n| / U_inf of the last step
    Scalar continuityError = 0;
    Scalar deltaT = 0;        // pseudo-time step [s]
    Scalar momentumRate = 0;  // d/dt of the axial momentum in the channel, last step [N]
    Scalar seconds = 0;
    bool converged = false;
};

// The case: mesh, disk forces and the flow model, run by runToSteadyState.
class ActuatorDiskChannel {
public:
    explicit ActuatorDiskChannel(const ActuatorDiskChannelSpec& spec)
        : spec_(spec), channel_(actuatorDiskChannelMesh(spec)), disk_(channelDisk(spec))
    {
        const PolyMesh& mesh = channel_.mesh;
        forces_ = disk_.distribute(mesh, spec.thrust(), spec.torque());
        const Vec3 u0(spec.inflowSpeed, 0, 0);
        VolScalarField alpha("alpha", mesh, 1.0);
        VolVectorField U("U", mesh, u0);
        VolScalarField p("p_rgh", mesh, 0.0);
        alpha.setCondition(channel_.inlet, std::make_unique<FixedValueCondition<Scalar>>(1.0));
        U.setCondition(channel_.inlet, std::make_unique<FixedValueCondition<Vec3>>(u0));
        p.setCondition(channel_.inlet,
                       std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
        alpha.setCondition(channel_.outlet, std::make_unique<ZeroGradientCondition<Scalar>>());
        U.setCondition(channel_.outlet, std::make_unique<ZeroGradientCondition<Vec3>>());
        p.setCondition(channel_.outlet, std::make_unique<FixedValueCondition<Scalar>>(0.0));
        alpha.setCondition(channel_.walls, std::make_unique<ZeroGradientCondition<Scalar>>());
        U.setCondition(channel_.walls, std::make_unique<SlipCondition>());
        p.setCondition(channel_.walls,
                       std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
        PimpleSettings settings;
        settings.nOuterCorrectors = 2;
        settings.nCorrectors = 2;
        settings.momentumPredictor = true;
        settings.pressure.tolerance = 1e-8;
        settings.pressureFinal.tolerance = 1e-9;
        settings.pressure.relTol = 0.01;
        const Scalar rho = spec.density;
        model_ = std::make_unique<TwoPhasePimple>(
            mesh, TwoPhaseMixture({rho, spec.viscosity}, {1, 1.48e-5}, 0.0), Vec3::Zero(), settings,
            std::move(alpha), std::move(U), std::move(p));
        model_->setMomentumSource([this](const TwoPhasePimple&) { return forces_; });
    }

    // The momentum source refers to this object's forces.
    ActuatorDiskChannel(const ActuatorDiskChannel&) = delete;
    ActuatorDiskChannel& operator=(const ActuatorDiskChannel&) = delete;

    const ActuatorDiskChannelSpec& spec() const { return spec_; }
    const PolyMesh& mesh() const { return channel_.mesh; }
    const ChannelMesh& channel() const { return channel_; }
    const ActuatorDisk& disk() const { return disk_; }
    const TwoPhasePimple& model() const { return *model_; }
    const VectorList& diskForces() const { return forces_; }

    // Pseudo-time marching with a fixed step until the largest velocity change per step is
    // below spec.steadyTolerance U_inf (or maxSteps).
    SteadyRun runToSteadyState(bool verbose)
    {
        const Scalar a = 0.5 * (std::sqrt(1 + spec_.thrustCoefficient) - 1);
        const Scalar deltaT =
            spec_.courantNumber * spec_.cellSize() / (spec_.inflowSpeed * (1 + 2 * a));
        SteadyRun run;
        run.deltaT = deltaT;
        const auto start = std::chrono::steady_clock::now();
        for (run.steps = 1; run.steps <= spec_.maxSteps; ++run.steps) {
            const VectorList before = model_->U().internal();
            const StepDiagnostics diag = model_->advance(deltaT);
            Scalar change = 0, momentumChange = 0;
            for (Label c = 0; c < mesh().nCells(); ++c) {
                const Vec3 du = model_->U()[c] - before[c];
                change = std::max(change, du.norm());
                momentumChange += spec_.density * mesh().cellVolumes()[c] * du.x();
            }
            run.momentumRate = momentumChange / deltaT;
            run.finalChange = change / spec_.inflowSpeed;
            run.continuityError = diag.continuityError;
            if (verbose && (run.steps % 25 == 0 || run.steps == 1)) {
                std::printf("  step %4d  max|dU|/U %.3e  continuity %.2e\n", run.steps,
                            run.finalChange, run.continuityError);
                std::fflush(stdout);
            }
            if (run.finalChange < spec_.steadyTolerance) {
                run.converged = true;
                break;
            }
        }
        run.steps = std::min(run.steps, spec_.maxSteps);
        run.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return run;
    }

private:
    ActuatorDiskChannelSpec spec_;
    ChannelMesh channel_;
    ActuatorDisk disk_;
    VectorList forces_;
    std::unique_ptr<TwoPhasePimple> model_;
};

// ---- Integrals over the channel's boundary and over cross-sections (face planes x = const).

// Axial momentum leaving through the boundary, sum of rho phi u_x + p S_x over every boundary
// face [N]. Slip walls carry neither flux nor axial pressure force; the viscous stress
// mu du_x/dx is zero at the zero-gradient outlet and acts on the inlet's faint upstream
// perturbation only, so it is left out. In a steady state the sum equals the axial force of
// the disk on the water.
inline Scalar boundaryMomentumOutflow(const TwoPhasePimple& model)
{
    const PolyMesh& mesh = model.mesh();
    const Scalar rho = model.mixture().fluid1().density;
    Scalar sum = 0;
    for (Label f = mesh.nInternalFaces(); f < mesh.nFaces(); ++f) {
        sum += rho * model.phi()[f] * model.U().boundaryValue(f).x() +
               model.pRgh().boundaryValue(f) * mesh.faceAreas()[f].x();
    }
    return sum;
}

// One cross-section: the internal faces of the face plane nearest to x, each split into
// m x m equal parts for the share of it inside a circle about the axis.
class CrossSection {
public:
    static constexpr int parts = 8;

    CrossSection(const TwoPhasePimple& model, Scalar x)
    {
        const PolyMesh& mesh = model.mesh();
        Scalar best = 1e300;
        for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
            const Vec3& S = mesh.faceAreas()[f];
            if (std::abs(S.x()) < (1 - 1e-9) * S.norm()) continue;
            const Scalar xf = mesh.faceCentres()[f].x();
            if (std::abs(xf - x) < std::abs(best - x) - 1e-12) best = xf;
        }
        x_ = best;
        const Scalar tolerance = 1e-9 * (1 + std::abs(best));
        const ScalarList& phi = model.phi();
        const VectorList uFaces = interpolateCells(mesh, model.U().internal());
        const ScalarList pFaces = interpolateCells(mesh, model.pRgh().internal());
        for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
            const Vec3& S = mesh.faceAreas()[f];
            if (std::abs(S.x()) < (1 - 1e-9) * S.norm()) continue;
            if (std::abs(mesh.faceCentres()[f].x() - x_) > tolerance) continue;
            Face face;
            const Scalar sign = S.x() > 0 ? 1 : -1;  // fluxes counted along +x
            face.flux = sign * phi[f];
            face.velocity = uFaces[f];
            face.area = std::abs(S.x());
            face.pressureForce = pFaces[f] * face.area;
            face.centre = mesh.faceCentres()[f];
            Scalar y0 = 1e300, y1 = -1e300, z0 = 1e300, z1 = -1e300;
            for (Label point : mesh.faces()[f]) {
                const Vec3& q = mesh.points()[point];
                y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
                z0 = std::min(z0, q.z()), z1 = std::max(z1, q.z());
            }
            for (int i = 0; i < parts; ++i) {
                for (int j = 0; j < parts; ++j) {
                    face.partRadii[i * parts + j] = std::hypot(y0 + (i + 0.5) * (y1 - y0) / parts,
                                                               z0 + (j + 0.5) * (z1 - z0) / parts);
                }
            }
            faces_.push_back(face);
        }
        if (faces_.empty()) throw std::runtime_error("CrossSection: no face plane found");
    }

    Scalar x() const { return x_; }
    Label nFaces() const { return static_cast<Label>(faces_.size()); }

    // Volume flux through the circle of radius r about the axis [m^3/s].
    Scalar fluxInside(Scalar radius) const
    {
        return integrateInside(radius, [](const Face& f) { return f.flux; });
    }
    // Radius of the circle that carries the volume flux `flux`: the slipstream boundary of
    // an axisymmetric flow (a stream surface), found by bisection.
    Scalar streamtubeRadius(Scalar flux, Scalar maxRadius) const
    {
        Scalar lo = 0, hi = maxRadius;
        for (int i = 0; i < 60; ++i) {
            const Scalar mid = 0.5 * (lo + hi);
            (fluxInside(mid) < flux ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    }
    // Mass-weighted axial velocity inside the circle, (integral u_x dQ) / (integral dQ):
    // the momentum flux over the mass flux [m/s].
    Scalar massWeightedVelocity(Scalar radius) const
    {
        return integrateInside(radius, [](const Face& f) { return f.flux * f.velocity.x(); }) /
               fluxInside(radius);
    }
    // Over the whole section: axial momentum flux plus pressure force, rho u_x dQ + p dA [N].
    Scalar momentumFlux(Scalar rho) const
    {
        Scalar sum = 0;
        for (const Face& f : faces_) sum += rho * f.flux * f.velocity.x() + f.pressureForce;
        return sum;
    }
    // Over the whole section: flux of angular momentum about the x axis,
    // rho (y u_z - z u_y) dQ [N m].
    Scalar angularMomentumFlux(Scalar rho) const
    {
        Scalar sum = 0;
        for (const Face& f : faces_) {
            sum += rho * f.flux * (f.centre.y() * f.velocity.z() - f.centre.z() * f.velocity.y());
        }
        return sum;
    }
    // Mean pressure inside the circle and outside it [Pa].
    std::array<Scalar, 2> meanPressureInsideOutside(Scalar radius) const
    {
        std::array<Scalar, 2> force{0, 0}, area{0, 0};
        for (const Face& f : faces_) {
            const Scalar share = insideShare(f, radius);
            force[0] += share * f.pressureForce;
            force[1] += (1 - share) * f.pressureForce;
            area[0] += share * f.area;
            area[1] += (1 - share) * f.area;
        }
        return {force[0] / area[0], force[1] / area[1]};
    }

private:
    struct Face {
        Scalar flux = 0, pressureForce = 0, area = 0;
        Vec3 velocity = Vec3::Zero(), centre = Vec3::Zero();
        std::array<Scalar, parts * parts> partRadii{};
    };

    static Scalar insideShare(const Face& f, Scalar radius)
    {
        int inside = 0;
        for (Scalar r : f.partRadii) inside += r < radius;
        return Scalar(inside) / (parts * parts);
    }
    template <class Quantity>
    Scalar integrateInside(Scalar radius, Quantity quantity) const
    {
        Scalar sum = 0;
        for (const Face& f : faces_) {
            const Scalar share = insideShare(f, radius);
            if (share > 0) sum += share * quantity(f);
        }
        return sum;
    }

    Scalar x_ = 0;
    std::vector<Face> faces_;
};

// ---- The figures compared with momentum theory.

struct WakeStation {
    Scalar x = 0;                    // face plane [m]
    Scalar streamtubeRadius = 0;     // circle carrying the disk's volume flux [m]
    Scalar velocity = 0;             // mass-weighted u_x in it [m/s]
    Scalar angularMomentumFlux = 0;  // whole section [N m]
    Scalar axialMomentum = 0;        // rho u_x dQ + p dA over the whole section [N]
    Scalar slipstreamPressure = 0, bypassPressure = 0;  // mean p inside / outside [Pa]
};

struct DiskFlowFigures {
    Scalar thrust = 0, torque = 0;       // prescribed T, Q
    Scalar depositedAxialForce = 0;      // sum of the cell forces along +x [N]
    Scalar depositedTorque = 0;          // sum of (r_c x F_c)_x [N m]
    Scalar boundaryMomentumOutflow = 0;  // over the channel's boundary [N]
    Scalar diskVelocity = 0;             // volume flux through r < R_P at x = 0 / A
    Scalar diskFlux = 0;                 // [m^3/s]
    std::vector<WakeStation> wake;
    ConfinedMomentumTheory theory, unconfined;  // blockage of the channel, and A / A_c -> 0
};

// Disk speed: the volume flux through the disk circle r < R_P in the disk mid-plane over
// A = pi R_P^2, the speed of one-dimensional theory (mass conservation through the disk).
// Wake speed: in each section the streamtube that carries that same flux (the slipstream of
// the disk; a circle, as the flow is nearly axisymmetric), and in it the mass-weighted
// axial speed (momentum flux over mass flux). With these means the slipstream's momentum
// gain is exactly rho A u_d (u_w - U) for any radial loading, as in the one-dimensional
// theory; what the non-uniform Hough-Ordway loading changes is only the energy relation
// u_d = (U + u_w)/2. Annulus-by-annulus momentum theory, with the local a of the local
// loading (concave in it), puts that change at -0.13 % (C_T = 0.5) and -0.33 % (C_T = 1) on
// u_d and +0.02 %, +0.10 % on the mass-weighted u_w: well inside the 5 %.
inline DiskFlowFigures measureDiskFlow(const ActuatorDiskChannel& c,
                                       const std::vector<Scalar>& wakeStations)
{
    const ActuatorDiskChannelSpec& s = c.spec();
    const TwoPhasePimple& model = c.model();
    const PolyMesh& mesh = c.mesh();
    DiskFlowFigures out;
    out.thrust = s.thrust();
    out.torque = s.torque();
    for (Label cell = 0; cell < mesh.nCells(); ++cell) {
        const Vec3& F = c.diskForces()[cell];
        const Vec3& r = mesh.cellCentres()[cell];
        out.depositedAxialForce += F.x();
        out.depositedTorque += r.y() * F.z() - r.z() * F.y();
    }
    out.boundaryMomentumOutflow = boundaryMomentumOutflow(model);
    const Scalar rho = s.density;
    const CrossSection disk(model, 0.0);
    out.diskFlux = disk.fluxInside(s.tipRadius);
    out.diskVelocity = out.diskFlux / s.diskArea();
    for (Scalar x : wakeStations) {
        const CrossSection section(model, x);
        WakeStation w;
        w.x = section.x();
        w.streamtubeRadius = section.streamtubeRadius(out.diskFlux, 2 * s.tipRadius);
        w.velocity = section.massWeightedVelocity(w.streamtubeRadius);
        w.angularMomentumFlux = section.angularMomentumFlux(rho);
        w.axialMomentum = section.momentumFlux(rho);
        const auto pressure = section.meanPressureInsideOutside(w.streamtubeRadius);
        w.slipstreamPressure = pressure[0];
        w.bypassPressure = pressure[1];
        out.wake.push_back(w);
    }
    out.theory = confinedMomentumTheory(s.thrustCoefficient, s.blockage(), s.inflowSpeed);
    out.unconfined = unconfinedMomentumTheory(s.thrustCoefficient, s.inflowSpeed);
    return out;
}

inline void printDiskFlowFigures(const ActuatorDiskChannel& c, const SteadyRun& run,
                                 const DiskFlowFigures& f)
{
    const ActuatorDiskChannelSpec& s = c.spec();
    const Scalar U = s.inflowSpeed;
    std::printf(
        "actuator disk channel: C_T %.2f, Q/(T R_P) %.2f, %d cells (%d across R_P - R_H, "
        "h = %.4f m = R_P/%.2f, Delta = %d cells), channel %.1f R_P square (A/A_c = %.4f), "
        "%.1f R_P up, %.1f R_P down\n",
        s.thrustCoefficient, s.torquePerThrustRadius, c.mesh().nCells(), s.cellsAcrossBlade,
        s.cellSize(), s.tipRadius / s.cellSize(), s.thicknessCells, 2 * s.halfWidth, s.blockage(),
        s.upstream, s.downstream);
    std::printf(
        "  run: %d steps of %.4f s (Co %.2f), %s, last max|dU|/U %.2e (tolerance %.1e), "
        "continuity %.2e, %.1f s\n",
        run.steps, run.deltaT, s.courantNumber, run.converged ? "steady" : "NOT converged",
        run.finalChange, s.steadyTolerance, run.continuityError, run.seconds);
    std::printf(
        "  T %.5f N, deposited %.5f N; Q %.6f N m, deposited (cell-centre arms) "
        "%.6f N m\n",
        f.thrust, f.depositedAxialForce, f.torque, f.depositedTorque);
    std::printf(
        "  momentum out - in + pressure over the channel boundary %.5f N: "
        "%+.4f %% of T (momentum still changing at %.2e N)\n",
        f.boundaryMomentumOutflow, 100 * (f.boundaryMomentumOutflow / f.thrust - 1),
        run.momentumRate);
    std::printf("  theory u_d/U %.4f (unconfined %.4f), u_w/U %.4f (%.4f), u_b/U %.4f\n",
                f.theory.diskVelocity / U, f.unconfined.diskVelocity / U, f.theory.wakeVelocity / U,
                f.unconfined.wakeVelocity / U, f.theory.bypassVelocity / U);
    std::printf("  disk: u_d/U %.4f, %+.2f %% from theory (%+.2f %% unconfined)\n",
                f.diskVelocity / U, 100 * (f.diskVelocity / f.theory.diskVelocity - 1),
                100 * (f.diskVelocity / f.unconfined.diskVelocity - 1));
    const CrossSection inlet(c.model(), -s.upstream * s.tipRadius);
    for (const WakeStation& w : f.wake) {
        std::printf(
            "  x = %5.2f R_P: r_tube %.3f R_P, u_w/U %.4f (%+.2f %%, %+.2f %% "
            "unconfined), p slip/bypass %.2f/%.2f Pa, angular momentum %.6f N m "
            "(%+.2f %% of Q), momentum balance to here %+.3f %% of T\n",
            w.x / s.tipRadius, w.streamtubeRadius / s.tipRadius, w.velocity / U,
            100 * (w.velocity / f.theory.wakeVelocity - 1),
            100 * (w.velocity / f.unconfined.wakeVelocity - 1), w.slipstreamPressure,
            w.bypassPressure, w.angularMomentumFlux,
            100 * (std::abs(w.angularMomentumFlux) / f.torque - 1),
            100 * ((w.axialMomentum - inlet.momentumFlux(s.density)) / f.thrust - 1));
    }
    std::fflush(stdout);
}

}  // namespace keelson::test
