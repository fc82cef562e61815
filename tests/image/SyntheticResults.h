#pragma once
// Synthetic results folders for image tests, unit tests and the render benchmark, written
// through Keelson's own ResultsWriter (solver results do not exist yet, and figures must not
// change when the solver does). The fields are smooth closed-form stand-ins, not physics:
//  - damBreak2D: OpenFOAM's damBreak tank (0.584 m square, 2D in x-y, gravity -y) with a
//    collapsing water column h(x) = h_b (1 - x / x_f)^0.8 holding the initial column's area,
//    a velocity field and hydrostatic pressure under it;
//  - tank3D: a box tank sloshing in its first modes along and across, gravity -z;
//  - monitors.csv with residuals, forces, moments, motions, water volume;
//  - front.csv, a computed front position Z(T), and reference.csv, points to compare with.
// Header-only (inline) so single-file unit tests can include it too.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/results/ResultsWriter.h"
#include "tests/image/HexBlockMesh.h"

namespace keelson::testing {

// Fraction of the cell [x0,x1] x [y0,y1] below the curve y = h(x), by 8 x 8 sub-samples.
template <class Height>
double fractionBelow(double x0, double x1, double y0, double y1, Height h)
{
    int below = 0;
    for (int i = 0; i < 8; ++i) {
        const double x = x0 + (i + 0.5) / 8 * (x1 - x0);
        const double height = h(x);
        for (int j = 0; j < 8; ++j) {
            if (y0 + (j + 0.5) / 8 * (y1 - y0) < height) ++below;
        }
    }
    return below / 64.0;
}

struct DamBreakShape {
    double a = 0.146;            // initial column width (damBreak: 0.1461 m); height 2a
    double front = 2.5 * 0.146;  // surge front x_f at the drawn time
    // h_b from the column's area: integral of h_b (1 - x/x_f)^0.8 over [0, x_f] = 2 a^2.
    double backHeight() const { return 1.8 * 2.0 * a * a / front; }
    double height(double x) const
    {
        return x >= front ? 0.0 : backHeight() * std::pow(1.0 - x / front, 0.8);
    }
};

inline PolyMesh damBreakMesh(Label nx, Label ny)
{
    HexBlock block;
    block.min = Vec3(0, 0, -0.0073);
    block.max = Vec3(0.584, 0.584, 0.0073);
    block.cells = {nx, ny, 1};
    block.sides = {
        std::pair{"leftWall", PatchType::Wall},      std::pair{"rightWall", PatchType::Wall},
        std::pair{"lowerWall", PatchType::Wall},     std::pair{"atmosphere", PatchType::Patch},
        std::pair{"frontAndBack", PatchType::Empty}, std::pair{"frontAndBack", PatchType::Empty}};
    return buildHexBlock(block);
}

// Writes <dir>/fields/damBreak*.{pvd,vtu,vtp} at the given times; the front advances with
// time so every write differs.
inline void writeDamBreak2D(const std::filesystem::path& dir, Label nx, Label ny,
                            const std::vector<double>& times)
{
    const PolyMesh mesh = damBreakMesh(nx, ny);
    const double g = 9.81, rho = 1000.0;
    results::ResultsWriter writer(dir, "damBreak", Vec3(0, -g, 0));
    for (double t : times) {
        DamBreakShape shape;
        shape.front = shape.a * (1.0 + 4.0 * t);
        ScalarList alpha(mesh.nCells()), p(mesh.nCells()), pRgh(mesh.nCells());
        VectorList U(mesh.nCells());
        const double dx = 0.584 / nx, dy = 0.584 / ny;
        for (Label c = 0; c < mesh.nCells(); ++c) {
            const Vec3& x = mesh.cellCentres()[c];
            alpha[c] = fractionBelow(x.x() - dx / 2, x.x() + dx / 2, x.y() - dy / 2, x.y() + dy / 2,
                                     [&](double s) { return shape.height(s); });
            const double h = shape.height(x.x());
            const double depth = std::max(h - x.y(), 0.0);
            p[c] = rho * g * depth;
            pRgh[c] = p[c] + rho * g * x.y() * alpha[c];
            // Water moves fastest at the front (x / x_f) and sinks near its surface; the air
            // above drifts slowly along.
            const double speed =
                std::sqrt(2 * g * shape.backHeight()) * std::min(x.x() / shape.front, 1.0);
            const double depthFraction = h > 0 ? std::clamp(x.y() / h, 0.0, 1.0) : 1.0;
            const Vec3 water = speed * Vec3(1.0, -0.5 * depthFraction, 0.0);
            const Vec3 air = 0.1 * speed * Vec3(1.0, 0.2, 0.0);
            U[c] = alpha[c] * water + (1.0 - alpha[c]) * air;
        }
        writer.write(t, mesh, {{{"alpha", &alpha}, {"p", &p}, {"p_rgh", &pRgh}}, {{"U", &U}}});
    }
}

// A box tank [-1, 1] x [-0.5, 0.5] x [-0.6, 0.2], its surface tilted by sloshing.
inline void writeTank3D(const std::filesystem::path& dir, Label nx, Label ny, Label nz)
{
    HexBlock block;
    block.min = Vec3(-1.0, -0.5, -0.6);
    block.max = Vec3(1.0, 0.5, 0.2);
    block.cells = {nx, ny, nz};
    block.sides = {std::pair{"walls", PatchType::Wall},  std::pair{"walls", PatchType::Wall},
                   std::pair{"walls", PatchType::Wall},  std::pair{"walls", PatchType::Wall},
                   std::pair{"bottom", PatchType::Wall}, std::pair{"atmosphere", PatchType::Patch}};
    const PolyMesh mesh = buildHexBlock(block);
    const double pi = 3.14159265358979323846;
    // The first sloshing modes along and across the tank (wavelengths 2L and 2B).
    const auto surface = [&](double x, double y) {
        return 0.06 * std::sin(pi * x / 2.0) + 0.02 * std::sin(pi * y / 1.0);
    };
    const double dz = 0.8 / nz;
    ScalarList alpha(mesh.nCells()), p(mesh.nCells()), pRgh(mesh.nCells());
    VectorList U(mesh.nCells());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vec3& x = mesh.cellCentres()[c];
        const double zs = surface(x.x(), x.y());
        alpha[c] = std::clamp((zs - (x.z() - dz / 2)) / dz, 0.0, 1.0);
        p[c] = 1000.0 * 9.81 * std::max(zs - x.z(), 0.0);
        pRgh[c] = p[c] + 1000.0 * 9.81 * x.z() * alpha[c];
        U[c] = Vec3(0.2 * std::sin(pi * x.x() / 2.0), 0.0, -0.1 * std::cos(pi * x.x() / 2.0)) *
               alpha[c];
    }
    results::ResultsWriter writer(dir, "tank", Vec3(0, 0, -9.81));
    writer.write(1.25, mesh, {{{"alpha", &alpha}, {"p", &p}, {"p_rgh", &pRgh}}, {{"U", &U}}});
}

