#pragma once
// Camera presets of the 3D scene and a tight fit of a bounding box into part of the view.
//
// Axis convention (ITTC): x is longitudinal with the bow towards +x, y points to port, and
// "up" is against gravity. For another gravity the longitudinal axis is x made orthogonal
// to up (y when x is vertical) and the transverse axis is up x longitudinal.
//   side   camera on the starboard side (-transverse), looking to port; bow to the right
//   top    camera above, looking down; bow to the right
//   bow    camera ahead of the bow, looking aft
//   stern  camera behind the stern, looking forward
//   iso    camera ahead, to starboard and above, in perspective
//   fit    keeps the present direction and refits
// For a 2D mesh "side" looks along the empty (thickness) direction.

#include <array>
#include <optional>
#include <string>

#include "solver/core/Types.h"

class vtkCamera;

namespace keelson::render {

enum class CameraPreset { Side, Top, Bow, Stern, Iso, Fit };

std::optional<CameraPreset> cameraPresetFromString(const std::string& name);
const char* toString(CameraPreset preset);

// The part of the viewport (normalised, [0, 1]^2) the data should fill; the rest is for the
// title and the colour bar.
struct ViewRegion {
    double xMin = 0.0, xMax = 1.0, yMin = 0.0, yMax = 1.0;
    // An orthographic view narrower than the region moves to its right side (next to a
    // colour bar) instead of its middle; placeCamera returns the width it leaves empty on
    // the left.
    bool alignRight = false;
};

struct CameraFrame {
    Vec3 up = Vec3::UnitZ();            // against gravity
    Vec3 longitudinal = Vec3::UnitX();  // towards the bow
    Vec3 transverse = Vec3::UnitY();    // to port
};

// The frame for a gravity vector; `thicknessDirection` (the empty direction of a 2D mesh)
// replaces the transverse axis when given.
CameraFrame cameraFrame(const Vec3& gravity, const std::optional<Vec3>& thicknessDirection);

// Points `camera` as `preset` says and fits `bounds` (xmin, xmax, ymin, ymax, zmin, zmax)
// into `region` of a viewport of width/height `aspect`: orthographic for the axis views,
// perspective (30 degree view angle) for iso; fit keeps the projection the camera has.
// Returns the part of the region's width (normalised viewport) an orthographic view with
// `region.alignRight` leaves empty at its left, zero otherwise.
double placeCamera(vtkCamera* camera, CameraPreset preset, const CameraFrame& frame,
                   const std::array<double, 6>& bounds, double aspect, const ViewRegion& region);

}  // namespace keelson::render
