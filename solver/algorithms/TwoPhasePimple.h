#pragma once
// Incompressible two-phase flow (VOF) with the PIMPLE pressure–velocity algorithm in the
// p_rgh formulation, as in the reference study (eqs. 1–5):
//   ∂(ρU)/∂t + ∇·(ρφU) − ∇·(μ(∇U + ∇Uᵀ)) = −∇p_rgh − (g·x)∇ρ + σκ∇α
//   ∇·U = 0,   p = p_rgh + ρ g·x
// Each time step: for every outer corrector, transport α (AlphaTransport), update ρ, μ,
// assemble the momentum matrix (solved only with a momentum predictor), then the
// pressure correctors: HbyA = H/A, the face flux φ* = HbyA_f·S + ddt coupling + the
// gravity/surface-tension flux, the pressure equation ∇·(A_f⁻¹ ∇p_rgh) = ∇·φ* with
// non-orthogonal correctors, and the corrected flux and velocity.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solver/fields/VolField.h"
#include "solver/finiteVolume/FaceInterpolation.h"
#include "solver/finiteVolume/FvMatrix.h"
#include "solver/finiteVolume/Gradient.h"
#include "solver/linearSolvers/LinearSolver.h"
#include "solver/sources/WaveDamping.h"
#include "solver/twoPhase/AlphaTransport.h"
#include "solver/twoPhase/TwoPhaseMixture.h"

namespace keelson {

struct PimpleSettings {
    int nOuterCorrectors = 1;
    int nCorrectors = 3;
    int nNonOrthogonalCorrectors = 0;
    bool momentumPredictor = false;
    std::string ddtScheme = "Euler";  // "Euler" or "backward"
    ConvectionScheme momentumScheme = ConvectionScheme::LinearUpwind;
    GradientScheme gradientScheme = GradientScheme::GaussLinear;
    bool laplacianCorrected = true;  // non-orthogonal correction of the Laplacian
    LinearSolverSettings pressure{"PCG", 1e-7, 0.05, 1000, 0};
    LinearSolverSettings pressureFinal{"PCG", 1e-7, 0.0, 1000, 0};
    LinearSolverSettings velocity{"symGaussSeidel", 1e-6, 0.0, 1000, 0};
    AlphaSettings alpha;
    Label pressureReferenceCell = 0;
    Scalar pressureReferenceValue = 0;
    // p_rgh = p − ρ g·(x − x_ref): a point on the undisturbed free surface keeps g·(x − x_ref)
    // small at the interface, where buoyancy and pressure gradient must cancel on every face
    // (on non-orthogonal meshes they cancel only approximately, with an error proportional
    // to it; OpenFOAM's hRef serves the same end).
    Vec3 hydrostaticReference = Vec3::Zero();
    // Move the mesh in every outer corrector (a body's motion sub-iterated with the flow),
    // not only in the first.
    bool moveMeshOuterCorrectors = false;
};

// Residuals and diagnostics of one time step.
struct StepDiagnostics {
    std::vector<SolverPerformance> solves;  // every linear solve of the step
    Scalar continuityError = 0;             // Δt Σ|∇·φ| V / ΣV (dimensionless)
    Scalar alphaMin = 0, alphaMax = 0;
};

class TwoPhasePimple {
public:
    TwoPhasePimple(const PolyMesh& mesh, TwoPhaseMixture mixture, Vec3 gravity,
                   PimpleSettings settings, VolScalarField alpha, VolVectorField U,
                   VolScalarField pRgh);

    // Advances the solution by Δt; throws std::runtime_error when a linear solve or the
    // solution produces a non-finite value (naming the field and cell).
    StepDiagnostics advance(Scalar deltaT);

    // Largest Courant numbers for a step of Δt: over all cells, and over cells in the
    // interface band (0.01 < α < 0.99).
    Scalar courantNumber(Scalar deltaT) const;
    Scalar interfaceCourantNumber(Scalar deltaT) const;

    const PolyMesh& mesh() const { return mesh_; }
    const VolScalarField& alpha() const { return alpha_; }
    const VolVectorField& U() const { return U_; }
    const VolScalarField& pRgh() const { return pRgh_; }
    const ScalarList& p() const { return p_; }
    const ScalarList& rho() const { return rho_; }
    const ScalarList& phi() const { return phi_; }
    const TwoPhaseMixture& mixture() const { return mixture_; }
    const Vec3& gravity() const { return gravity_; }
    const PimpleSettings& settings() const { return settings_; }
    PimpleSettings& settings() { return settings_; }

    // Replaces p_rgh by the pressure that holds the present α at rest (the pressure
    // equation of a step with U = 0 and unit A⁻¹: buoyancy flux against pressure flux face
    // by face, the boundary conditions as they are), so that a run starts in hydrostatic
    // balance and a floating body's first load is its buoyancy.
    void solveHydrostaticPressure();

    // Total volume of fluid 1 (Σ α V) [m³].
    Scalar waterVolume() const;

    // A body force on the fluid, e.g. an actuator disk: the force per cell [N, earth axes]
    // (nCells entries), evaluated once per outer corrector (after α) from the current
    // solution. Its density enters on faces next to the pressure gradient, as buoyancy does.
    using MomentumSource = std::function<VectorList(const TwoPhasePimple&)>;
    void setMomentumSource(MomentumSource source) { momentumSource_ = std::move(source); }
    // The force per cell of the last evaluation (empty without a source).
    const VectorList& momentumSourceForces() const { return momentumSourceForces_; }

