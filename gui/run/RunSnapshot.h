#pragma once
// What a run hands to the GUI thread: copies made in the worker thread, never references
// to live solver arrays (DESIGN.md). They travel in shared_ptr<const ...> through queued
// signals, so the GUI may keep them as long as it likes.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <QMetaType>

#include <vtkSmartPointer.h>

#include "io/render/DiskOutline.h"
#include "solver/core/Types.h"

class vtkPolyData;
class vtkUnstructuredGrid;

namespace keelson::gui {

// One time step, as StepReport gives it.
struct StepSample {
    long step = 0;
    double time = 0;              // [s]
    double deltaT = 0;            // [s]
    double endTime = 0;           // [s]
    double courant = 0;           // [-]
    double interfaceCourant = 0;  // [-]
    double waterVolume = 0;       // [m^3]
    double wallSeconds = 0;       // since the run began [s]
    double continuityError = 0;   // [-]
    int linearSolves = 0;         // linear systems solved in the step
    // Initial residual of the first solve of each equation in the step (as OpenFOAM's logs
    // and residual plots report it), in the order the equations were first solved.
    std::vector<std::pair<std::string, double>> residuals;
};
using StepBatch = std::shared_ptr<const std::vector<StepSample>>;

// The cells and patches of the run's mesh as VTK data, made once in the worker; the GUI
// attaches each FieldSnapshot's arrays to a shallow copy.
struct MeshSnapshot {
    vtkSmartPointer<vtkUnstructuredGrid> cells;
    vtkSmartPointer<vtkPolyData> boundary;
    Vec3 gravity = Vec3(0, 0, -9.81);
    std::string caseName;
    std::string resultsDirectory;
};
using MeshSnapshotPtr = std::shared_ptr<const MeshSnapshot>;

// The cell fields at one time; on a moving mesh also where its points are then and the
// patches at that place (empty / null on a fixed mesh, whose MeshSnapshot stays valid),
// and where the actuator disks are then (empty when no disk rides on a moving body: the
// case's own placing holds).
struct FieldSnapshot {
    long step = 0;
    double time = 0;  // [s]
    ScalarList alpha, p, pRgh;
    VectorList U;
    VectorList points;
    vtkSmartPointer<vtkPolyData> boundary;
    std::vector<render::DiskOutline> disks;
};
using FieldSnapshotPtr = std::shared_ptr<const FieldSnapshot>;

enum class RunOutcome { Completed, Stopped, Failed };

}  // namespace keelson::gui

Q_DECLARE_METATYPE(keelson::gui::StepBatch)
Q_DECLARE_METATYPE(keelson::gui::MeshSnapshotPtr)
Q_DECLARE_METATYPE(keelson::gui::FieldSnapshotPtr)
Q_DECLARE_METATYPE(keelson::gui::RunOutcome)
