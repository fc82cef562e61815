#pragma once
// The one 3D scene of Keelson: it turns a result (cells with cell fields, and boundary
// patches) into VTK actors in a renderer. The GUI's 3D view and the headless figures both
// draw through it, so a figure looks the same on screen and in a batch run.
//
// Layers:
//  - free surface: the alpha = 0.5 iso-surface, coloured (viridis) by elevation against
//    gravity or by a field (|U|, p, p_rgh); on a 2D mesh also its trace on the mid-plane
//    as a line;
//  - slice: a plane through the cells (the mid-plane of a 2D mesh) coloured cell by cell
//    by alpha, |U|, p or p_rgh, with the alpha = 0.5 line on it and optional velocity
//    arrows on a regular grid;
//  - context: walls of the domain translucent grey, other walls (hull) opaque grey, the
//    domain's outline; on a 2D mesh the patches' traces as lines; or, with patchColours
//    (the GUI's view), each patch in its own colour with a legend of their names
//    (PatchColours.h);
//  - propellers: each actuator disk as an orange annulus R_H <= r <= R_P in its plane;
//  - wave damping: where each damping zone begins (DampingSurfaces.h), a translucent rose
//    surface with its edges;
//  - ship: the case's imported surfaces (the hull grey-blue, others light grey), the
//    hull's waterplane section translucent blue with its waterline, the towing-tank box
//    and its refinement regions as outlines (ShipDrawing.h); drawn with or without cells;
//  - annotations: a title, a colour bar with the field's name and unit.
// The scene never creates a render window and includes no OpenGL context code.
//
// build() is planScene() (ScenePlan.h: the VTK data, any thread) followed by show() (the
// actors, in the renderer's thread); a GUI may call the two apart.
//
// Example:
//   Scene scene(renderer);
//   scene.setData(cells, boundary);
//   scene.setOptions({.freeSurface = false, .sliceField = "U", .vectors = true,
//                     .title = "damBreak \u2014 t = 0.35 s"});
//   scene.build();
//   scene.setCamera(CameraPreset::Side);

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/render/ColourMap.h"
#include "io/render/DiskOutline.h"
#include "io/render/SceneCamera.h"
#include "io/render/ShipDrawing.h"
#include "solver/sources/WaveDamping.h"

class vtkLegendBoxActor;
class vtkPolyData;
class vtkRenderer;
class vtkUnstructuredGrid;

namespace keelson::render {

struct SceneOptions {
    bool freeSurface = true;
    std::string sliceField;  // "" for no slice, or "alpha", "U", "p", "p_rgh"
    bool vectors = false;
    bool patches = true;
    // Each patch in its own colour instead of context grey, and a legend naming them (the
    // GUI's view; figures keep the grey).
    bool patchColours = false;
    bool patchLegend = false;
    std::optional<Vec3> sliceOrigin;  // default: the centre of the domain
    std::optional<Vec3> sliceNormal;  // default: a 2D mesh's thickness direction, else transverse
    std::optional<Vec3> gravity;      // default: the results' "gravity", else (0, 0, -9.81)
    // The colour map's range (a slice's field, the free surface's elevation [m] or its
    // field); default the field's own (alpha: [0, 1]) or the drawn values' range.
    std::optional<std::pair<double, double>> colourRange;
    double isoValue = 0.5;  // the volume fraction of the free surface
    // What colours the free surface: "" its elevation, or "U", "p", "p_rgh" (interpolated
    // to the surface from the cells).
    std::string surfaceField;
    // The wall patches coloured by a field of the results' boundary files, with the colour
    // bar: "yPlus" or "wallShearStress" (drawn as |τ_w|); "" for plain walls.
    std::string wallField;
    std::string title;
    std::vector<DiskOutline> disks;
    std::vector<DampingZone> dampingZones;  // drawn where they begin, inside the cells' box
    ShipDrawing ship;
};

// A patch as the coloured context draws it (and its legend lists it).
struct PatchSwatch {
    std::string name;
    std::string type;
    Rgb colour{0, 0, 0};
    bool drawn = true;  // false for the empty and wedge patches of 2D and axisymmetric meshes
};

struct ScenePlan;

class Scene {
public:
    // The scene adds its actors to `renderer` and removes them again on the next build()
    // and on destruction; other actors in the renderer are left alone.
    explicit Scene(vtkRenderer* renderer);
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // `boundary` may be null (no patches, no 2D detection).
    void setData(vtkUnstructuredGrid* cells, vtkPolyData* boundary);
    void setOptions(SceneOptions options);
    // Font sizes follow the image height (Annotation.h); default 1000 px.
    void setImageHeight(int pixels);
    // (Re)creates the actors. Throws std::invalid_argument when there is nothing to draw
    // (no cells and no ship geometry), or a field the options ask for is not in the
    // results (the message lists those that are). Without cells only the ship is drawn.
    void build();
    // The two halves of build(): the plan of the data set and the options given (see
    // ScenePlan.h for which thread may call it), and its actors.
    std::shared_ptr<const ScenePlan> plan() const;
    void show(std::shared_ptr<const ScenePlan> plan);
    // Points the renderer's camera (after build()); uses the renderer's pixel aspect when
    // it has a window, else 16:10.
    void setCamera(CameraPreset preset);

    // What build() made, for the GUI and for tests.
    bool isTwoDimensional() const;
    const CameraFrame& frame() const;
    vtkPolyData* freeSurface() const;  // null when not drawn
    vtkPolyData* slice() const;        // null when not drawn
    vtkPolyData* disks() const;        // the annuli of all disks; null when there are none
    vtkPolyData* dampingSurfaces() const;  // where the zones begin; null when none is drawn
    // The bounds the camera fits: the cells' and the ship geometry's together.
    const std::array<double, 6>& viewBounds() const;
    int shipActorCount() const;  // surfaces, waterplane and outlines drawn by the last build
    // The patches of the coloured context (empty without options.patchColours), and its
    // legend (null when not drawn).
    const std::vector<PatchSwatch>& patchSwatches() const;
    vtkLegendBoxActor* patchLegend() const;
    const std::string& colourBarTitle() const;
    std::pair<double, double> colourRange() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace keelson::render
