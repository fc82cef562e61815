#pragma once
// How a CAD export is brought into Keelson's axes and units. Order of operations on every
// point p of the file (after assimp applied the file's own node transforms):
//   1. length unit:  p ← f_unit p               (mm, cm, m, in, ft → metres)
//   2. axes:         p ← A p, the rows of A being the file's forward axis, its up × forward
//                    axis and its up axis, so the file's forward (bow) direction becomes
//                    Keelson's +x and its up direction Keelson's +z
//   3. transform:    p ← R (S p) + t            (SurfaceTransform: scale, rotate, translate,
//                    in metres and Keelson axes)

#include <optional>
#include <string>

#include "solver/core/Types.h"
#include "solver/geometry/SurfaceTransform.h"

namespace keelson {

enum class LengthUnit { Millimetre, Centimetre, Metre, Inch, Foot };

Scalar metresPer(LengthUnit unit);
const char* toString(LengthUnit unit);  // "mm", "cm", "m", "in", "ft"
// Accepts "mm", "cm", "m", "in", "ft" and the spelled-out names (millimetre, ...,
// inch, foot/feet), case-insensitive.
std::optional<LengthUnit> lengthUnitFromString(const std::string& text);

enum class Axis { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ };

Vec3 axisVector(Axis axis);
const char* toString(Axis axis);  // "+x", "-x", ...
// Accepts "+x", "x", "-x", "+X", ...
std::optional<Axis> axisFromString(const std::string& text);

struct AxisConvention {
    Axis forward = Axis::PlusX;  // the file's axis that points towards the bow
    Axis up = Axis::PlusZ;       // the file's vertical, pointing up

    // A (see the file comment). Throws std::invalid_argument when forward and up are
    // parallel.
    Tensor3 toKeelson() const;
};

struct GeometryImportOptions {
    // Surface name (hull, propeller, rudder, ...); empty: the file name without extensions.
    std::string name;
    LengthUnit unit = LengthUnit::Metre;
    AxisConvention axes;
    SurfaceTransform transform;
    // Points closer than this (metres, after the conversion) are merged; 0 merges only
    // bit-identical points, which is what STL needs.
    Scalar mergeTolerance = 0.0;
};

}  // namespace keelson
