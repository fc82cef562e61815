#include "solver/mesh/MeshCheck.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace keelson {

namespace {

// Keeps the n defects with the largest value (or the smallest, if `smallest`).
class WorstList {
public:
    WorstList(std::size_t n, bool smallest) : n_(n), smallest_(smallest) {}

    void offer(const MeshDefect& d)
    {
        if (n_ == 0) return;
        if (list_.size() == n_ && !worse(d, list_.back())) return;
        const auto at = std::upper_bound(list_.begin(), list_.end(), d,
                                         [this](const MeshDefect& a, const MeshDefect& b) {
                                             return worse(a, b);
                                         });
        list_.insert(at, d);
        if (list_.size() > n_) list_.pop_back();
    }
    std::vector<MeshDefect> take() { return std::move(list_); }

private:
    bool worse(const MeshDefect& a, const MeshDefect& b) const
    {
        return smallest_ ? a.value < b.value : a.value > b.value;
    }
    std::size_t n_;
    bool smallest_;
    std::vector<MeshDefect> list_;
};

constexpr Scalar degreesPerRadian = 180.0 / std::numbers::pi;

// Skewness of a face whose centre should lie on the line from `centre` along `d`.
Scalar skewness(const PolyMesh& mesh, Label f, const Vec3& centre, const Vec3& d,
                Scalar minimumExtent)
{
    const Vec3& cf = mesh.faceCentres()[f];
    const Vec3& s = mesh.faceAreas()[f];
    const Vec3 toFace = cf - centre;
    const Scalar sd = s.dot(d);
    if (sd == 0) return std::numeric_limits<Scalar>::infinity();
    // From the point where the line meets the face plane to the face centre.
    const Vec3 sv = toFace - (s.dot(toFace) / sd) * d;
    const Scalar magSv = sv.norm();
    if (magSv == 0) return 0;
    const Vec3 direction = sv / magSv;
    Scalar extent = minimumExtent;
    for (Label p : mesh.faces()[f]) {
        extent = std::max(extent, std::abs(direction.dot(mesh.points()[p] - cf)));
    }
    return extent > 0 ? magSv / extent : std::numeric_limits<Scalar>::infinity();
}

void writeDefects(std::ostream& os, const std::vector<MeshDefect>& defects, const char* what)
{
    for (const MeshDefect& d : defects) {
        os << "      ";
        if (d.face >= 0) os << "face " << d.face << " of ";
        os << "cell " << d.cell << " at (" << d.location.x() << ' ' << d.location.y() << ' '
           << d.location.z() << "): " << what << ' ' << d.value << '\n';
    }
}

}  // namespace

