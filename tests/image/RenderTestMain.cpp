// keelson-render-test: the driver of the image regression tests (label `image`). It is
// linked like keelson-batch (keelson_link_osmesa), so it renders with DISPLAY unset.
//
//   keelson-render-test synthesize damBreak2D|tank3D DIR [CELLS]
//       writes a synthetic results folder (tests/image/SyntheticResults.h)
//   keelson-render-test render DIR SPEC OUT.png
//       draws one figure, as `keelson-batch render` does
//   keelson-render-test image-test DATA SPEC BASELINE.png OUTDIR THRESHOLD
//       synthesizes DATA into OUTDIR, draws SPEC, compares with BASELINE; on a missing or
//       mismatched baseline writes OUTDIR/actual.png and OUTDIR/difference.png and fails
//   keelson-render-test compare A.png B.png THRESHOLD
//       passes when 1 - SSIM(A, B) <= THRESHOLD
//   keelson-render-test differ A.png B.png THRESHOLD
//       passes when 1 - SSIM(A, B) > THRESHOLD (the metric tells the pictures apart)
//   keelson-render-test no-context
//       passes when asking OSMesa for an impossible context fails with an exception
//
// Exit codes: 0 pass, 1 the images differ or a check failed, 2 usage or I/O error.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "io/render/Annotation.h"
#include "io/render/FigureSpec.h"
#include "io/render/OffscreenRenderer.h"
#include "io/render/RenderFigure.h"
#include "io/results/ResultsLayout.h"
#include "tests/image/ImageCompare.h"
#include "tests/image/SyntheticResults.h"

namespace {

using namespace keelson;
namespace fs = std::filesystem;

int usage()
{
    std::cerr << "usage: keelson-render-test synthesize damBreak2D|tank3D DIR [CELLS]\n"
                 "       keelson-render-test render DIR SPEC OUT.png\n"
                 "       keelson-render-test image-test DATA SPEC BASELINE.png OUTDIR THRESHOLD\n"
                 "       keelson-render-test compare|differ A.png B.png THRESHOLD\n"
                 "       keelson-render-test no-context\n";
    return 2;
}

// Writes a synthetic results folder; `cells` sets the resolution (about that many cells).
void synthesize(const std::string& kind, const fs::path& dir, long cells)
{
    fs::remove_all(dir);
    if (kind == "damBreak2D") {
        // Square cells over the square tank.
        const auto n = static_cast<Label>(std::max(4.0, std::round(std::sqrt(double(cells)))));
        testing::writeDamBreak2D(dir, n, n, {0.05, 0.1, 0.15});
    } else if (kind == "tank3D") {
        // 2 x 1 x 0.8 m: cells in the ratio 2.5 : 1.25 : 1.
        const double unit = std::cbrt(cells / (2.5 * 1.25));
        testing::writeTank3D(dir, static_cast<Label>(std::lround(2.5 * unit)),
                             static_cast<Label>(std::lround(1.25 * unit)),
                             static_cast<Label>(std::lround(unit)));
    } else {
        throw std::invalid_argument("unknown synthetic data '" + kind + "' (damBreak2D, tank3D)");
    }
    testing::writeMonitorsCsv(results::monitorsFile(dir));
    testing::writeComparisonCsvs(dir);
}

int compare(const fs::path& actualFile, const fs::path& baselineFile, double threshold,
            const fs::path& outputDir)
{
    const testing::RgbImage actual = testing::readPng(actualFile);
    if (!fs::exists(baselineFile)) {
        std::cerr << "image test: no baseline " << baselineFile << "\n  the image drawn is "
                  << actualFile << "\n  look at it; if it is right, copy it to the baseline and "
                  << "commit it\n";
        return 1;
    }
    const testing::RgbImage baseline = testing::readPng(baselineFile);
    if (baseline.width != actual.width || baseline.height != actual.height) {
        std::cerr << "image test: the baseline " << baselineFile << " is " << baseline.width << "x"
                  << baseline.height << " but the image drawn " << actualFile << " is "
                  << actual.width << "x" << actual.height << "\n";
        return 1;
    }
    const double d = testing::dissimilarity(actual, baseline);
    std::cout << "1 - SSIM = " << d << " (threshold " << threshold << ")\n";
    if (d <= threshold) return 0;
    if (!render::figureFontInstalled()) {
        std::cerr << "image test: DejaVu Sans is not installed, so text is drawn in another font "
                     "than the baselines'; install the Debian package fonts-dejavu-core\n";
    }
    const fs::path diffFile = outputDir / "difference.png";
    testing::writePng(testing::differenceImage(actual, baseline), diffFile);
    std::cerr << "image test: " << actualFile << " differs from the baseline " << baselineFile
              << ": 1 - SSIM = " << d << " > " << threshold << "\n  difference (red): " << diffFile
              << "\n";
    return 1;
}

int run(int argc, char** argv)
{
    if (argc < 2) return usage();
    const std::string command = argv[1];
    if (command == "synthesize" && (argc == 4 || argc == 5)) {
        synthesize(argv[2], argv[3], argc == 5 ? std::atol(argv[4]) : 3600);
        return 0;
    }
    if (command == "render" && argc == 5) {
        const auto start = std::chrono::steady_clock::now();
        render::renderFigure(argv[2], render::parseFigureSpec(argv[3]), argv[4]);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cout << "wrote " << argv[4] << " in " << seconds << " s\n";
        return 0;
    }
    if (command == "image-test" && argc == 7) {
        const fs::path outputDir = argv[5];
        const fs::path data = outputDir / "results";
        synthesize(argv[2], data, 3600);
        const fs::path actual = outputDir / "actual.png";
        render::renderFigure(data, render::parseFigureSpec(argv[3]), actual);
        return compare(actual, argv[4], std::stod(argv[6]), outputDir);
    }
    if ((command == "compare" || command == "differ") && argc == 5) {
        const double d =
            testing::dissimilarity(testing::readPng(argv[2]), testing::readPng(argv[3]));
        const bool similar = d <= std::stod(argv[4]);
        std::cout << "1 - SSIM = " << d << (similar ? " (similar)" : " (different)") << "\n";
        return similar == (command == "compare") ? 0 : 1;
    }
    if (command == "no-context" && argc == 2) {
        try {
            render::OffscreenRenderer impossible(64, 64, {99, 0});
        } catch (const std::runtime_error& e) {
            std::cout << "refused as expected: " << e.what() << "\n";
            return 0;
        }
        std::cerr << "an OpenGL 99.0 context was created, which cannot be\n";
        return 1;
    }
    return usage();
}

}  // namespace

int main(int argc, char** argv)
{
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "keelson-render-test: " << e.what() << "\n";
        return 2;
    }
}
