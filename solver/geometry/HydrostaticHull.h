#pragma once
// Hydrostatics of a closed hull surface at a given draft, trim and heel.
//
// Conventions (ship-fixed axes, as imported after io's axis conversion):
//   x forward (towards the bow), y to port, z up. Positions (LCB, LCF, ...) are ship-axis
//   coordinates, not distances from a perpendicular.
//   Keel height z_K: the lowest point of the hull unless HydrostaticHullOptions::keelHeight
//   is given (keel at z = 0 is not assumed).
//   Draft T: height of the waterplane above the keel, measured along the ship's z axis at
//   the reference station x_ref (the mid-length of the hull's bounding box unless given)
//   on the centre plane, i.e. the waterplane passes through P_ref = (x_ref, 0, z_K + T).
//   Trim θ and heel φ: the attitude of the ship in the water, world ← ship =
//   Rz(ψ) Ry(θ) Rx(φ) (the rigid-body convention): θ > 0 is bow down (trim by the head),
//   φ > 0 is starboard side down. The waterplane normal in ship axes is then
//   n = (−sin θ, sin φ cos θ, cos φ cos θ).
//
// Method: every triangle is clipped by the waterplane exactly (PlaneClipping). The
// submerged volume is bounded by the clipped triangles and by the waterplane section;
// taking the apex of the divergence-theorem tetrahedra at P_ref, which lies in the
// waterplane, makes the tetrahedra on the waterplane section flat, so
//   V = Σ (1/6) q0·(q1 × q2),  V x_B = Σ (1/6) q0·(q1 × q2) (q0 + q1 + q2)/4 + V P_ref,
// over the fan triangles (q0, q1, q2) of the clipped polygons, with q = x − P_ref, is the
// exact volume of the polyhedron closed by its waterplane polygon. The waterplane polygon
// is the set of cut segments, each traversed opposite to the clipped triangle that made it
// (closed surfaces traverse a shared edge in opposite directions); Green's theorem in
// waterplane coordinates (s along the projection u of the ship's x axis, t along
// v = n × u) then gives its area, centroid and second moments exactly:
//   A = Σ c/2,  ∫s = Σ (s0 + s1) c/6,  ∫s² = Σ (s0² + s0 s1 + s1²) c/12,
//   ∫st = Σ (s0 t1 + 2 s0 t0 + 2 s1 t1 + s1 t0) c/24,   c = s0 t1 − s1 t0.
// The midship section (the plane x = x_M at the middle of the waterline length) is cut
// the same way with Green's theorem in its plane, origin on the waterline.
//
// Derived quantities: BM_T = I_T/V, BM_L = I_L/V (I about the axes through the centre of
// flotation F, along u and along v); KB = z_B − z_K, KM = KB + BM, GM = KM − KG with
// KG = z_G − z_K (heights along the ship's z axis: the textbook values upright);
// L_wl, B_wl = extents of the waterplane along u and v; T_max = depth of the lowest wetted
// point below the waterplane; C_b = V/(L_wl B_wl T_max), C_wp = A_wp/(L_wl B_wl),
// C_m = A_M/(B_wl T_max), C_p = V/(A_M L_wl) = C_b/C_m.
//
// Half models (open only along y = 0) are mirrored into the full hull on construction.

#include <optional>
#include <string>
#include <vector>

#include "solver/core/Types.h"
#include "solver/geometry/TriSurface.h"

namespace keelson {

struct FloatingPosition {
    Scalar draft = 0.0;  // m, at the reference station, above the keel height
    Scalar trim = 0.0;   // rad, bow down positive
    Scalar heel = 0.0;   // rad, starboard down positive
};

struct HydrostaticHullOptions {
    std::string name = "hull";         // used in error messages
    std::optional<Scalar> keelHeight;  // z of the keel; default the lowest hull point
    std::optional<Scalar> referenceX;  // draft station; default the bounding-box middle
    Scalar waterDensity = 1025.0;      // kg/m³ (sea water; the towing tank is ~999)
    // Open edges within this distance of y = 0 mark a half model; default 1e-6 of the
    // bounding-box diagonal.
    std::optional<Scalar> centrePlaneTolerance;
};

struct HydrostaticProperties {
    FloatingPosition position;
    Vec3 waterplanePoint = Vec3::Zero();    // P_ref
    Vec3 waterplaneNormal = Vec3::UnitZ();  // n (ship axes)
    Vec3 waterplaneAxisU = Vec3::UnitX();   // u: ship x projected into the waterplane
    Vec3 waterplaneAxisV = Vec3::UnitY();   // v = n × u