MeshCheckReport checkMesh(const PolyMesh& mesh, const MeshCheckOptions& options)
{
    MeshCheckReport r;
    r.options = options;
    r.nPoints = mesh.nPoints();
    r.nFaces = mesh.nFaces();
    r.nInternalFaces = mesh.nInternalFaces();
    r.nCells = mesh.nCells();
    const std::size_t nWorst = options.nWorst;

    const LabelList& owner = mesh.owner();
    const LabelList& neighbour = mesh.neighbour();
    const VectorList& areas = mesh.faceAreas();
    const ScalarList& magAreas = mesh.faceAreaMagnitudes();
    const VectorList& faceCentres = mesh.faceCentres();
    const VectorList& cellCentres = mesh.cellCentres();
    const ScalarList& volumes = mesh.cellVolumes();

    for (Label f = 0; f < r.nInternalFaces; ++f) {
        bool inOrder = owner[f] < neighbour[f];
        if (f > 0) {
            inOrder = inOrder && (owner[f - 1] < owner[f] ||
                                  (owner[f - 1] == owner[f] && neighbour[f - 1] < neighbour[f]));
        }
        if (!inOrder) {
            ++r.nFacesOutOfOrder;
            if (r.facesOutOfOrder.size() < nWorst) {
                r.facesOutOfOrder.push_back(
                    {owner[f], f, faceCentres[f], static_cast<Scalar>(neighbour[f])});
            }
        }
    }

    // Face areas; cells' closedness sums.
    VectorList sumAreas(r.nCells, Vec3::Zero());
    ScalarList sumMagAreas(r.nCells, 0.0);
    r.minFaceArea = r.nFaces > 0 ? std::numeric_limits<Scalar>::max() : 0.0;
    for (Label f = 0; f < r.nFaces; ++f) {
        r.minFaceArea = std::min(r.minFaceArea, magAreas[f]);
        r.maxFaceArea = std::max(r.maxFaceArea, magAreas[f]);
        if (!(magAreas[f] > 0)) {
            ++r.nZeroAreaFaces;
            if (r.zeroAreaFaces.size() < nWorst) {
                r.zeroAreaFaces.push_back({owner[f], f, faceCentres[f], magAreas[f]});
            }
        }
        sumAreas[owner[f]] += areas[f];
        sumMagAreas[owner[f]] += magAreas[f];
        if (f < r.nInternalFaces) {
            sumAreas[neighbour[f]] -= areas[f];
            sumMagAreas[neighbour[f]] += magAreas[f];
        }
    }

    WorstList open(nWorst, false);
    WorstList smallest(nWorst, true);
    r.minVolume = r.nCells > 0 ? std::numeric_limits<Scalar>::max() : 0.0;
    r.maxVolume = r.nCells > 0 ? std::numeric_limits<Scalar>::lowest() : 0.0;
    for (Label c = 0; c < r.nCells; ++c) {
        const Scalar openness =
            sumMagAreas[c] > 0 ? sumAreas[c].norm() / sumMagAreas[c] : 1.0;
        r.maxOpenness = std::max(r.maxOpenness, openness);
        if (openness > options.opennessTolerance) {
            ++r.nOpenCells;
            open.offer({c, -1, cellCentres[c], openness});
        }
        r.minVolume = std::min(r.minVolume, volumes[c]);
        r.maxVolume = std::max(r.maxVolume, volumes[c]);
        r.totalVolume += volumes[c];
        if (!(volumes[c] > 0)) ++r.nNonPositiveVolumes;
        smallest.offer({c, -1, cellCentres[c], volumes[c]});
    }
    r.openCells = open.take();
    r.smallestVolumes = smallest.take();

    WorstList orientation(nWorst, true);
    WorstList nonOrth(nWorst, false);
    WorstList skew(nWorst, false);
    const Scalar cosWarning = std::cos(options.nonOrthogonalityWarning / degreesPerRadian);
    Scalar sumCosine = 0;
    for (Label f = 0; f < r.nFaces; ++f) {
        if (!(magAreas[f] > 0)) continue;
        const Vec3& cP = cellCentres[owner[f]];
        const bool internal = f < r.nInternalFaces;
        const Vec3 d = internal ? Vec3(cellCentres[neighbour[f]] - cP) : Vec3(faceCentres[f] - cP);
        const Scalar magD = d.norm();
        const Scalar cosine = magD > 0 ? d.dot(areas[f]) / (magD * magAreas[f]) : 0.0;
        if (!(cosine > 0)) {
            ++r.nWrongOrientation;
            orientation.offer({owner[f], f, faceCentres[f], cosine});
        }
        Scalar faceSkewness = 0;
        if (internal) {
            const Scalar angle = std::acos(std::clamp(cosine, -1.0, 1.0)) * degreesPerRadian;
            sumCosine += cosine;
            r.maxNonOrthogonality = std::max(r.maxNonOrthogonality, angle);
            if (cosine < cosWarning) ++r.nSevereNonOrthogonal;
            nonOrth.offer({owner[f], f, faceCentres[f], angle});
            faceSkewness = skewness(mesh, f, cP, d, 0.2 * magD);
        } else {
            const Vec3 n = areas[f] / magAreas[f];
            const Vec3 normalD = n * n.dot(d);
            faceSkewness = skewness(mesh, f, cP, normalD, 0.4 * normalD.norm());
        }
        r.maxSkewness = std::max(r.maxSkewness, faceSkewness);
        if (faceSkewness > options.skewnessWarning) ++r.nHighlySkew;
        skew.offer({owner[f], f, faceCentres[f], faceSkewness});
    }
    if (r.nInternalFaces > 0) {
        const Scalar meanCosine = std::clamp(sumCosine / r.nInternalFaces, -1.0, 1.0);
        r.averageNonOrthogonality = std::acos(meanCosine) * degreesPerRadian;
    }
    r.wrongOrientation = orientation.take();
    r.worstNonOrthogonal = nonOrth.take();
    r.worstSkewness = skew.take();
    return r;
}

