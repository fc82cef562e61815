// keelson-render-benchmark: how long a 1600 x 1000 free-surface figure of a ~100k-cell
// result takes, everything included: OSMesa context, reading the .vtu and .vtp, cell-to-
// point interpolation, the alpha = 0.5 iso-surface, drawing, reading the pixels back and
// writing the PNG. Target (issue 5): under 2 s.
//
//   keelson-render-benchmark [--cells N] [--repeat K] [--max-seconds S] [--keep DIR]
//
// The result (a sloshing tank of hexahedra, tests/image/SyntheticResults.h) is written
// first and not timed. Prints every run and the median; with --max-seconds exits 1 when the
// median is slower.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "io/render/FigureSpec.h"
#include "io/render/RenderFigure.h"
#include "tests/image/SyntheticResults.h"

int main(int argc, char** argv)
{
    namespace fs = std::filesystem;
    long cells = 100000;
    int repeat = 3;
    double maxSeconds = 0;
    fs::path dir = fs::temp_directory_path() / "keelson-render-benchmark";
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string option = argv[i];
        if (option == "--cells")
            cells = std::atol(argv[i + 1]);
        else if (option == "--repeat")
            repeat = std::max(1, std::atoi(argv[i + 1]));
        else if (option == "--max-seconds")
            maxSeconds = std::atof(argv[i + 1]);
        else if (option == "--keep")
            dir = argv[i + 1];
        else {
            std::fprintf(stderr, "unknown option %s\n", option.c_str());
            return 2;
        }
    }
    try {
        // 2 x 1 x 0.8 m in the ratio 2.5 : 1.25 : 1 cells.
        const double unit = std::cbrt(cells / (2.5 * 1.25));
        const auto nx = static_cast<keelson::Label>(std::lround(2.5 * unit));
        const auto ny = static_cast<keelson::Label>(std::lround(1.25 * unit));
        const auto nz = static_cast<keelson::Label>(std::lround(unit));
        fs::remove_all(dir);
        keelson::testing::writeTank3D(dir, nx, ny, nz);
        std::printf("result: %d x %d x %d = %ld cells in %s\n", nx, ny, nz, long(nx) * ny * nz,
                    dir.string().c_str());

        const keelson::render::FigureSpec spec =
            keelson::render::parseFigureSpec("kind=surface,camera=iso,size=1600x1000");
        std::vector<double> seconds;
        for (int r = 0; r < repeat; ++r) {
            const auto start = std::chrono::steady_clock::now();
            keelson::render::renderFigure(dir, spec, dir / "surface.png");
            seconds.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            std::printf("run %d: %.3f s\n", r + 1, seconds.back());
        }
        std::sort(seconds.begin(), seconds.end());
        const double median = seconds[seconds.size() / 2];
        std::printf("free-surface figure 1600x1000 of %ld cells: median %.3f s (target < 2 s)\n",
                    long(nx) * ny * nz, median);
        if (maxSeconds > 0 && median > maxSeconds) {
            std::fprintf(stderr, "slower than %.3g s\n", maxSeconds);
            return 1;
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "keelson-render-benchmark: %s\n", e.what());
        return 2;
    }
}
