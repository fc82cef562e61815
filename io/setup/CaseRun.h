#pragma once
// A case made ready to run: the mesh, fields, boundary conditions and solver settings
// built from a validated case document, and the run's outputs (fields as VTU + PVD,
// monitors CSV, log) registered as callbacks on the Simulation. Both keelson-batch and
// the GUI's run controller drive a CaseRun; the GUI adds its own callbacks (snapshots
// for live plots and the 3D view) before it calls run().

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "solver/algorithms/TwoPhasePimple.h"
#include "solver/forces/WallShear.h"
#include "solver/mesh/PolyMesh.h"
#include "solver/simulation/Simulation.h"

namespace keelson {

class CasePropulsion;
class MonitorWriter;
class MeshMotion;
class RigidBody;
class RigidBodyCoupling;
namespace results {
class ResultsWriter;
}

// Thrown for a case that is valid JSON but cannot be set up (a boundary condition names a
// patch the mesh lacks, a patch has no condition, a mesh file is missing ...). The message
// names the file, the JSON path and the reason.
class CaseSetupError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws CaseSetupError as "CASE.json: POINTER: reason": the case file's name, the JSON
// pointer of the entry at fault and why (the form of every set-up error).
[[noreturn]] void throwCaseSetupError(const std::filesystem::path& caseFile,
                                      const std::string& pointer, const std::string& reason);

struct CaseRunOptions {
    std::filesystem::path resultsDirectory;  // empty: the case's output.directory
    int threads = 0;                         // 0: the case's solver.threads (0 = all cores)
    bool writeFields = true;
    // False: nothing is written at all (no results folder, monitors or fields), for
    // commands that only need the case set up (check, export-openfoam).
    bool createOutputs = true;
    std::function<void(const std::string&)> log;  // progress and log lines (may be empty)
};

class CaseRun {
public:
    // Builds everything from a loaded, validated case document; `caseFile` locates
    // relative paths. Throws CaseSetupError.
    CaseRun(const nlohmann::json& caseDocument, const std::filesystem::path& caseFile,
            CaseRunOptions options = {});
    ~CaseRun();
    CaseRun(const CaseRun&) = delete;
    CaseRun& operator=(const CaseRun&) = delete;

    const std::string& name() const { return name_; }
    const PolyMesh& mesh() const { return *mesh_; }
    TwoPhasePimple& model() { return *model_; }
    Simulation& simulation() { return *simulation_; }
    // The moving body of a case with a "motion" section, or null.
    const RigidBodyCoupling* bodyCoupling() const { return coupling_.get(); }
    // The actuator disks of a case with a "propulsion" section, or null.
    const CasePropulsion* propulsion() const { return propulsion_.get(); }
    const std::filesystem::path& resultsDirectory() const { return resultsDirectory_; }
    std::filesystem::path monitorsFile() const;
    std::filesystem::path fieldsCollection() const;  // the .pvd
    std::filesystem::path logFile() const;

    // Writes the current fields now (also used to keep the last good state on stop).
    void writeFields();
    // τ_w and y+ on the wall patches now (solver/forces/WallShear.h).
    WallShear wallShearNow() const;

private:
    void logWallYPlus(const WallShear& shear) const;

    std::string name_;
    std::unique_ptr<PolyMesh> mesh_;
    std::unique_ptr<TwoPhasePimple> model_;
    std::unique_ptr<RigidBody> body_;
    std::unique_ptr<MeshMotion> meshMotion_;
    std::unique_ptr<RigidBodyCoupling> coupling_;
    std::unique_ptr<CasePropulsion> propulsion_;
    std::unique_ptr<Simulation> simulation_;
    std::filesystem::path resultsDirectory_;
    std::unique_ptr<MonitorWriter> monitors_;
    std::unique_ptr<results::ResultsWriter> fields_;
    std::vector<std::string> outputFields_;  // /output/fields: what writeFields() writes
    CaseRunOptions options_;
};

}  // namespace keelson
