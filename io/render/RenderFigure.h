#pragma once
// Draws one figure of a results folder (layout in io/results/ResultsLayout.h) to a PNG,
// off-screen through OSMesa. keelson-figures (app/figures/main.cpp) calls it for
// `keelson-batch render RESULTS --figure SPEC` and `keelson-batch run CASE --figures`.
// Only executables linked through keelson_link_osmesa() (cmake/KeelsonOsmesa.cmake) may
// call it.
//
// Example:
//   renderFigure("runs/damBreak", parseFigureSpec("kind=slice,field=U,vectors=on,time=0.4"),
//                "runs/damBreak/figures/slice_U.png");

#include <filesystem>

#include "io/render/FigureSpec.h"

namespace keelson::render {

class OffscreenRenderer;

// Creates an off-screen context of the figure's size, draws and writes `outputPng`.
// Throws std::runtime_error (no context, unreadable results, unwritable file) or
// std::invalid_argument (a field or column the results do not have) with the reason.
void renderFigure(const std::filesystem::path& resultsDir, const FigureSpec& spec,
                  const std::filesystem::path& outputPng);

// The same in an existing context (resized to the figure), for several figures in a row.
void renderFigure(OffscreenRenderer& offscreen, const std::filesystem::path& resultsDir,
                  const FigureSpec& spec, const std::filesystem::path& outputPng);

}  // namespace keelson::render
