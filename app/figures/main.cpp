// keelson-figures: draws one figure of a results folder off-screen through OSMesa, with no
// display. keelson-batch runs it for `render` and for the figures of `run --figures`
// (app/batch/FigureProcess.h), so that keelson-batch itself never maps libOSMesa (LLVM) or
// VTK's OpenGL libraries: a run that draws no figure stays smaller (issue 3).
//
//   keelson-figures RESULTS SPEC --png FILE.png    draws SPEC into FILE.png
//   keelson-figures RESULTS SPEC --folder DIR      into DIR/<the figure's default name>.png
//
// SPEC is FigureSpec's text form (io/render/FigureSpec.h). Prints "figure: PATH" (absolute)
// on stdout once the PNG is written. Exit status: 0 drawn, 1 the specification or the
// results lack what it asks for (std::invalid_argument), 2 usage, 14 the figure could not
// be drawn (no OpenGL context, unreadable results, unwritable file).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/render/FigureSpec.h"
#include "io/render/RenderFigure.h"

namespace {

namespace fs = std::filesystem;

constexpr int kExitInvalid = 1;
constexpr int kExitUsage = 2;
constexpr int kExitFigure = 14;

int usage()
{
    std::fputs("usage: keelson-figures RESULTS SPEC --png FILE.png\n"
               "       keelson-figures RESULTS SPEC --folder DIR\n",
               stderr);
    return kExitUsage;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc != 5) return usage();
    const std::string mode = argv[3];
    if (mode != "--png" && mode != "--folder") return usage();
    try {
        const keelson::render::FigureSpec spec = keelson::render::parseFigureSpec(argv[2]);
        const fs::path out = mode == "--png"
                                 ? fs::path(argv[4])
                                 : fs::path(argv[4]) / (keelson::render::defaultFigureName(spec) +
                                                        ".png");
        if (out.has_parent_path()) fs::create_directories(out.parent_path());
        keelson::render::renderFigure(argv[1], spec, out);
        std::printf("figure: %s\n", fs::absolute(out).string().c_str());
        return 0;
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "keelson-figures: %s\n", e.what());
        return kExitInvalid;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "keelson-figures: %s\n", e.what());
        return kExitFigure;
    }
}