bool MeshCheckReport::ok() const
{
    return nFacesOutOfOrder == 0 && nZeroAreaFaces == 0 && nOpenCells == 0 &&
           nNonPositiveVolumes == 0 && nWrongOrientation == 0;
}

bool MeshCheckReport::hasWarnings() const
{
    return nSevereNonOrthogonal > 0 || nHighlySkew > 0;
}

namespace {

void writeChecks(const MeshCheckReport& r, std::ostream& os, bool failedOnly)
{
    const auto line = [&](bool failed, const std::string& text,
                          const std::vector<MeshDefect>& defects, const char* what) {
        if (failedOnly && !failed) return;
        os << "  " << text << (failed ? "  ***FAILED" : "  OK") << '\n';
        if (failed) writeDefects(os, defects, what);
    };
    std::ostringstream s;
    s.precision(6);
    line(r.nFacesOutOfOrder > 0,
         "Face order: " + std::to_string(r.nFacesOutOfOrder) +
             " internal faces not in upper-triangular order",
         r.facesOutOfOrder, "neighbour");
    s << "Face areas: min " << r.minFaceArea << ", max " << r.maxFaceArea << ", "
      << r.nZeroAreaFaces << " zero";
    line(r.nZeroAreaFaces > 0, s.str(), r.zeroAreaFaces, "area");
    s.str("");
    s << "Closed cells: max openness " << r.maxOpenness << " (tolerance "
      << r.options.opennessTolerance << "), " << r.nOpenCells << " open";
    line(r.nOpenCells > 0, s.str(), r.openCells, "openness");
    s.str("");
    s << "Cell volumes: min " << r.minVolume << ", max " << r.maxVolume << ", total "
      << r.totalVolume << ", " << r.nNonPositiveVolumes << " not positive";
    line(r.nNonPositiveVolumes > 0, s.str(), r.smallestVolumes, "volume");
    line(r.nWrongOrientation > 0,
         "Face orientation: " + std::to_string(r.nWrongOrientation) +
             " faces whose area vector does not point out of the owner",
         r.wrongOrientation, "cos(d, S)");
    s.str("");
    s << "Non-orthogonality: max " << r.maxNonOrthogonality << " deg, average "
      << r.averageNonOrthogonality << " deg, " << r.nSevereNonOrthogonal << " faces above "
      << r.options.nonOrthogonalityWarning << " deg";
    if (!failedOnly) {
        os << "  " << s.str() << (r.nSevereNonOrthogonal > 0 ? "  (warning)" : "  OK") << '\n';
        if (r.nSevereNonOrthogonal > 0) writeDefects(os, r.worstNonOrthogonal, "degrees");
    }
    s.str("");
    s << "Skewness: max " << r.maxSkewness << ", " << r.nHighlySkew << " faces above "
      << r.options.skewnessWarning;
    if (!failedOnly) {
        os << "  " << s.str() << (r.nHighlySkew > 0 ? "  (warning)" : "  OK") << '\n';
        if (r.nHighlySkew > 0) writeDefects(os, r.worstSkewness, "skewness");
    }
}

}  // namespace

std::string MeshCheckReport::summary() const
{
    std::ostringstream os;
    os.precision(6);
    os << "Mesh: " << nCells << " cells, " << nFaces << " faces (" << nInternalFaces
       << " internal), " << nPoints << " points\n";
    writeChecks(*this, os, false);
    os << (ok() ? (hasWarnings() ? "Mesh OK, with warnings.\n" : "Mesh OK.\n")
                : "Mesh has errors.\n");
    return os.str();
}

std::string MeshCheckReport::errors() const
{
    if (ok()) return {};
    std::ostringstream os;
    os.precision(6);
    writeChecks(*this, os, true);
    return os.str();
}

void requireValidMesh(const PolyMesh& mesh, const std::string& what)
{
    const MeshCheckReport report = checkMesh(mesh);
    if (report.ok()) return;
    throw std::runtime_error(what + " is not a valid mesh (" + std::to_string(report.nCells) +
                             " cells):\n" + report.errors());
}

}  // namespace keelson
