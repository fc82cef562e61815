#pragma once
// The monitors CSV of a run (layout in io/results/ResultsLayout.h): one row per time step
// with time, Δt, Courant numbers, residuals, water volume, probes, water-height gauges and
// surge fronts. Rows are flushed as they are written so a stopped run keeps its history.

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "solver/simulation/Simulation.h"

namespace keelson {

// A point probe: the value of a field in the cell whose centre is nearest the location.
struct ProbeMonitor {
    std::string name;
    std::string field;  // "p", "p_rgh", "alpha", "U" (magnitude), "Ux", "Uy", "Uz"
    Label cell = -1;
};

// Samples α along a line: `height` integrates α along it (water depth for a vertical
// gauge), `front` is the distance to the last sample where α ≥ 0.5 (the surge front).
struct LineMonitor {
    enum class Kind { Height, Front };
    std::string name;
    Kind kind = Kind::Height;
    std::vector<Label> cells;  // nearest cell of each sample point
    Scalar length = 0;         // [m]
};

class MonitorWriter {
public:
    // Further columns (e.g. a moving body's motions and loads): names with units, in the
    // same order on every call; asked once for the header and once per row.
    using ExtraColumns = std::function<std::vector<std::pair<std::string, Scalar>>()>;

    // `waterVolume`: whether the water volume has a column (the case's
    // /monitors/waterVolume; a single-phase case has no use for it).
    MonitorWriter(const std::filesystem::path& file, std::vector<ProbeMonitor> probes,
                  std::vector<LineMonitor> lines, std::vector<std::string> residualFields,
                  bool waterVolume = true, ExtraColumns extraColumns = {});

    void write(const TwoPhasePimple& model, const StepReport& report);
    const std::filesystem::path& file() const { return file_; }

    static Scalar lineValue(const LineMonitor& line, const ScalarList& alpha);

private:
    std::filesystem::path file_;
    std::ofstream out_;
    std::vector<ProbeMonitor> probes_;
    std::vector<LineMonitor> lines_;
    std::vector<std::string> residualFields_;
    bool waterVolume_ = true;
    ExtraColumns extraColumns_;
};

// Index of the cell whose centre is nearest `point`.
Label nearestCell(const PolyMesh& mesh, const Vec3& point);
// nearestCell for each of `points`, the points shared out among the threads (a line
// monitor has a hundred points or more, each a search over every cell).
LabelList nearestCells(const PolyMesh& mesh, const VectorList& points);

}  // namespace keelson
