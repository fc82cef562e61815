#include "solver/algorithms/TwoPhasePimple.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "solver/core/ParallelLoops.h"
#include "solver/finiteVolume/ImplicitOperators.h"
#include "solver/mesh/CellFaceGather.h"

namespace keelson {

namespace {

// Face-normal gradient δ(φ_N − φ_P) on internal face f, δ_b(φ_b − φ_P) on a boundary face.
Scalar faceNormalGradient(const PolyMesh& mesh, const ScalarList& cells, const ScalarList& boundary,
                          Label f)
{
    const Label nInternal = mesh.nInternalFaces();
    const Scalar other = f < nInternal ? cells[mesh.neighbour()[f]] : boundary[f - nInternal];
    return mesh.deltaCoeffs()[f] * (other - cells[mesh.owner()[f]]);
}

// On every face, into g, resized to the faces (a list kept from step to step needs no
// zeroing).
void snGrad(const PolyMesh& mesh, const ScalarList& cells, const ScalarList& boundary,
            ScalarList& g)
{
    g.resize(mesh.nFacesWithValues());
    parallelForFaces(mesh.nInternalFaces(), mesh.nFacesWithValues(),
                     [&](Label f) { g[f] = faceNormalGradient(mesh, cells, boundary, f); });
}

ScalarList snGrad(const PolyMesh& mesh, const ScalarList& cells, const ScalarList& boundary)
{
    ScalarList g;
    snGrad(mesh, cells, boundary, g);
    return g;
}

}  // namespace

TwoPhasePimple::TwoPhasePimple(const PolyMesh& mesh, TwoPhaseMixture mixture, Vec3 gravity,
                               PimpleSettings settings, VolScalarField alpha, VolVectorField U,
                               VolScalarField pRgh)
    : mesh_(mesh),
      mixture_(std::move(mixture)),
      gravity_(std::move(gravity)),
      settings_(std::move(settings)),
      alpha_(std::move(alpha)),
      U_(std::move(U)),
      pRgh_(std::move(pRgh))
{
    updateGeometryTerms();

    phi_.assign(mesh_.nFacesWithValues(), 0.0);
    updateVelocityBoundary();
    phi_ = faceFlux(U_);
    BoundaryContext alphaContext;
    alphaContext.faceFlux = &phi_;
    alpha_.correctBoundaryConditions(alphaContext);
    updateMixture();
    rhoPhi_.resize(mesh_.nFacesWithValues());
    const ScalarList rhoFaces = interpolateCells(mesh_, rho_);
    for (Label f = 0; f < mesh_.nFacesWithValues(); ++f) rhoPhi_[f] = rhoFaces[f] * phi_[f];
    updatePressureBoundary();
    p_.resize(mesh_.nCells());
    for (Label c = 0; c < mesh_.nCells(); ++c) p_[c] = pRgh_[c] + rho_[c] * gh_[c];
}

void TwoPhasePimple::updateGeometryTerms()
{
    // On an orthogonal mesh the correction vectors vanish and the explicit
    // non-orthogonal parts (gradients each corrector) can be skipped.
    nonOrthogonal_ = false;
    for (const Vec3& k : mesh_.nonOrthCorrectionVectors()) {
        if (k.squaredNorm() > 1e-20) nonOrthogonal_ = true;
    }
    const Vec3& x0 = settings_.hydrostaticReference;
    gh_.resize(mesh_.nCells());
    parallelFor(mesh_.nCells(),
                [&](Label c) { gh_[c] = gravity_.dot(mesh_.cellCentres()[c] - x0); });
    ghf_.resize(mesh_.nFacesWithValues());
    parallelForFaces(mesh_.nInternalFaces(), mesh_.nFacesWithValues(),
                     [&](Label f) { ghf_[f] = gravity_.dot(mesh_.faceCentres()[f] - x0); });
}

ScalarList TwoPhasePimple::densityGradientNormal() const
{
    ScalarList g;
    densityGradientNormal(g);
    return g;
}

void TwoPhasePimple::densityGradientNormal(ScalarList& g) const
{
    snGrad(mesh_, rho_, rhoBoundary_, g);
    if (!(settings_.laplacianCorrected && nonOrthogonal_)) return;
    // The same non-orthogonal correction as the p_rgh Laplacian's, so that buoyancy and
    // pressure gradient are differenced alike on every face: ρ = ρ₂ + (ρ₁ − ρ₂) α.
    const Scalar drho = mixture_.fluid1().density - mixture_.fluid2().density;
    const VectorList gradAlphaFaces = interpolateCells(mesh_, gradient(alpha_));
    const auto& k = mesh_.nonOrthCorrectionVectors();
    parallelFor(mesh_.nInternalFaces(),
                [&](Label f) { g[f] += drho * k[f].dot(gradAlphaFaces[f]); });
}

ScalarList TwoPhasePimple::relativeFlux() const
{
    if (meshFlux_.empty()) return phi_;
    ScalarList relative(phi_.size());
    parallelFor(static_cast<Label>(relative.size()),
                [&](Label f) { relative[f] = phi_[f] - meshFlux_[f]; });
    return relative;
}

void TwoPhasePimple::moveMesh(Scalar deltaT, int outerCorrector)
{
    const bool backward = settings_.ddtScheme == "backward" && stepsTaken_ > 0;
    const bool firstMove = outerCorrector == 0;
    if (firstMove) {
        volumesOldOld_ =
            stepsTaken_ > 0 && !volumesOld_.empty() ? volumesOld_ : mesh_.cellVolumes();
        volumesOld_ = mesh_.cellVolumes();
        sweptThisStep_.assign(mesh_.nFacesWithValues(), 0.0);
    }
    const VectorList areasBefore = mesh_.faceAreas();
    const ScalarList swept = meshMover_(deltaT, outerCorrector);
    if (static_cast<Label>(swept.size()) != mesh_.nFaces() ||
        mesh_.nCells() != static_cast<Label>(volumesOld_.size())) {
        std::ostringstream s;
        s << "mesh motion returned " << swept.size() << " swept volumes for " << mesh_.nFaces()
          << " faces (the topology must not change)";
        throw std::runtime_error(s.str());
    }
    // Moves within a step add up: each is exact for its increment, so their sum is the
    // volume swept from the start of the step to the latest position.
    parallelForFaces(mesh_.nInternalFaces(), mesh_.nFacesWithValues(),
                     [&](Label f) { sweptThisStep_[f] += swept[f]; });
    // Space conservation: Σ φ_mesh Δt over a cell's faces equals the change of its volume
    // as the time scheme differentiates it. α (always Euler) and the walls use the swept
    // volume over the step; the backward momentum derivative needs
    // c V − c0 V⁰ + c00 V⁰⁰ = c (V − V⁰) − c00 (V⁰ − V⁰⁰), so its convecting flux carries
    // the difference of the two mesh fluxes.
    meshFlux_.resize(mesh_.nFacesWithValues());
    parallelForFaces(mesh_.nInternalFaces(), mesh_.nFacesWithValues(),
                     [&](Label f) { meshFlux_[f] = sweptThisStep_[f] / deltaT; });
    backwardMeshFluxCorrection_.clear();
    if (backward && sweptOld_.size() == sweptThisStep_.size()) {
        const auto coeffs = backwardCoefficients(deltaT, deltaTOld_);
        backwardMeshFluxCorrection_.resize(mesh_.nFacesWithValues());
        parallelForFaces(mesh_.nInternalFaces(), mesh_.nFacesWithValues(), [&](Label f) {
            backwardMeshFluxCorrection_[f] =
                ((coeffs.c - 1.0) * sweptThisStep_[f] - coeffs.c00 * sweptOld_[f]) / deltaT;
        });
    }
    updateGeometryTerms();
    // The fluxes keep their part that differs from the interpolated velocity (the time
    // coupling remembers it) while their U_f·S part turns with the faces.
    const auto& S = mesh_.faceAreas();
    auto turnWithFaces = [&](ScalarList& flux, const VectorList& cells) {
        const VectorList faces = interpolateCells(mesh_, cells);
        parallelForFaces(mesh_.nInternalFaces(), mesh_.nFacesWithValues(), [&](Label f) {
            const Vec3& uf = f < mesh_.nInternalFaces() ? faces[f] : U_.boundaryValue(f);
            flux[f] += uf.dot(S[f] - areasBefore[f]);
        });
    };
    turnWithFaces(phiOld_, UOld_);
    if (firstMove) {
        phi_ = phiOld_;
    } else {
        turnWithFaces(phi_, U_.internal());
    }
}

void TwoPhasePimple::setWallVelocity(Label patch, const VectorList& faceVelocities)
{
    if (patch < 0 || patch >= static_cast<Label>(mesh_.patches().size())) {
        throw std::invalid_argument("setWallVelocity: no patch " + std::to_string(patch));
    }
    const Patch& p = mesh_.patches()[patch];
    auto* wall = dynamic_cast<MovingWallVelocityCondition*>(U_.condition(patch));
    if (!wall) {
        throw std::invalid_argument("patch '" + p.name + "' has U condition '" +
                                    U_.condition(patch)->type() +
                                    "', not movingWallVelocity, so its velocity cannot be set");
    }
    if (static_cast<Label>(faceVelocities.size()) != p.size) {
        throw std::invalid_argument("patch '" + p.name +
                                    "': " + std::to_string(faceVelocities.size()) +
                                    " wall velocities for " + std::to_string(p.size) + " faces");
    }
    wall->wallVelocity() = faceVelocities;
    updateVelocityBoundary();
}

void TwoPhasePimple::solveHydrostaticPressure()
{
    const auto& magS = mesh_.faceAreaMagnitudes();
    const std::vector<char> emptyFace = emptyFaceMask(mesh_);
    const ScalarList unit(mesh_.nFacesWithValues(), 1.0);
    const ScalarList snGradRho = densityGradientNormal();
    ScalarList buoyancyFlux(mesh_.nFacesWithValues(), 0.0);
    for (Label f = 0; f < mesh_.nFacesWithValues(); ++f) {
        if (!emptyFace[f]) buoyancyFlux[f] = -ghf_[f] * snGradRho[f] * magS[f];
    }
    for (std::size_t pi = 0; pi < mesh_.patches().size(); ++pi) {
        auto* ffp = dynamic_cast<FixedGradientCondition*>(pRgh_.condition(static_cast<Label>(pi)));
        if (!ffp || ffp->type() != "fixedFluxPressure") continue;
        const Patch& patch = mesh_.patches()[pi];
        ffp->gradient().resize(patch.size);
        for (Label i = 0; i < patch.size; ++i) {
            ffp->gradient()[i] = buoyancyFlux[patch.start + i] / magS[patch.start + i];
        }
    }
    updatePressureBoundary();
    FvScalarMatrix pEqn = negativeLaplacian(pRgh_, unit, false);
    const ScalarList divBuoyancy = surfaceSum(mesh_, buoyancyFlux);
    for (Label c = 0; c < mesh_.nCells(); ++c) pEqn.source()[c] -= divBuoyancy[c];
    if (!pRgh_.hasFixedValue()) {
        pEqn.setReference(settings_.pressureReferenceCell, settings_.pressureReferenceValue);
    }
    LinearSolverSettings solver = settings_.pressureFinal;
    solver.maxIterations = std::max(solver.maxIterations, 5000);
    pEqn.solve(solver);
    updatePressureBoundary();
    for (Label c = 0; c < mesh_.nCells(); ++c) p_[c] = pRgh_[c] + rho_[c] * gh_[c];
    checkFinite("the hydrostatic pressure initialisation");
}

void TwoPhasePimple::updateMixture()
{
    rho_ = mixture_.density(alpha_.internal());
    mu_ = mixture_.dynamicViscosity(alpha_.internal());
    rhoBoundary_ = mixture_.density(alpha_.boundaryValues());
}

void TwoPhasePimple::updateVelocityBoundary()
{
    BoundaryContext context;
    context.faceFlux = &phi_;
    if (!meshFlux_.empty()) context.meshFlux = &meshFlux_;
    U_.correctBoundaryConditions(context);
}

void TwoPhasePimple::updatePressureBoundary()
{
    BoundaryContext context;
    context.faceFlux = &phi_;
    context.velocityBoundary = &U_.boundaryValues();
    context.densityBoundary = &rhoBoundary_;
    pRgh_.correctBoundaryConditions(context);
}

Scalar TwoPhasePimple::waterVolume() const
{
    const auto& V = mesh_.cellVolumes();
    return parallelSum(mesh_.nCells(), [&](Label c) { return alpha_[c] * V[c]; });
}

Scalar TwoPhasePimple::courantNumber(Scalar deltaT, bool interfaceOnly) const
{
    // Co = ½ Δt Σ|φ_rel| / V per cell, with the flux relative to moving faces.
    const bool moving = !meshFlux_.empty();
    const auto magRelative = [&](Label f) {
        return std::abs(moving ? phi_[f] - meshFlux_[f] : phi_[f]);
    };
    // Faces of empty patches carry no flux (correctPressure zeroes it) and are left out.
    const CellFaceAddressing& cellFaces = mesh_.cellFaceAddressing();
    const Label nCells = mesh_.nCells();
    const auto cellCourant = [&](Label c) {
        if (interfaceOnly && !(alpha_[c] > 0.01 && alpha_[c] < 0.99)) return 0.0;
        Scalar s = 0.0;
        for (Label k = cellFaces.start[c]; k < cellFaces.start[c + 1]; ++k) {
            const Label entry = cellFaces.entries[k];
            s += magRelative(entry >= 0 ? entry : ~entry);
        }
        return 0.5 * s / mesh_.cellVolumes()[c] * deltaT;
    };
    return parallelReduce(nCells, Scalar(0), cellCourant,
                          [](Scalar a, Scalar b) { return std::max(a, b); });
}

Scalar TwoPhasePimple::courantNumber(Scalar deltaT) const
{
    return courantNumber(deltaT, false);
}

Scalar TwoPhasePimple::interfaceCourantNumber(Scalar deltaT) const
{
    return courantNumber(deltaT, true);
}

void TwoPhasePimple::setDampingZones(std::vector<DampingZone> zones)
{
    for (std::size_t i = 0; i < zones.size(); ++i) checkDampingZone(zones[i], std::to_string(i));
    dampingZones_ = std::move(zones);
}

void TwoPhasePimple::updateMomentumSource()
{
    sourceFlux_.clear();
    if (!momentumSource_) return;
    momentumSourceForces_ = momentumSource_(*this);
    if (static_cast<Label>(momentumSourceForces_.size()) != mesh_.nCells()) {
        std::ostringstream s;
        s << "momentum source returned " << momentumSourceForces_.size() << " cell forces for "
          << mesh_.nCells() << " cells";
        throw std::runtime_error(s.str());
    }
    // Balanced like gravity: the force density enters on faces, f_f·S, next to the
    // pressure gradient, so that a force a pressure jump can hold adds no velocity.
    VectorList density(mesh_.nCells());
    parallelFor(mesh_.nCells(),
                [&](Label c) { density[c] = momentumSourceForces_[c] / mesh_.cellVolumes()[c]; });
    const VectorList faces = interpolateCells(mesh_, density);
    sourceFlux_ = faceFlux(mesh_, faces);
}

ScalarList TwoPhasePimple::surfaceTensionFlux() const
{
    // CSF, reference eq. (5): f_σ = σκ∇α with κ = −∇·n̂, on faces σ κ_f snGrad(α).
    ScalarList force(mesh_.nFacesWithValues(), 0.0);
    const Scalar sigma = mixture_.surfaceTension();
    if (sigma == 0) return force;
    const ScalarList nHatFlux = interfaceNormalFlux(alpha_);
    ScalarList kappa = divergence(mesh_, nHatFlux);
    parallelFor(mesh_.nCells(), [&](Label c) { kappa[c] = -kappa[c]; });
    // κ_f linear (the owner's on boundary faces) and snGrad(α) formed face by face, as
    // interpolateCells and snGrad would give them.
    const auto& own = mesh_.owner();
    const Label nInternal = mesh_.nInternalFaces();
    parallelForFaces(nInternal, mesh_.nFacesWithValues(), [&](Label f) {
        const Scalar kappaFace = f < nInternal ? linearFaceValue(mesh_, kappa, f) : kappa[own[f]];
        force[f] = sigma * kappaFace *
                   faceNormalGradient(mesh_, alpha_.internal(), alpha_.boundaryValues(), f);
    });
    return force;
}

FvVectorMatrix& TwoPhasePimple::assembleMomentum(Scalar deltaT)
{
    updateVelocityBoundary();
    const bool backward = settings_.ddtScheme == "backward" && stepsTaken_ > 0;
    const ScalarList* V0 = meshFlux_.empty() ? nullptr : &volumesOld_;
    const ScalarList* V00 = meshFlux_.empty() ? nullptr : &volumesOldOld_;
    if (!momentumEquation_ || &momentumEquation_->field() != &U_) {
        momentumEquation_ = std::make_unique<FvVectorMatrix>(U_);
    }
    FvVectorMatrix& UEqn = *momentumEquation_;
    if (backward) {
        setDdtBackward(UEqn, UOld_, UOldOld_, rho_, rhoOld_, rhoOldOld_, deltaT, deltaTOld_, V0,
                       V00);
    } else {
        setDdtEuler(UEqn, UOld_, rho_, rhoOld_, deltaT, V0);
    }
    // ∇U serves the convection scheme and the viscous stress below alike.
    const std::vector<Tensor3> gradU = gradient(U_, settings_.gradientScheme);
    if (backwardMeshFluxCorrection_.empty() || !backward) {
        addConvection(UEqn, rhoPhi_, settings_.momentumScheme, gradU);
    } else {
        const ScalarList rhoFaces = interpolateCells(mesh_, rho_);
        const Label nInternal = mesh_.nInternalFaces();
        ScalarList rhoPhiRelative(mesh_.nFacesWithValues());
        parallelForFaces(mesh_.nInternalFaces(), mesh_.nFacesWithValues(), [&](Label f) {
            const Scalar rhoFace = f < nInternal ? rhoFaces[f] : rhoBoundary_[f - nInternal];
            rhoPhiRelative[f] = rhoPhi_[f] - rhoFace * backwardMeshFluxCorrection_[f];
        });
        addConvection(UEqn, rhoPhiRelative, settings_.momentumScheme, gradU);
    }

    // Viscous stress: −∇·(μ∇U) implicit, −∇·(μ dev2(∇Uᵀ)) explicit.
    ScalarList muFaces = interpolateCells(mesh_, mu_);
    const ScalarList muBoundary = mixture_.dynamicViscosity(alpha_.boundaryValues());
    const Label nInternal = mesh_.nInternalFaces();
    parallelFor(mesh_.nFacesWithValues() - nInternal,
                [&](Label b) { muFaces[nInternal + b] = muBoundary[b]; });
    addNegativeLaplacian(UEqn, muFaces, settings_.laplacianCorrected && nonOrthogonal_);
    // μ_f (∇U_f · S − ⅔ tr(∇U_f) S) on each face, ∇U_f formed where it is used rather than
    // kept in a list of face tensors (10 MB on the 36,288-cell dam break).
    const auto& S = mesh_.faceAreas();
    const auto& own = mesh_.owner();
    VectorList faceStress(mesh_.nFacesWithValues());
    const auto setStress = [&](Label f, const Tensor3& g) {
        faceStress[f] = muFaces[f] * (g * S[f] - (2.0 / 3.0) * g.trace() * S[f]);
    };
    const std::vector<char> emptyFace = emptyFaceMask(mesh_);
    parallelForFaces(nInternal, mesh_.nFacesWithValues(), [&](Label f) {
        if (emptyFace[f]) return;
        setStress(f, f < nInternal ? linearFaceValue(mesh_, gradU, f) : gradU[own[f]]);
    });
    // On a wedge side the gradient is the owner's rotated onto the side, R ∇U Rᵀ, as U is
    // (WedgeCondition): unrotated, the two sides would add the spurious explicit stresses
    // +μ u_θ/r² and −μ (∂u_r/∂r)/r, which with large steps drive swirl and radial modes.
    for (const Patch& patch : mesh_.patches()) {
        if (patch.type != PatchType::Wedge) continue;
        parallelFor(patch.size, [&](Label i) {
            const Label f = patch.start + i;
            const Tensor3 R = wedgeSideRotation(S[f] / mesh_.faceAreaMagnitudes()[f]);
            Tensor3 g = gradU[own[f]];
            g = R * g * R.transpose();
            setStress(f, g);
        });
    }
    const Vec3& dirs = mesh_.solutionDirections();
    const CellFaceAddressing& cellFaces = mesh_.cellFaceAddressing();
    const VectorList explicitStress = forEachCell<Vec3>(mesh_, [&](Label c) {
        const Vec3 sum = gatherSigned(cellFaces, c, Vec3(Vec3::Zero()),
                                      [&](Label f) -> const Vec3& { return faceStress[f]; });
        return Vec3(sum.cwiseProduct(dirs));
    });
    UEqn.addSource(explicitStress);

    // Wave damping: −ρ λ (U − U_ref), implicit in U.
    const DampingCoefficients damping = dampingCoefficients(mesh_, dampingZones_);
    if (!damping.empty()) {
        VectorList dampingSource(mesh_.nCells());
        parallelFor(mesh_.nCells(), [&](Label c) {
            const Scalar rhoV = rho_[c] * mesh_.cellVolumes()[c];
            UEqn.diag()[c] += rhoV * damping.implicitRate[c];
            dampingSource[c] = (rhoV * damping.explicitVelocityRate[c]).cwiseProduct(dirs);
        });
        UEqn.addSource(dampingSource);
    }
    return UEqn;
}

void TwoPhasePimple::correctPressure(FvVectorMatrix& UEqn, Scalar deltaT, bool finalOuter,
                                     StepDiagnostics& diagnostics)
{
    const Label nInternal = mesh_.nInternalFaces();
    const auto& own = mesh_.owner();
    const auto& magS = mesh_.faceAreaMagnitudes();
    const auto& S = mesh_.faceAreas();
    const std::vector<char> emptyFace = emptyFaceMask(mesh_);
    const Vec3& dirs = mesh_.solutionDirections();

    const Label nCells = mesh_.nCells(), nFaces = mesh_.nFacesWithValues();
    ScalarList rAU = UEqn.A();
    parallelFor(nCells, [&](Label c) { rAU[c] = 1.0 / rAU[c]; });
    ScalarList& rAUf = pressureLists_.rAUf;
    interpolateCells(mesh_, rAU, rAUf);

    // HbyA takes the boundary velocity where U is prescribed and the cell value elsewhere.
    const VectorList H = UEqn.H();
    VectorList HbyA(nCells);
    parallelFor(nCells, [&](Label c) { HbyA[c] = rAU[c] * H[c]; });
    // φ_HbyA = HbyA_f · S, the face values formed where they are used (no list of them).
    ScalarList& phiHbyA = pressureLists_.phiHbyA;
    phiHbyA.resize(nFaces);
    parallelForFaces(nInternal, nFaces, [&](Label f) {
        const Vec3 face = f < nInternal ? linearFaceValue(mesh_, HbyA, f) : HbyA[own[f]];
        phiHbyA[f] = face.dot(S[f]);
    });
    // On slip and symmetry patches only the normal component is prescribed (zero): HbyA
    // loses it there, so no flux crosses them whatever the pressure condition is. On the
    // sides of a wedge HbyA is rotated onto the side as U is (WedgeCondition), which leaves
    // no normal component unless the flow swirls.
    for (std::size_t pi = 0; pi < mesh_.patches().size(); ++pi) {
        const Patch& patch = mesh_.patches()[pi];
        const BoundaryCondition<Vec3>* condition = U_.condition(static_cast<Label>(pi));
        const bool fixed = condition->fixesValue();
        const bool slip = dynamic_cast<const SlipCondition*>(condition) != nullptr;
        const bool wedge = patch.type == PatchType::Wedge;
        if (!fixed && !wedge && !slip) continue;
        parallelFor(patch.size, [&](Label i) {
            const Label f = patch.start + i;
            Vec3 face = HbyA[own[f]];
            if (fixed) {
                face = U_.boundaryValue(f);
            } else if (wedge) {
                face = wedgeSideRotation(S[f] / magS[f]) * face;
            } else {
                const Vec3 n = S[f] / magS[f];
                face -= n * n.dot(face);
            }
            phiHbyA[f] = face.dot(S[f]);
        });
    }

    // Temporal coupling of face flux and cell velocity (a Rhie–Chow term in time):
    // ρ_f A_f⁻¹ c_ddt (φ⁰ − U⁰_f·S)/Δt on internal faces.
    {
        ScalarList& rhoRAU = pressureLists_.rhoRAU;
        rhoRAU.resize(nCells);
        parallelFor(nCells, [&](Label c) { rhoRAU[c] = rho_[c] * rAU[c]; });
        ScalarList& rhoRAUf = pressureLists_.rhoRAUf;
        interpolateCells(mesh_, rhoRAU, rhoRAUf);
        parallelFor(nInternal, [&](Label f) {
            const Scalar phiCorr = phiOld_[f] - linearFaceValue(mesh_, UOld_, f).dot(S[f]);
            const Scalar coupling =
                1.0 - std::min(std::abs(phiCorr) / (std::abs(phiOld_[f]) + 1e-300), 1.0);
            phiHbyA[f] += rhoRAUf[f] * coupling * phiCorr / deltaT;
        });
    }

    // Buoyancy and surface tension enter as the face flux φ_g.
    const ScalarList& stf = surfaceTensionFlux_;
    ScalarList& snGradRho = pressureLists_.snGradRho;
    densityGradientNormal(snGradRho);
    ScalarList& phig = pressureLists_.phig;
    phig.resize(nFaces);
    parallelForFaces(mesh_.nInternalFaces(), nFaces, [&](Label f) {
        if (emptyFace[f]) {
            phiHbyA[f] = 0;
            phig[f] = 0;
            return;
        }
        phig[f] = (stf[f] - ghf_[f] * snGradRho[f]) * rAUf[f] * magS[f];
        if (!sourceFlux_.empty()) phig[f] += rAUf[f] * sourceFlux_[f];
        phiHbyA[f] += phig[f];
    });

    // fixedFluxPressure: the gradient that makes the boundary flux equal U_b·S.
    for (std::size_t pi = 0; pi < mesh_.patches().size(); ++pi) {
        auto* ffp = dynamic_cast<FixedGradientCondition*>(pRgh_.condition(static_cast<Label>(pi)));
        if (!ffp || ffp->type() != "fixedFluxPressure") continue;
        const Patch& patch = mesh_.patches()[pi];
        ScalarList& g = ffp->gradient();
        g.resize(patch.size);
        for (Label i = 0; i < patch.size; ++i) {
            const Label f = patch.start + i;
            g[i] = (phiHbyA[f] - U_.boundaryValue(f).dot(S[f])) / (magS[f] * rAUf[f]);
        }
    }
    updatePressureBoundary();

    const bool needsReference = !pRgh_.hasFixedValue();
    const int nNonOrth = std::max(settings_.nNonOrthogonalCorrectors, 0);
    const bool correctNonOrth = settings_.laplacianCorrected && nonOrthogonal_;
    ScalarList& pressureFlux = pressureLists_.pressureFlux;
    for (int nonOrth = 0; nonOrth <= nNonOrth; ++nonOrth) {
        if (!pressureEquation_ || &pressureEquation_->field() != &pRgh_) {
            pressureEquation_ = std::make_unique<FvScalarMatrix>(pRgh_);
        }
        FvScalarMatrix& pEqn = *pressureEquation_;
        pEqn.reset();
        addNegativeLaplacian(pEqn, rAUf, false);
        ScalarList& divPhiHbyA = pressureLists_.divPhiHbyA;
        surfaceSum(mesh_, phiHbyA, divPhiHbyA);
        // Non-orthogonal part of the Laplacian, explicit from the current p_rgh; the same
        // face values go into the corrected flux so that it matches the matrix exactly.
        // Left empty on orthogonal meshes, where it would be zero.
        ScalarList correctionFlux;
        if (correctNonOrth) {
            correctionFlux.assign(nFaces, 0.0);
            const VectorList gradP = interpolateCells(mesh_, gradient(pRgh_));
            const auto& k = mesh_.nonOrthCorrectionVectors();
            parallelFor(nInternal, [&](Label f) {
                correctionFlux[f] = rAUf[f] * magS[f] * k[f].dot(gradP[f]);
            });
            const ScalarList divCorrection = surfaceSum(mesh_, correctionFlux);
            parallelFor(nCells,
                        [&](Label c) { pEqn.source()[c] += divCorrection[c] - divPhiHbyA[c]; });
        } else {
            parallelFor(nCells, [&](Label c) { pEqn.source()[c] -= divPhiHbyA[c]; });
        }
        if (needsReference) {
            pEqn.setReference(settings_.pressureReferenceCell, settings_.pressureReferenceValue);
        }
        const bool finalSolve = finalOuter && nonOrth == nNonOrth;
        SolverPerformance perf = pEqn.solve(
            finalSolve ? settings_.pressureFinal : settings_.pressure, &pressureWorkspace_);
        diagnostics.solves.push_back(perf);
        updatePressureBoundary();
        if (nonOrth == nNonOrth) {
            laplacianFlux(pRgh_, rAUf, false, pressureFlux);
            if (correctNonOrth) {
                parallelFor(nInternal, [&](Label f) { pressureFlux[f] += correctionFlux[f]; });
            }
        }
    }

    ScalarList& velocityFlux = pressureLists_.velocityFlux;
    velocityFlux.resize(nFaces);
    parallelForFaces(mesh_.nInternalFaces(), nFaces, [&](Label f) {
        if (emptyFace[f]) {
            phi_[f] = 0;
            velocityFlux[f] = 0;
            return;
        }
        phi_[f] = phiHbyA[f] - pressureFlux[f];
        velocityFlux[f] = (phig[f] - pressureFlux[f]) / rAUf[f];
    });
    const VectorList correction = reconstruct(mesh_, velocityFlux);
    auto& u = U_.internal();
    parallelFor(nCells,
                [&](Label c) { u[c] = (HbyA[c] + rAU[c] * correction[c]).cwiseProduct(dirs); });
    updateVelocityBoundary();

    // Continuity error of the corrected flux.
    ScalarList& div = pressureLists_.divPhi;
    surfaceSum(mesh_, phi_, div);
    const Scalar sumError = parallelSum(nCells, [&](Label c) { return std::abs(div[c]); });
    diagnostics.continuityError = deltaT * sumError / mesh_.totalVolume();
}

StepDiagnostics TwoPhasePimple::advance(Scalar deltaT)
{
    if (!(deltaT > 0)) throw std::invalid_argument("time step must be positive");
    StepDiagnostics diagnostics;
    // Shift time levels.
    // The old level becomes the old-old one by a swap; the copies are shared out among
    // the threads (one thread copying 4 MB a step was a visible serial part). Only the
    // backward scheme reads the old-old level: Euler keeps none (32 bytes a cell).
    if (settings_.ddtScheme == "backward") {
        if (stepsTaken_ > 0) {
            std::swap(rhoOldOld_, rhoOld_);
            std::swap(UOldOld_, UOld_);
        } else {
            assignInParallel(rhoOldOld_, rho_);
            assignInParallel(UOldOld_, U_.internal());
        }
    }
    assignInParallel(alphaOld_, alpha_.internal());
    assignInParallel(rhoOld_, rho_);
    assignInParallel(UOld_, U_.internal());
    assignInParallel(phiOld_, phi_);

    const int nOuter = std::max(settings_.nOuterCorrectors, 1);
    for (int outer = 0; outer < nOuter; ++outer) {
        const bool finalOuter = outer == nOuter - 1;
        if (meshMover_ && (outer == 0 || settings_.moveMeshOuterCorrectors)) {
            moveMesh(deltaT, outer);
        }
        // On a moving mesh α and momentum are carried by the flux relative to the faces.
        const ScalarList phiRelative = relativeFlux();
        const ScalarList alphaPhi =
            advanceAlpha(alpha_, alphaOld_, phiRelative, deltaT, settings_.alpha,
                         meshFlux_.empty() ? nullptr : &volumesOld_, &alphaWorkspace_);
        updateMixture();
        const Scalar rho1 = mixture_.fluid1().density;
        const Scalar rho2 = mixture_.fluid2().density;
        parallelForFaces(mesh_.nInternalFaces(), mesh_.nFacesWithValues(), [&](Label f) {
            rhoPhi_[f] = alphaPhi[f] * (rho1 - rho2) + phiRelative[f] * rho2;
        });
        checkFinite("alpha transport");
        // α is fixed for the rest of the outer iteration, and so is the CSF force.
        surfaceTensionFlux_ = surfaceTensionFlux();
        updateMomentumSource();

        FvVectorMatrix& UEqn = assembleMomentum(deltaT);
        if (settings_.momentumPredictor) {
            // Solve with the pressure, buoyancy and surface-tension forces of the last
            // corrector reconstructed from their face fluxes.
            const ScalarList& stf = surfaceTensionFlux_;
            const ScalarList snGradRho = densityGradientNormal();
            ScalarList snGradP = snGrad(mesh_, pRgh_.internal(), pRgh_.boundaryValues());
            if (settings_.laplacianCorrected && nonOrthogonal_) {
                // Corrected like the buoyancy term and the pressure equation.
                const VectorList gradP = interpolateCells(mesh_, gradient(pRgh_));
                const auto& k = mesh_.nonOrthCorrectionVectors();
                for (Label f = 0; f < mesh_.nInternalFaces(); ++f) snGradP[f] += k[f].dot(gradP[f]);
            }
            const std::vector<char> emptyFace = emptyFaceMask(mesh_);
            ScalarList forceFlux(mesh_.nFacesWithValues(), 0.0);
            for (Label f = 0; f < mesh_.nFacesWithValues(); ++f) {
                if (emptyFace[f]) continue;
                forceFlux[f] =
                    (stf[f] - ghf_[f] * snGradRho[f] - snGradP[f]) * mesh_.faceAreaMagnitudes()[f];
                if (!sourceFlux_.empty()) forceFlux[f] += sourceFlux_[f];
            }
            const VectorList force = reconstruct(mesh_, forceFlux);
            FvVectorMatrix predictor = UEqn;
            VectorList integrated(mesh_.nCells());
            for (Label c = 0; c < mesh_.nCells(); ++c) {
                integrated[c] = force[c] * mesh_.cellVolumes()[c];
            }
            predictor.addSource(integrated);
            diagnostics.solves.push_back(predictor.solve(settings_.velocity, &velocityWorkspace_));
            updateVelocityBoundary();
        }
        const int nCorr = std::max(settings_.nCorrectors, 1);
        for (int corr = 0; corr < nCorr; ++corr) {
            correctPressure(UEqn, deltaT, finalOuter && corr == nCorr - 1, diagnostics);
        }
        parallelFor(mesh_.nCells(), [&](Label c) { p_[c] = pRgh_[c] + rho_[c] * gh_[c]; });
        checkFinite("pressure correction");
    }
    if (meshMover_) sweptOld_ = sweptThisStep_;
    deltaTOld_ = deltaT;
    ++stepsTaken_;
    const auto& a = alpha_.internal();
    using Bounds = std::pair<Scalar, Scalar>;
    const Scalar start = a.empty() ? 0.0 : a[0];
    const Bounds bounds = parallelReduce(
        static_cast<Label>(a.size()), Bounds{start, start},
        [&](Label c) {
            return Bounds{a[c], a[c]};
        },
        [](const Bounds& x, const Bounds& y) {
            return Bounds{std::min(x.first, y.first), std::max(x.second, y.second)};
        });
    diagnostics.alphaMin = bounds.first;
    diagnostics.alphaMax = bounds.second;
    return diagnostics;
}

void TwoPhasePimple::checkFinite(const std::string& stage) const
{
    auto report = [&](const std::string& field, Label cell) {
        std::ostringstream s;
        const Vec3& c = mesh_.cellCentres()[cell];
        s << "non-finite " << field << " after " << stage << " in cell " << cell << " at (" << c.x()
          << ", " << c.y() << ", " << c.z() << ") m";
        throw std::runtime_error(s.str());
    };
    // The first cell with a non-finite value, found by all threads, reported by one.
    const Label nCells = mesh_.nCells();
    const Label first = parallelReduce(
        nCells, nCells,
        [&](Label c) {
            const bool finite =
                std::isfinite(alpha_[c]) && std::isfinite(pRgh_[c]) && U_[c].allFinite();
            return finite ? nCells : c;
        },
        [](Label x, Label y) { return std::min(x, y); });
    if (first == nCells) return;
    if (!std::isfinite(alpha_[first])) report("alpha", first);
    if (!std::isfinite(pRgh_[first])) report("p_rgh", first);
    report("U", first);
}

}  // namespace keelson
