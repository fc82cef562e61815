#pragma once
// The propellers of a case (its "propulsion" section, issue 7 item 3): Hough–Ordway
// actuator disks (solver/sources/ActuatorDisk.h) with their geometry and operating point,
// installed on the flow as one momentum source, all disks summed.
//
// Operating point. Either a prescribed thrust T and torque Q, or the open-water table
// (J, K_T, K_Q) with diameter D and rate n: in every outer corrector the speed of advance
// U_a is measured in the inflow volume of the case (a cylinder of the tip radius on the
// disk's axis, `upstreamDistance` ahead of the disk, `length` long; the volume-weighted
// mean over the cells whose centres lie in it of the velocity relative to the disk, whose
// own velocity is that of the body point at its centre for a body-frame disk) and
//   J = U_a / (n D),  T = rho_water n^2 D^4 K_T(J),  Q = rho_water n^2 D^5 K_Q(J)
// (reference eqs. 26-27), with the water density of /fluids (the propeller works in water).
// A J outside the table is an error unless the table says "extrapolate": true.
//
// Frames. A "body" disk (the default) is given in the mesh's coordinates as written in the
// case, which are the reference geometry of the moving body of /motion; with a body it
// follows the body's pose x = R x_ref + t in every outer corrector, so its force field
// moves and turns with the hull. An "earth" disk stays where it is. On a moving mesh the
// cell distribution is rebuilt in every outer corrector, on a fixed one once.
//
// The propeller's reaction on the body (thrust and reaction torque,
// ActuatorDisk::reactionOnBody) is handed to the body by CaseRun through
// RigidBodyCoupling::addLoad.
//
// Monitors (one group per disk, in the order of the case): disk:<name>.T [N] and
// disk:<name>.Q [N m] for every disk, and before them disk:<name>.J [-] and
// disk:<name>.Ua [m/s] for open-water disks only (a prescribed disk has no D and n, so no
// J, and measures no inflow). Values are those of the last evaluation (the last outer
// corrector of the step; before the first step, the initial flow).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "solver/sources/ActuatorDisk.h"
#include "solver/sources/PropellerLoading.h"

namespace keelson {

class PolyMesh;
class RigidBody;
class TwoPhasePimple;

enum class DiskFrame { Body, Earth };

// The cylinder in which an open-water disk measures its inflow (radius R_P).
struct InflowVolume {
    Scalar upstreamDistance = 0;  // disk centre to cylinder centre, along +axis [m]
    Scalar length = 0;            // along the axis [m]
};

// One disk as the case states it, validated.
struct DiskSpecification {
    std::string name;
    std::string pointer;  // JSON pointer of the disk, e.g. /propulsion/actuatorDisks/0
    ActuatorDiskGeometry geometry;
    DiskFrame frame = DiskFrame::Body;
    PropellerLoading loading = PropellerLoading::prescribed(0, 0);
    // Open-water disks only:
    std::optional<InflowVolume> inflow;
    Scalar diameter = 0;              // D [m]
    Scalar revolutionsPerSecond = 0;  // n [1/s]
};

// Reads /propulsion (schema-valid; defaults filled or not). `waterDensity` [kg/m^3] loads
// the open-water disks. Throws CaseSetupError naming the file, the JSON pointer and the
// reason: R_H >= R_P, Delta <= 0, a zero axis, a table with J not strictly increasing or
// columns of unequal length, D, n or the inflow volume not positive.
std::vector<DiskSpecification> diskSpecificationsFromCase(const nlohmann::json& propulsion,
                                                          Scalar waterDensity,
                                                          const std::filesystem::path& caseFile);

// The disks of a case on a mesh: cell distributions, loads from the flow, monitors.
class CasePropulsion {
public:
    // `body`: the moving body body-frame disks follow (null: none). Builds every disk's
    // distribution and loads it from the model's present flow. Throws CaseSetupError for a
    // disk that touches no cell, an inflow volume that holds no cell centre, or an initial
    // J outside a table that does not extrapolate. `mesh`, `model` and `body` must outlive
    // this object.
    CasePropulsion(std::vector<DiskSpecification> disks, const TwoPhasePimple& model,
                   const RigidBody* body, std::filesystem::path caseFile);
    ~CasePropulsion();
    CasePropulsion(const CasePropulsion&) = delete;
    CasePropulsion& operator=(const CasePropulsion&) = delete;

    // Sets the sum of the disks' forces as the model's momentum source (evaluated once per
    // outer corrector). This object must outlive the model's use of it.
    void install(TwoPhasePimple& model);

    // Force on the fluid per cell [N, earth axes] of all disks for the model's present
    // flow, mesh and body pose; updates the loads the monitors report. A J that leaves a
    // non-extrapolating table throws std::runtime_error naming the file, the table's JSON
    // pointer, J and the range.
    VectorList forces(const TwoPhasePimple& model);

    std::size_t size() const;
    const ActuatorDisk& disk(std::size_t i) const;
    const DiskSpecification& specification(std::size_t i) const;
    // Load of the last evaluation.
    const PropellerLoad& load(std::size_t i) const;
    // Speed of advance of the last evaluation [m/s] (open-water disks; 0 otherwise).
    Scalar advanceSpeed(std::size_t i) const;
    // Cells that receive force, and the shares of T and Q inside the mesh (the
    // distribution's captured fractions), for the present pose.
    std::size_t cellsTouched(std::size_t i) const;
    Scalar capturedThrustFraction(std::size_t i) const;
    Scalar capturedTorqueFraction(std::size_t i) const;

    // One line per disk for the run log.
    std::vector<std::string> describe() const;
    // The monitor columns described above.
    std::vector<std::pair<std::string, Scalar>> monitorValues() const;

private:
    struct State;
    void update(const TwoPhasePimple& model, State& state, bool setup);

    std::vector<std::unique_ptr<State>> disks_;
    const RigidBody* body_ = nullptr;
    std::filesystem::path caseFile_;
};

}  // namespace keelson
