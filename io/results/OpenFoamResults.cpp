#include "io/results/OpenFoamResults.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "io/openfoam/FieldReader.h"
#include "io/openfoam/FoamFileData.h"
#include "io/openfoam/FoamInput.h"
#include "io/openfoam/PolyMeshReader.h"
#include "io/results/ResultsLayout.h"
#include "io/results/ResultsWriter.h"

namespace keelson::results {

namespace {

namespace fs = std::filesystem;

// A folder name that is a time: the whole name reads as a number.
bool timeOfFolder(const std::string& name, double& time)
{
    const char* end = name.data() + name.size();
    const auto [ptr, ec] = std::from_chars(name.data(), end, time);
    return ec == std::errc() && ptr == end;
}

// The sub-folders of `dir` named by a time, in time order.
std::vector<std::pair<double, fs::path>> timeFolders(const fs::path& dir)
{
    std::vector<std::pair<double, fs::path>> times;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        double t = 0;
        if (e.is_directory() && timeOfFolder(e.path().filename().string(), t)) {
            times.emplace_back(t, e.path());
        }
    }
    std::sort(times.begin(), times.end());
    return times;
}

// The values on every boundary face (the writer wants the empty patches' too): a patch's
// own `value` where the field file gives one for each of its faces (or a uniform one),
// else the value of the face's cell (zeroGradient, empty and the like).
template <class T>
std::vector<T> boundaryValues(const PolyMesh& mesh, const openfoam::FieldValues<T>& field)
{
    const Label nInternal = mesh.nInternalFaces();
    std::vector<T> faces(static_cast<std::size_t>(mesh.nFaces() - nInternal));
    for (const Patch& patch : mesh.patches()) {
        const auto given = field.patches.find(patch.name);
        const std::vector<T>* values = given == field.patches.end() ? nullptr : &given->second;
        const bool perFace = values && static_cast<Label>(values->size()) == patch.size;
        const bool uniform = values && values->size() == 1;
        for (Label i = 0; i < patch.size; ++i) {
            const Label f = patch.start + i;
            faces[static_cast<std::size_t>(f - nInternal)] =
                perFace   ? (*values)[static_cast<std::size_t>(i)]
                : uniform ? values->front()
                          : field.cells[static_cast<std::size_t>(mesh.owner()[f])];
        }
    }
    return faces;
}

// The water volume the run wrote each step (postProcessing/waterVolume/<start>/
// volFieldValue.dat, one folder per start of the run), later starts replacing the rows
// from their start time on.
std::map<double, double> waterVolumes(const fs::path& foamCase)
{
    std::map<double, double> rows;
    const fs::path root = foamCase / "postProcessing" / "waterVolume";
    std::error_code ec;
    if (!fs::is_directory(root, ec)) return rows;
    for (const auto& [start, folder] : timeFolders(root)) {
        const fs::path file = folder / "volFieldValue.dat";
        std::ifstream in(file);
        if (!in) continue;
        rows.erase(rows.lower_bound(start), rows.end());
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            if (line.empty() || line[0] == '#') continue;
            std::istringstream values(line);
            double t = 0, v = 0;
            if (!(values >> t >> v)) {
                throw std::runtime_error(file.string() + ":" + std::to_string(number) +
                                         ": expected a time and a volume, found '" + line + "'");
            }
            rows[t] = v;
        }
    }
    return rows;
}

}  // namespace

