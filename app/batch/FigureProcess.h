#pragma once
// Figures drawn in a child process. keelson-batch runs cases and must stay small: OSMesa
// (LLVM) and VTK's OpenGL libraries, loaded at start, kept about 65 MB resident in every
// run, figures or not (issue 3, peak memory against interFoam). So keelson-batch links no
// rendering library; each figure is drawn by keelson-figures (app/figures/main.cpp), the
// executable linked for OSMesa (DESIGN.md, "Headless rendering with OSMesa"), which lies
// next to keelson-batch in the build tree (app/) and where both are installed (bin/). It
// reads the fields and monitors from the results folder, as it always did in process, so
// the pictures are the same.
//
// Example:
//   const auto png = drawFigure("runs/damBreak", "kind=slice,field=U,time=0.4",
//                               FigureTarget::folder("runs/damBreak/figures"));

#include <filesystem>
#include <string>

namespace keelson::batch {

// Where the PNG goes: a file, or a folder and the figure's default name
// (render::defaultFigureName).
struct FigureTarget {
    std::filesystem::path path;
    bool isFolder = false;
    static FigureTarget file(std::filesystem::path png) { return {std::move(png), false}; }
    static FigureTarget folder(std::filesystem::path dir) { return {std::move(dir), true}; }
};

// keelson-figures beside the running executable.
std::filesystem::path figureProgram();

// Draws `spec` (FigureSpec's text form) of `resultsDir` and returns the PNG's absolute path.
// Throws std::invalid_argument when the specification or the results lack what it asks for,
// and std::runtime_error when the figure cannot be drawn (keelson-figures missing or killed,
// no OpenGL context, unwritable file), each with keelson-figures' own reason. What the child
// prints besides (VTK's warnings) goes to stderr.
std::filesystem::path drawFigure(const std::filesystem::path& resultsDir, const std::string& spec,
                                 const FigureTarget& target);

}  // namespace keelson::batch
