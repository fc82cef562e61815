#pragma once
// Discrete distribution of an actuator disk's body force onto the cells of a mesh.
//
// Method. The force density of reference eqs. (15)-(18) does not vary through the disk's
// thickness, so the annulus is integrated as a bundle of axial lines: a product rule in
// the disk plane -- composite two-point Gauss in r (with r* = 1 - u^2 on the outer quarter,
// which makes the sqrt(1 - r*) tip behaviour polynomial) times equal steps in theta -- and
// along each line, exactly, the length inside each cell (CellLocator::clipSegment). A cell
// receives density x (in-plane weight) x (length of the line inside it), summed over lines:
//   * cut cells are weighted by the part of them inside the disk -- exactly through the
//     thickness, to the in-plane line spacing across the radius and azimuth -- and a disk
//     thinner than a cell needs nothing special;
//   * the sum over cells is the quadrature of the whole annulus: T and Q to the quadrature
//     error (below 1e-5 relative for any spacing), with no rescaling. The torque that the
//     momentum equation receives, with the cell centres as lever arms, differs from Q by
//     8e-4, 3e-4, 4e-5 relative on meshes with 4, 8, 16 cells across R_P - R_H. Parts of
//     the disk outside the mesh (inside a hull, beyond a symmetry plane) are missing; the
//     captured fractions say how much.
// Lines are spaced at (cell size) / linesPerCellWidth in the disk plane, the cell size
// being the smallest cube root of the volume of the cells the disk may touch. The line
// pattern is fixed in body axes, so on a mesh that moves with the body every cell force
// turns with it exactly.
//
// The force is linear in T and Q, so the distribution holds the force per unit thrust and
// per unit torque; rebuild it only when the mesh or the body pose changes.

#include <cstddef>

#include "solver/core/Types.h"

namespace keelson {

class ActuatorDisk;
class PolyMesh;

struct DiskQuadratureSettings {
    // Lines per cell width in the radial and azimuthal directions. More lines resolve the
    // share of each cut cell better (at first order or better in the spacing: on a mesh with
    // 4 cells across R_P - R_H, 3.7 % of the force, in the L1 sense, sits in a neighbouring
    // cell with 4 lines per cell, 1.4 % with 8, 0.5 % with 16; see the verification test).
    // The totals do not depend on it beyond the quadrature error.
    int linesPerCellWidth = 4;
    // Upper bound on the number of lines; the spacing grows to keep within it (the
    // smallest rule has 96 lines).
    std::size_t maxLines = 1'000'000;
};

struct ActuatorDiskDistribution {
    LabelList cells;             // cells that receive force
    VectorList forcePerThrust;   // force on the fluid per newton of thrust [N/N], earth axes
    VectorList forcePerTorque;   // force on the fluid per newton-metre of torque [N/(N m)]
    // Shares of T and Q that the mesh captures (1 when the disk lies inside the mesh).
    Scalar capturedThrustFraction = 0;
    Scalar capturedTorqueFraction = 0;
    Scalar lineSpacing = 0;  // in-plane spacing of the quadrature lines [m]
    std::size_t nLines = 0;

    // Force on the fluid per cell [N, earth axes], nCells entries (zero away from the disk).
    VectorList forces(Scalar thrust, Scalar torque, Label nCells) const;
    // Adds the force per cell to `forcePerCell` (sized to the mesh's cell count).
    void addForces(Scalar thrust, Scalar torque, VectorList& forcePerCell) const;
};

// Builds the distribution for the disk at its current body pose on the mesh's current
// geometry. Throws std::invalid_argument for linesPerCellWidth < 1 or maxLines < 1.
ActuatorDiskDistribution buildActuatorDiskDistribution(const ActuatorDisk& disk,
                                                       const PolyMesh& mesh,
                                                       const DiskQuadratureSettings& settings);

}  // namespace keelson
