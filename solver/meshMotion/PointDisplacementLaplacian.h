#pragma once
// The point-displacement Laplacian of the mesh motion, reference study eq. 14:
//
//   div(gamma grad d) = 0,  d rigid on moving patches, d = 0 on fixed ones, d . n = 0 on
//   slip planes,
//
// discretised at the mesh points on the edge graph of the cells. Each cell c gives each of
// its n_c edges (i, j) the weight
//
//   w_ij = gamma_c V_c (3 / n_c) / |x_j - x_i|^2,
//
// and the equation at a point is sum_j w_ij (d_j - d_i) = 0. The weights make the edge
// stencil exact for linear d on a box cell (sum over the cell's edges of w e e^T = gamma V I
// for the 12 edges of a hexahedron, and its trace is gamma V 3 on any cell), and, being
// positive, give each displacement component at a free point a weighted average of its
// neighbours: the discrete maximum principle, so no point moves farther than the body.
// Weights come from the reference geometry and the matrix is assembled and factorised
// once; every solve starts from the reference points, so the result depends only on the
// pose.
//
// Slip points keep only their tangential components as unknowns (d = T a, T an orthonormal
// tangent basis of their slip planes), which keeps the system symmetric positive definite.
// On a 2D mesh (empty patches), the points joined by an edge along the empty direction
// share one unknown, so the two layers of points move identically, bit for bit.
// The system is solved by conjugate gradients preconditioned with aggregation multigrid
// (solver/linearSolvers/AggregationMultigrid.h). The diagonal (Jacobi) preconditioner used
// before needed hundreds of iterations a solve, and the solves took 81 % of the run time of
// a sphere falling through a tall axisymmetric tank (4,080 cells); Eigen's incomplete
// Cholesky had cut the iterations by only ~15 % at four times the cost per iteration.

#include <memory>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"
#include "solver/meshMotion/BodyPose.h"
#include "solver/meshMotion/MotionBoundary.h"

namespace keelson {

struct DisplacementSolveReport {
    int iterations = 0;
    Scalar relativeResidual = 0;
};

class PointDisplacementLaplacian {
public:
    // `cellDiffusivity` is gamma per cell (positive). Throws std::invalid_argument if a
    // diffusivity is not positive and finite.
    PointDisplacementLaplacian(const PolyMesh& referenceMesh, const MotionBoundary& boundary,
                               const ScalarList& cellDiffusivity, Scalar tolerance,
                               int maxIterations);
    ~PointDisplacementLaplacian();
    PointDisplacementLaplacian(const PointDisplacementLaplacian&) = delete;
    PointDisplacementLaplacian& operator=(const PointDisplacementLaplacian&) = delete;

    // Displacement of every point for the body at `pose`: exactly rigid on moving patches,
    // zero on fixed ones. The report gives the iterations and worst residual of the twelve
    // solves made at construction, which every pose but the start pose combines (the
    // constructor throws std::runtime_error if one of them does not converge).
    VectorList displacements(const BodyPose& pose, DisplacementSolveReport& report) const;

    Label nUnknowns() const;

private:
    struct System;
    static void solveBasis(System& s);
    std::unique_ptr<System> system_;
};

}  // namespace keelson
