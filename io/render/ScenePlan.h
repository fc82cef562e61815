#pragma once
// The VTK data of one scene and how each piece is to look, computed without a renderer:
// the first half of Scene::build(). The filters that make the layers (cell to point data,
// the slice, the iso-surface, the arrows, the patches) take most of a build; planScene()
// runs them in whatever thread calls it, so the GUI computes the next snapshot's plan in a
// worker and only turns it into actors (Scene::show, fast) in the window's thread.
//
// planScene() reads `cells` and `boundary` and never writes them, but VTK builds cell links
// and caches bounds inside its inputs: give it objects no other thread uses meanwhile (a
// ShallowCopy made beforehand is enough; the arrays are shared, not copied).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <vtkSmartPointer.h>

#include "io/render/ColourMap.h"
#include "io/render/Scene.h"

class vtkPolyData;
class vtkUnstructuredGrid;

namespace keelson::render {

// How one piece of data is drawn.
struct LayerLook {
    Rgb colour{0.55, 0.55, 0.55};
    double opacity = 1.0;
    float lineWidth = 1.0f;  // [px]
    bool lighting = true;
    double ambient = 0.0, diffuse = 1.0, specular = 0.0, specularPower = 1.0;
    bool cullFrontFaces = false;  // a box seen from inside: the near walls hidden
    bool pickable = true;
    // Coloured by an array through viridis over `range` instead of `colour`.
    std::string colourArray;
    bool cellColours = false;
    bool magnitude = false;
    std::pair<double, double> range{0.0, 0.0};
};

struct PlannedLayer {
    vtkSmartPointer<vtkPolyData> data;
    LayerLook look;
};

struct ScenePlan {
    std::vector<PlannedLayer> layers;  // drawn in this order, then the ship and the disks
    // The one colour bar (the slice's when there is one, else the free surface's).
    bool hasColourBar = false;
    std::string colourBarTitle;
    std::pair<double, double> colourRange{0.0, 0.0};
    std::vector<PatchSwatch> patches;  // with options.patchColours
    bool patchLegend = false;
    ShipDrawing ship;
    float shipLineWidth = 1.5f;
    std::string title;
    int imageHeight = 1000;

    CameraFrame frame;
    bool twoDimensional = false;
    std::array<double, 6> bounds{0, 1, 0, 1, 0, 1};      // the cells'
    std::array<double, 6> viewBounds{0, 1, 0, 1, 0, 1};  // with the ship geometry
    vtkSmartPointer<vtkPolyData> freeSurface, slice, disks, dampingSurfaces;
};

// Throws std::invalid_argument as Scene::build() does (nothing to draw, a missing field).
std::shared_ptr<const ScenePlan> planScene(vtkUnstructuredGrid* cells, vtkPolyData* boundary,
                                           const SceneOptions& options, int imageHeight);

}  // namespace keelson::render
