#include "io/setup/MonitorWriter.h"

#include <iomanip>
#include <limits>
#include <stdexcept>

namespace keelson {

Label nearestCell(const PolyMesh& mesh, const Vec3& point)
{
    Label best = -1;
    Scalar bestDistance = std::numeric_limits<Scalar>::max();
    const auto& C = mesh.cellCentres();
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Scalar d = (C[c] - point).squaredNorm();
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

LabelList nearestCells(const PolyMesh& mesh, const VectorList& points)
{
    LabelList cells(points.size());
    const auto n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) cells[i] = nearestCell(mesh, points[i]);
    return cells;
}

namespace {

std::string unitOf(const std::string& field)
{
    if (field == "p" || field == "p_rgh") return "Pa";
    if (field == "alpha") return "-";
    return "m/s";
}

}  // namespace

MonitorWriter::MonitorWriter(const std::filesystem::path& file, std::vector<ProbeMonitor> probes,
                             std::vector<LineMonitor> lines,
                             std::vector<std::string> residualFields, bool waterVolume,
                             ExtraColumns extraColumns)
    : file_(file),
      probes_(std::move(probes)),
      lines_(std::move(lines)),
      residualFields_(std::move(residualFields)),
      waterVolume_(waterVolume),
      extraColumns_(std::move(extraColumns))
{
    std::filesystem::create_directories(file_.parent_path());
    out_.open(file_);
    if (!out_) throw std::runtime_error(file_.string() + ": cannot be written");
    out_ << "time [s],deltaT [s],Courant [-],interfaceCourant [-]";
    for (const std::string& f : residualFields_) out_ << ",residual:" << f << " [-]";
    out_ << ",pressureIterations [-],continuityError [-],alphaMin [-],alphaMax [-]";
    if (waterVolume_) out_ << ",waterVolume [m^3]";
    for (const ProbeMonitor& p : probes_) {
        out_ << ",probe:" << p.name << "." << p.field << " [" << unitOf(p.field) << "]";
    }
    for (const LineMonitor& l : lines_) {
        out_ << "," << (l.kind == LineMonitor::Kind::Height ? "gauge:" : "front:") << l.name
             << " [m]";
    }
    if (extraColumns_) {
        for (const auto& [name, value] : extraColumns_()) out_ << ',' << name;
    }
    out_ << ",wallTime [s]\n";
    out_ << std::setprecision(10);
    out_.flush();
}

Scalar MonitorWriter::lineValue(const LineMonitor& line, const ScalarList& alpha)
{
    const std::size_t n = line.cells.size();
    if (n < 2) return 0;
    const Scalar ds = line.length / static_cast<Scalar>(n - 1);
    if (line.kind == LineMonitor::Kind::Height) {
        // Trapezoidal integral of α along the line.
        Scalar h = 0;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            h += 0.5 * (alpha[line.cells[i]] + alpha[line.cells[i + 1]]) * ds;
        }
        return h;
    }
    // Front: where α last crosses 0.5 going along the line, interpolated linearly.
    Scalar front = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const Scalar a0 = alpha[line.cells[i]], a1 = alpha[line.cells[i + 1]];
        if (a0 >= 0.5 && a1 < 0.5) front = (static_cast<Scalar>(i) + (a0 - 0.5) / (a0 - a1)) * ds;
        if (a1 >= 0.5 && i + 2 == n) front = line.length;
    }
    return front;
}

void MonitorWriter::write(const TwoPhasePimple& model, const StepReport& report)
{
    out_ << report.time << ',' << report.deltaT << ',' << report.courant << ','
         << report.interfaceCourant;
    int pressureIterations = 0;
    for (const std::string& f : residualFields_) {
        // The first solve of a field in the step carries its initial residual.
        double residual = 0;
        for (const SolverPerformance& s : report.diagnostics.solves) {
            if (s.field == f) {
                residual = s.initialResidual;
                break;
            }
        }
        out_ << ',' << residual;
    }
    for (const SolverPerformance& s : report.diagnostics.solves) {
        if (s.field == "p_rgh") pressureIterations += s.iterations;
    }
    out_ << ',' << pressureIterations << ',' << report.diagnostics.continuityError << ','
         << report.diagnostics.alphaMin << ',' << report.diagnostics.alphaMax;
    if (waterVolume_) out_ << ',' << report.waterVolume;
    for (const ProbeMonitor& p : probes_) {
        Scalar v = 0;
        if (p.field == "p") v = model.p()[p.cell];
        else if (p.field == "p_rgh") v = model.pRgh()[p.cell];
        else if (p.field == "alpha") v = model.alpha()[p.cell];
        else if (p.field == "Ux") v = model.U()[p.cell].x();
        else if (p.field == "Uy") v = model.U()[p.cell].y();
        else if (p.field == "Uz") v = model.U()[p.cell].z();
        else v = model.U()[p.cell].norm();
        out_ << ',' << v;
    }
    for (const LineMonitor& l : lines_) out_ << ',' << lineValue(l, model.alpha().internal());
    if (extraColumns_) {
        for (const auto& [name, value] : extraColumns_()) out_ << ',' << value;
    }
    out_ << ',' << report.wallSeconds << '\n';
    out_.flush();
}

}  // namespace keelson