inline void writeMonitorsCsv(const std::filesystem::path& file)
{
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file);
    out << "# synthetic monitors (tests/image/SyntheticResults.h)\n"
        << "time [s],deltaT [s],Courant [-],residual:Ux [-],residual:Uy [-],residual:p_rgh [-],"
           "residual:alpha [-],waterVolume [m^3],force:hull.Fx [N],force:hull.Fz [N],"
           "moment:hull.My [N m],motion:hull.heave [m],motion:hull.pitch [deg]\n";
    for (int i = 0; i <= 200; ++i) {
        const double t = 0.005 * i;
        const double decay = std::exp(-4.0 * t);
        char line[512];
        std::snprintf(
            line, sizeof line, "%.4f,%.3e,%.4f,%.4e,%.4e,%.4e,%.4e,%.8f,%.4f,%.4f,%.4f,%.6f,%.5f\n",
            t, 1e-3 * (1 + 0.5 * t), 0.4 + 0.3 * (1 - decay),
            2e-2 * decay * (1.2 + 0.2 * std::sin(60 * t)),
            1e-2 * decay * (1.1 + 0.3 * std::cos(45 * t)),
            5e-2 * std::exp(-6.0 * t) * (1.3 + 0.2 * std::sin(80 * t)),
            1e-4 * decay * (1.0 + 0.5 * std::sin(30 * t)), 0.0426 + 1e-7 * t,
            -35.0 + 10.0 * decay * std::cos(12 * t), 950.0 + 40.0 * decay * std::sin(9 * t),
            12.0 * decay * std::sin(7 * t), -0.012 * (1 - decay) + 0.003 * decay * std::sin(8 * t),
            0.35 * (1 - decay) + 0.1 * decay * std::cos(8 * t));
        out << line;
    }
    if (!out) throw std::runtime_error("cannot write " + file.string());
}

// A computed curve and reference points in the style of the dam-break front comparison.
inline void writeComparisonCsvs(const std::filesystem::path& dir)
{
    std::filesystem::create_directories(dir);
    std::ofstream computed(dir / "front.csv");
    computed << "T [-],Z [-]\n";
    for (int i = 0; i <= 60; ++i) {
        const double T = 0.05 * i;
        computed << T << "," << 1.0 + 0.33 * T * T + 0.12 * T << "\n";
    }
    std::ofstream reference(dir / "reference.csv");
    reference << "# synthetic reference points\nseries,T,Z\n";
    const double points[][2] = {{0.4, 1.1}, {0.8, 1.33}, {1.2, 1.6}, {1.6, 2.05},
                                {2.0, 2.6}, {2.4, 3.2},  {2.8, 3.95}};
    for (const auto& pt : points) reference << "1," << pt[0] << "," << pt[1] << "\n";
    reference << "2,1.0,9.0\n";  // another series, left out by where=series=1
    if (!computed || !reference) throw std::runtime_error("cannot write the comparison CSVs");
}

}  // namespace keelson::testing
