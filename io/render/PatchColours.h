#pragma once
// The boundary patches in colour, for the GUI's 3D view (the headless figures keep their
// context grey): each patch its own colour of a colour-blind-safe palette, the walls of the
// tank and the open boundaries (inlets, outlets, atmosphere, symmetry planes: all faces on
// the domain's box) translucent with their near sides hidden, bodies inside the domain
// opaque; on a 2D mesh the patches' traces on the mid-plane. A legend names them.
//
// Palette: Paul Tol's "muted" qualitative scheme (P. Tol, Colour Schemes, SRON technical
// note SRON/EPS/TN/09-002, issue 3.2, 2021): nine colours that colour-blind readers tell
// apart, none near the orange of the picked-patch highlight nor white or black. A tenth
// patch takes the first colour again.

#include <array>
#include <vector>

#include <vtkSmartPointer.h>

#include "io/render/ColourMap.h"
#include "solver/core/Types.h"

class vtkLegendBoxActor;
class vtkPolyData;

namespace keelson::render {

struct PatchSwatch;
struct ScenePlan;

inline constexpr int patchPaletteSize = 9;

// The colour of the patch with index `patchIndex` (cycles after patchPaletteSize).
Rgb patchColour(int patchIndex);

// Adds the coloured patch layers of `boundary` to `plan` (and its swatches, one per patch,
// in patch order). `domain` is the cells' bounding box; `origin` and `normal` the mid-plane
// of a 2D mesh.
void planColouredPatches(vtkPolyData* boundary, const std::array<double, 6>& domain,
                         bool twoDimensional, const Vec3& origin, const Vec3& normal,
                         ScenePlan& plan);

// The legend at the top left of the view: a square of each patch's colour and its name
// (patches not drawn, such as the front and back of a 2D mesh, in grey with their type).
vtkSmartPointer<vtkLegendBoxActor> makePatchLegend(const std::vector<PatchSwatch>& patches,
                                                   int imageHeight);

}  // namespace keelson::render
