// Benchmark (issue 8): a 1-million-triangle binary STL, a finely triangulated sphere,
// must import in under 5 s. Writes the STL into the temporary folder, times
// importGeometry (file read, assimp, point merging and every check), prints the figures
// and checks the result. The target is on CPU time, which on this shared 2-core machine
// does not depend on how many other people compile at the same moment; the wall time is
// printed beside it.
//   ctest -L validation -R GeometryImportBenchmark --output-on-failure
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "io/geometry/GeometryImport.h"
#include "io/geometry/StlWriter.h"
#include "solver/geometry/ClosedFormBodies.h"

using namespace keelson;

TEST(GeometryImportBenchmark, MillionTriangleBinaryStlImportsInUnderFiveSeconds)
{
    // 2 nLongitude (nLatitude − 1) = 2 · 1000 · 500 triangles.
    const TriSurface sphere = makeSphere(Vec3(0.0, 0.0, 1.0), 1.0, 501, 1000);
    ASSERT_EQ(sphere.nTriangles(), 1000000);
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("keelson-benchmark-" + std::to_string(::getpid()) + ".stl");
    writeStl(file, sphere, StlEncoding::Binary);

    const std::clock_t cpuStart = std::clock();
    const auto wallStart = std::chrono::steady_clock::now();
    const ImportedSurface imported = importGeometry(file);
    const double cpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    const auto bytes = std::filesystem::file_size(file);
    std::filesystem::remove(file);

    std::cout << "[ benchmark ] 1,000,000-triangle binary STL (" << bytes / 1000000.0
              << " MB): import " << cpu << " s CPU, " << wall << " s wall (target < 5 s)\n"
              << imported.report.summary();
    EXPECT_LT(cpu, 5.0);
    EXPECT_EQ(imported.surface.nTriangles(), 1000000);
    EXPECT_EQ(imported.surface.nPoints(), sphere.nPoints());
    EXPECT_TRUE(imported.report.cleanup.closed);
    EXPECT_EQ(imported.report.cleanup.orientation.flippedTriangles, 0);
    // Float storage: relative volume error ~1e-7.
    EXPECT_NEAR(imported.surface.volume(), sphere.volume(), 1e-6 * sphere.volume());
}
