#pragma once
// What figure to draw: the kind, what it shows, when, from where, and the image size. The
// batch CLI reads it from text (`--figure kind=slice,field=U,vectors=on,time=0.4`), the case
// file from its "figures" entries.
//
// Text form: comma-separated key=value pairs; a value in double quotes may hold commas
// (title="KCS, Fn = 0.26"), no value can hold a double quote; lists are separated by ';'.
//   kind      surface (default) | slice | residuals | forces | motions | waterVolume |
//             monitors | comparison
//   field     slice colouring: alpha (default) | U | p | p_rgh
//   vectors   on | off (default): velocity arrows on the slice
//   damping   on (default) | off: where the case's wave damping zones begin (surface, slice)
//   camera    side | top | bow | stern | iso | fit; default side for a 2D mesh and for
//             slices, iso for a 3D free surface
//   time      written time to draw (the nearest one); default the latest
//   size      WIDTHxHEIGHT in pixels, default 1600x1000
//   origin    slice origin x;y;z in m, default the domain's centre
//   normal    slice normal: x | y | z | nx;ny;nz; default the 2D thickness or transverse axis
//   range     colour range low;high in the unit of the colours (a slice's field, a surface's
//             elevation in m); default the field's own range (alpha: 0;1) or the drawn values'
//   iso       surface: the volume fraction of the drawn free surface, between 0 and 1
//             (default 0.5)
//   surfaceColour  surface: elevation (default) | U | p | p_rgh, what colours the surface
//   columns   monitors: monitor names to plot (names or full headers), e.g. deltaT;Courant
//   title     replaces the default title
//   comparison figures (an x-y plot of a computed curve against reference points):
//   computed  CSV with the computed curve (relative paths: to the results folder)
//   x, y      its column names
//   reference CSV with the reference points (relative paths: to the results folder)
//   refx, refy  its column names (default x and y)
//   where     keep reference rows with column = value, e.g. where=a_inch=2.25
//   label, reflabel  legend entries (default: the files' names)
//   xlabel, ylabel   axis titles (default: the computed columns' headers)

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/render/SceneCamera.h"

namespace keelson::render {

enum class FigureKind {
    Surface,
    Slice,
    Residuals,
    Forces,
    Motions,
    WaterVolume,
    Monitors,
    Comparison
};

std::optional<FigureKind> figureKindFromString(const std::string& name);
const char* toString(FigureKind kind);

struct ComparisonSpec {
    std::string computedFile, xColumn, yColumn;
    std::string referenceFile, referenceX, referenceY;
    std::string whereColumn;
    double whereValue = 0.0;
    bool hasWhere = false;
    std::string label, referenceLabel, xLabel, yLabel;
};

struct FigureSpec {
    FigureKind kind = FigureKind::Surface;
    std::string field = "alpha";
    bool vectors = false;
    bool dampingZones = true;
    std::optional<CameraPreset> camera;
    std::optional<double> time;
    int width = 1600;
    int height = 1000;
    std::optional<Vec3> sliceOrigin;
    std::optional<Vec3> sliceNormal;
    std::optional<std::pair<double, double>> colourRange;
    double isoValue = 0.5;
    std::string surfaceField;  // "" (elevation), "U", "p" or "p_rgh"
    std::string wallField;     // "" (plain walls), "yPlus" or "wallShearStress"
    std::vector<std::string> columns;
    std::string title;
    ComparisonSpec comparison;
};

// Throws std::invalid_argument naming the key and the reason ("figure 'size=800': expected
// WIDTHxHEIGHT") on unknown keys, bad values and missing comparison columns.
FigureSpec parseFigureSpec(const std::string& text);

// A file name for the figure without an extension, e.g. "slice_U_t0.4".
std::string defaultFigureName(const FigureSpec& spec);

}  // namespace keelson::render