OpenFoamResults importOpenFoamResults(const fs::path& foamCase, const fs::path& resultsDir,
                                      const std::string& caseName,
                                      const std::function<void(const std::string&)>& log)
{
    const auto say = [&](const std::string& line) {
        if (log) log(line);
    };
    std::error_code ec;
    if (!fs::is_directory(foamCase / "constant" / "polyMesh", ec)) {
        throw std::runtime_error(foamCase.string() +
                                 ": not an OpenFOAM case (no constant/polyMesh folder)");
    }
    if (fs::exists(resultsDir, ec) && !fs::is_empty(resultsDir, ec)) {
        throw std::runtime_error(resultsDir.string() +
                                 ": the folder exists and is not empty; read the results into a "
                                 "new folder (nothing in this one was changed)");
    }
    std::vector<std::pair<double, fs::path>> times = timeFolders(foamCase);
    std::erase_if(
        times, [](const auto& t) { return !openfoam::foamFileExists(t.second / "alpha.water"); });
    if (times.empty()) {
        if (fs::is_directory(foamCase / "processor0", ec)) {
            throw std::runtime_error(foamCase.string() +
                                     ": the results are still in the processor folders; run "
                                     "`reconstructPar` in the case first");
        }
        throw std::runtime_error(foamCase.string() + ": no time folder holds alpha.water");
    }

    PolyMesh mesh = openfoam::readPolyMesh(foamCase / "constant" / "polyMesh");
    const Vec3 gravity = openfoam::foamFileExists(foamCase / "constant" / "g")
                             ? openfoam::readUniformVector(foamCase / "constant" / "g")
                             : Vec3(0, 0, -9.81);
    say("mesh: " + std::to_string(mesh.nCells()) + " cells, " +
        std::to_string(mesh.patches().size()) + " patches; " + std::to_string(times.size()) +
        " time folders with alpha.water");

    OpenFoamResults result;
    result.cells = mesh.nCells();
    // A reading that fails half-way leaves no half-written folder behind (it was new or
    // empty).
    struct RemoveUnlessDone {
        const fs::path& dir;
        bool done = false;
        ~RemoveUnlessDone()
        {
            std::error_code ignored;
            if (!done) fs::remove_all(dir, ignored);
        }
    } cleanUp{resultsDir};
    ResultsWriter writer(resultsDir, caseName, gravity);
    const std::pair<const char*, const char*> scalars[] = {{"alpha.water", fieldNames::alpha},
                                                           {"p_rgh", fieldNames::pressureRgh},
                                                           {"p", fieldNames::pressure}};
    for (const auto& [time, folder] : times) {
        // A moving mesh writes its points at every time (TIME/polyMesh/points).
        if (openfoam::foamFileExists(folder / "polyMesh" / "points")) {
            openfoam::FoamFileData data =
                openfoam::readFoamFileData(folder / "polyMesh" / "points");
            openfoam::FoamInput in(data.path.string(), std::move(data.bytes));
            VectorList points = in.readVectorList();
            if (static_cast<Label>(points.size()) != mesh.nPoints()) {
                in.fail(std::to_string(points.size()) + " points for a mesh of " +
                        std::to_string(mesh.nPoints()));
            }
            mesh.movePoints(points);
        }
        std::vector<ScalarList> cellScalars, faceScalars;
        std::vector<std::string> names;
        for (const auto& [file, name] : scalars) {
            if (!openfoam::foamFileExists(folder / file)) continue;
            openfoam::FieldValues<Scalar> field =
                openfoam::readScalarField(folder / file, mesh.nCells());
            faceScalars.push_back(boundaryValues(mesh, field));
            cellScalars.push_back(std::move(field.cells));
            names.emplace_back(name);
        }
        VectorList U, UFaces;
        const bool hasU = openfoam::foamFileExists(folder / "U");
        if (hasU) {
            openfoam::FieldValues<Vec3> field =
                openfoam::readVectorField(folder / "U", mesh.nCells());
            UFaces = boundaryValues(mesh, field);
            U = std::move(field.cells);
        }
        FieldSet cells, faces;
        for (std::size_t k = 0; k < names.size(); ++k) {
            cells.scalars.emplace_back(names[k], &cellScalars[k]);
            faces.scalars.emplace_back(names[k], &faceScalars[k]);
        }
        if (hasU) {
            cells.vectors.emplace_back(fieldNames::velocity, &U);
            faces.vectors.emplace_back(fieldNames::velocity, &UFaces);
            names.emplace_back(fieldNames::velocity);
        }
        writer.write(time, mesh, cells, faces);
        result.times.push_back(time);
        for (const std::string& n : names) {
            if (std::find(result.fields.begin(), result.fields.end(), n) == result.fields.end()) {
                result.fields.push_back(n);
            }
        }
        std::ostringstream line;
        line << "t = " << time << " s: " << names.size() << " fields from " << folder.string();
        say(line.str());
    }

    const std::map<double, double> volumes = waterVolumes(foamCase);
    if (!volumes.empty()) {
        std::ofstream out(monitorsFile(resultsDir));
        out << "# the water volume interFoam wrote each step (postProcessing/waterVolume)\n";
        out << "time [s],waterVolume [m^3]\n";
        out.precision(12);
        for (const auto& [t, v] : volumes) out << t << ',' << v << '\n';
        if (!out) throw std::runtime_error(monitorsFile(resultsDir).string() + ": cannot write");
        result.waterVolumeRows = static_cast<int>(volumes.size());
    }
    cleanUp.done = true;
    return result;
}

}  // namespace keelson::results