    Scalar volume = 0.0;                   // displaced volume ∇, m³
    Scalar displacement = 0.0;             // mass ρ∇, kg
    Vec3 centreOfBuoyancy = Vec3::Zero();  // (LCB, TCB, VCB), ship axes
    Scalar wettedSurface = 0.0;            // m²

    Scalar waterplaneArea = 0.0;                 // A_wp, m²
    Vec3 centreOfFlotation = Vec3::Zero();       // F, ship axes; x is the LCF
    Scalar waterplaneInertiaTransverse = 0.0;    // I_T = ∫(t − t_F)² dA, m⁴
    Scalar waterplaneInertiaLongitudinal = 0.0;  // I_L = ∫(s − s_F)² dA, m⁴
    Scalar waterplaneProductOfInertia = 0.0;     // ∫(s − s_F)(t − t_F) dA, m⁴

    Scalar metacentricRadiusTransverse = 0.0;             // BM_T
    Scalar metacentricRadiusLongitudinal = 0.0;           // BM_L
    Scalar keelToBuoyancy = 0.0;                          // KB
    Scalar keelToMetacentreTransverse = 0.0;              // KM_T
    Scalar keelToMetacentreLongitudinal = 0.0;            // KM_L
    std::optional<Scalar> metacentricHeightTransverse;    // GM_T, when KG is given
    std::optional<Scalar> metacentricHeightLongitudinal;  // GM_L, when KG is given

    Scalar waterlineLength = 0.0;     // L_wl
    Scalar waterlineBeam = 0.0;       // B_wl
    Scalar maximumDraft = 0.0;        // T_max, depth of the lowest wetted point
    Scalar midshipX = 0.0;            // x_M, middle of the waterline length
    Scalar midshipSectionArea = 0.0;  // A_M, wetted part of the section x = x_M

    // Zero when the waterplane does not cut the hull (fully submerged).
    Scalar blockCoefficient = 0.0;       // C_b
    Scalar prismaticCoefficient = 0.0;   // C_p
    Scalar midshipCoefficient = 0.0;     // C_m
    Scalar waterplaneCoefficient = 0.0;  // C_wp
};

class HydrostaticHull {
public:
    // Checks that the surface is closed (after mirroring a half model) and makes its
    // normals consistent and outward. Throws std::invalid_argument naming the hull,
    // the number of open and non-manifold edges and where the first ones are, when the
    // surface does not enclose a volume.
    explicit HydrostaticHull(const TriSurface& surface, HydrostaticHullOptions options = {});

    const TriSurface& surface() const { return surface_; }
    const HydrostaticHullOptions& options() const { return options_; }
    bool mirroredHalfModel() const { return mirrored_; }
    Label reorientedTriangles() const { return reoriented_; }
    Scalar keelHeight() const { return keelHeight_; }
    Scalar referenceX() const { return referenceX_; }
    const BoundingBox& boundingBox() const { return box_; }
    Scalar totalVolume() const { return totalVolume_; }

    // Throws std::invalid_argument for a non-finite draft, or a trim or heel of 90° or
    // more, and std::domain_error when nothing is submerged.
    HydrostaticProperties evaluate(const FloatingPosition& position,
                                   std::optional<Scalar> keelToGravity = std::nullopt) const;

    // Hydrostatic curves: one row per draft at a fixed trim and heel.
    std::vector<HydrostaticProperties> curves(
        const ScalarList& drafts, Scalar trim = 0.0, Scalar heel = 0.0,
        std::optional<Scalar> keelToGravity = std::nullopt) const;

private:
    TriSurface surface_;
    HydrostaticHullOptions options_;
    BoundingBox box_;
    bool mirrored_ = false;
    Label reoriented_ = 0;
    Scalar keelHeight_ = 0.0;
    Scalar referenceX_ = 0.0;
    Scalar totalVolume_ = 0.0;
};

// Waterplane normal in ship axes for a trim and heel (see the file comment).
Vec3 waterplaneNormal(Scalar trim, Scalar heel);

}  // namespace keelson
