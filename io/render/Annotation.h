#pragma once
// Titles, colour bars and font sizes shared by the scene and the plots. Font sizes scale
// with the image height (the reference is 1000 px) and never fall below 10 px, the
// smallest size VTK's built-in font stays legible at.

#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "io/render/SceneCamera.h"

class vtkScalarBarActor;
class vtkScalarsToColors;
class vtkTextActor;
class vtkTextProperty;

namespace keelson::render {

enum class TextRole { Title, Label, TickLabel };

// Pixel size of text of `role` in an image `imageHeight` pixels high.
int fontSize(TextRole role, int imageHeight);

// Dark grey text in DejaVu Sans (Debian package fonts-dejavu-core), or VTK's built-in
// sans-serif font when DejaVu is not installed (then '[' looks like '(' and Greek is
// missing).
void styleText(vtkTextProperty* text, TextRole role, int imageHeight);
bool figureFontInstalled();

// Where the scene leaves room for the title (top) and a colour bar (right).
ViewRegion dataRegion(bool withColourBar);

// A title centred at the top of the viewport.
vtkSmartPointer<vtkTextActor> makeTitle(const std::string& text, int imageHeight);

// A vertical colour bar at the right of the viewport, with its title above it (right-
// aligned to the window's margin, so a long title is never cut).
struct ColourBar {
    vtkSmartPointer<vtkScalarBarActor> bar;
    vtkSmartPointer<vtkTextActor> title;
};
ColourBar makeColourBar(vtkScalarsToColors* colours, const std::string& title, int imageHeight);

// Puts the bar and its title `offset` (normalised viewport width; negative to the left)
// from their place at the right of the viewport.
void placeColourBar(const ColourBar& bar, double offset);

// "0.35" for 0.35 s, "1.2e-05" for very small times: 4 significant digits, no padding.
std::string formatTime(double seconds);

// Round tick values (1, 2 or 5 times a power of ten apart, about `target` of them) inside
// [low, high], for colour bars; values within round-off of zero are exactly zero.
std::vector<double> niceTicks(double low, double high, int target = 6);

}  // namespace keelson::render
