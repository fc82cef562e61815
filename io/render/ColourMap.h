#pragma once
// The colour maps of Keelson's figures.
//
// Fields are drawn with viridis (van der Walt & Smith, matplotlib 1.5, 2015; CC0), a map
// that is perceptually uniform (CIELAB lightness rises steadily from 0 to 1), readable in
// grey print and by the colour-blind. The table here holds 17 of its 256 entries (every
// 16th and the last); between them the map is interpolated linearly in RGB, which stays
// within 0.005 of the full table.
//
// Curves in plots use the Okabe & Ito (2008) colour-blind-safe qualitative palette.

#include <array>

#include <vtkSmartPointer.h>

class vtkLookupTable;

namespace keelson::render {

using Rgb = std::array<double, 3>;  // components in [0, 1]

// Viridis at t in [0, 1] (clamped).
Rgb viridis(double t);

// A 256-entry viridis lookup table over [minimum, maximum]; an empty range is widened so
// the table stays valid (a constant field is drawn in the middle colour).
vtkSmartPointer<vtkLookupTable> makeViridisLookupTable(double minimum, double maximum);

// The i-th colour of the Okabe-Ito palette (cycles after 7; black is left out because
// axes and text are black).
Rgb seriesColour(int index);

}  // namespace keelson::render