    // Wave damping zones (solver/sources/WaveDamping.h): their momentum sink is added to the
    // momentum matrix of every outer corrector, at the cells' current centres. Throws
    // std::invalid_argument if a zone is not usable.
    void setDampingZones(std::vector<DampingZone> zones);
    const std::vector<DampingZone>& dampingZones() const { return dampingZones_; }

    // Mesh motion: called with Δt at the start of the first outer corrector of every time
    // step (and of every outer corrector with moveMeshOuterCorrectors), it moves the mesh
    // (held non-const by the caller) to its latest estimate of the position at the end of
    // the step and returns the volume swept by every face on the way (the return value of
    // PolyMesh::movePoints). Fluxes are then relative to the moving faces and the time
    // derivatives use each level's own cell volumes, so that space conservation holds to
    // round-off (a uniform field stays uniform).
    using MeshMover = std::function<ScalarList(Scalar deltaT, int outerCorrector)>;
    void setMeshMover(MeshMover mover) { meshMover_ = std::move(mover); }
    bool meshMoving() const { return static_cast<bool>(meshMover_); }
    // Flux of the moving faces over the last step [m³/s] (empty on a static mesh).
    const ScalarList& meshFlux() const { return meshFlux_; }
    // φ − φ_mesh (or φ on a static mesh) [m³/s].
    ScalarList relativeFlux() const;

    // Sets the velocity of the faces of a movingWallVelocity patch [m/s, earth axes], one
    // per face; throws std::invalid_argument if the patch has another condition for U or
    // the size differs.
    void setWallVelocity(Label patch, const VectorList& faceVelocities);

private:
    Scalar courantNumber(Scalar deltaT, bool interfaceOnly) const;
    void updateMixture();
    void updateVelocityBoundary();
    void updatePressureBoundary();
    // The momentum equation of the step, assembled in momentumEquation_.
    FvVectorMatrix& assembleMomentum(Scalar deltaT);
    void correctPressure(FvVectorMatrix& UEqn, Scalar deltaT, bool finalOuter,
                         StepDiagnostics& diagnostics);
    ScalarList surfaceTensionFlux() const;
    void checkFinite(const std::string& stage) const;
    void moveMesh(Scalar deltaT, int outerCorrector);
    void updateMomentumSource();
    ScalarList densityGradientNormal() const;
    void densityGradientNormal(ScalarList& g) const;  // into a list kept between calls
    void updateGeometryTerms();

    const PolyMesh& mesh_;
    TwoPhaseMixture mixture_;
    Vec3 gravity_;
    PimpleSettings settings_;

    VolScalarField alpha_;
    VolVectorField U_;
    VolScalarField pRgh_;
    ScalarList p_;
    ScalarList phi_;      // volumetric face flux [m³/s]
    ScalarList rhoPhi_;   // mass face flux [kg/s]
    ScalarList rho_;      // mixture density per cell [kg/m³]
    ScalarList rhoBoundary_;
    ScalarList mu_;       // mixture dynamic viscosity per cell [Pa s]
    ScalarList gh_;       // g·x at cell centres [m²/s²]
    ScalarList ghf_;      // g·x at face centres
    ScalarList surfaceTensionFlux_;  // σ κ_f snGrad(α) for the current α
    LinearSolverWorkspace pressureWorkspace_;  // the p_rgh matrix's multigrid, once a step
    // The structure and Gauss–Seidel order of the U and α predictor matrices, kept.
    LinearSolverWorkspace velocityWorkspace_, alphaWorkspace_;
    // Lists of the pressure correction kept from step to step, filled by all threads
    // (FaceInterpolation.h says why they are not made anew).
    struct PressureLists {
        ScalarList rAUf, rhoRAU, rhoRAUf, phiHbyA, snGradRho, phig, divPhiHbyA, pressureFlux,
            velocityFlux, divPhi;
    };
    PressureLists pressureLists_;
    // The p_rgh equation of each corrector, reset and assembled in the same storage (made
    // anew when it is not pRgh_'s, as after a move).
    std::unique_ptr<FvScalarMatrix> pressureEquation_;
    // The same for the momentum equation (made anew when it is not U_'s).
    std::unique_ptr<FvVectorMatrix> momentumEquation_;
    bool nonOrthogonal_ = false;

    // Old-time levels.
    ScalarList alphaOld_, rhoOld_, rhoOldOld_, phiOld_;
    VectorList UOld_, UOldOld_;
    Scalar deltaTOld_ = 0;
    long stepsTaken_ = 0;

    MomentumSource momentumSource_;
    VectorList momentumSourceForces_;
    ScalarList sourceFlux_;  // f_f·S of the source's force density [N/m]

    std::vector<DampingZone> dampingZones_;

    MeshMover meshMover_;
    ScalarList meshFlux_;          // φ_mesh of the current step
    ScalarList sweptThisStep_;     // face swept volumes since the start of this step
    ScalarList sweptOld_;          // face swept volumes of the previous step (backward ddt)
    ScalarList backwardMeshFluxCorrection_;  // backward minus Euler mesh flux [m³/s]
    ScalarList volumesOld_;        // V⁰: cell volumes at the start of the step
    ScalarList volumesOldOld_;     // V⁰⁰
};

}  // namespace keelson
