// Checks on import: bad files give GeometryImportError naming the file and the reason;
// bad triangles are repaired or dropped and counted, never a crash.
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <zlib.h>

#include "io/geometry/GeometryImport.h"
#include "io/geometry/StlWriter.h"
#include "solver/geometry/ClosedFormBodies.h"
#include "solver/geometry/HydrostaticHull.h"

using namespace keelson;
namespace fs = std::filesystem;

namespace {

class GeometryImportChecks : public ::testing::Test {
protected:
    void SetUp() override
    {
        folder_ = fs::temp_directory_path() /
                  ("keelson-geometry-checks-" + std::to_string(::getpid()) + "-" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }

    fs::path path(const std::string& name) const { return folder_ / name; }

    fs::path writeBytes(const std::string& name, const std::string& bytes) const
    {
        std::ofstream(path(name), std::ios::binary) << bytes;
        return path(name);
    }

    std::string readBytes(const fs::path& file) const
    {
        std::ifstream in(file, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    // A binary STL of `surface` as bytes, to be edited.
    std::string binaryStl(const TriSurface& surface) const
    {
        writeStl(path("scratch.stl"), surface, StlEncoding::Binary);
        return readBytes(path("scratch.stl"));
    }

    // Expects importGeometry(file) to throw GeometryImportError whose message names the
    // file and contains `reason`.
    void expectFailure(const fs::path& file, const std::string& reason) const
    {
        try {
            importGeometry(file);
            ADD_FAILURE() << file << " imported, expected: " << reason;
        } catch (const GeometryImportError& error) {
            const std::string message = error.what();
            EXPECT_NE(message.find(file.string()), std::string::npos) << message;
            EXPECT_NE(message.find(reason), std::string::npos) << message;
            EXPECT_EQ(error.file(), file);
        }
    }

    fs::path folder_;
};

// Overwrites corner `corner` (0..2) of triangle `t` in a binary STL.
void setCorner(std::string& stl, int t, int corner, float x, float y, float z)
{
    const float xyz[3] = {x, y, z};
    std::memcpy(stl.data() + 84 + 50 * t + 12 + 12 * corner, xyz, sizeof(xyz));
}

// Appends a triangle record to a binary STL and updates the count.
void appendTriangle(std::string& stl, const Vec3& a, const Vec3& b, const Vec3& c)
{
    std::string record(50, '\0');
    const Vec3 corners[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
        const float xyz[3] = {static_cast<float>(corners[k].x()), static_cast<float>(corners[k].y()),
                              static_cast<float>(corners[k].z())};
        std::memcpy(record.data() + 12 + 12 * k, xyz, sizeof(xyz));
    }
    stl += record;
    std::uint32_t count = 0;
    std::memcpy(&count, stl.data() + 80, 4);
    ++count;
    std::memcpy(stl.data() + 80, &count, 4);
}

}  // namespace

TEST_F(GeometryImportChecks, MissingEmptyAndUnknownFiles)
{
    expectFailure(path("absent.stl"), "does not exist");
    expectFailure(writeBytes("empty.stl", ""), "empty (0 bytes)");
    expectFailure(writeBytes("empty.obj", ""), "empty (0 bytes)");
    expectFailure(writeBytes("hull.xyz", "1 2 3"), "does not read the format '.xyz'");
    expectFailure(writeBytes("hull", "solid"), "no file extension");
    fs::create_directories(path("folder.stl"));
    expectFailure(path("folder.stl"), "not a regular file");
}

TEST_F(GeometryImportChecks, TruncatedStlFiles)
{
    const std::string stl = binaryStl(makeBox(Vec3::Zero(), Vec3::Ones()));
    expectFailure(writeBytes("cut.stl", stl.substr(0, stl.size() - 20)),
                  "truncated binary STL: its header announces 12 triangles (684 bytes), but the "
                  "file has 664 bytes (11 complete triangles)");
    expectFailure(writeBytes("header.stl", stl.substr(0, 40)), "too short for an STL");

    writeStl(path("ascii.stl"), makeBox(Vec3::Zero(), Vec3::Ones()), StlEncoding::Ascii);
    const std::string text = readBytes(path("ascii.stl"));
    expectFailure(writeBytes("cut-ascii.stl", text.substr(0, text.size() / 2)),
                  "truncated ASCII STL");

    // Bytes after the last announced facet are ignored, with a warning.
    const ImportedSurface padded = importGeometry(writeBytes("padded.stl", stl + "padding"));
    EXPECT_EQ(padded.surface.nTriangles(), 12);
    ASSERT_EQ(padded.report.warnings.size(), 1u);
    EXPECT_NE(padded.report.summary().find("7 bytes after the 12 triangles"), std::string::npos);
}

TEST_F(GeometryImportChecks, TruncatedAndFakeGzip)
{
    writeStl(path("hull.stl"), makeSphere(Vec3::Zero(), 1.0, 8, 16), StlEncoding::Ascii);
    const std::string text = readBytes(path("hull.stl"));
    gzFile gz = gzopen(path("hull.stl.gz").c_str(), "wb");
    ASSERT_NE(gz, nullptr);
    gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
    gzclose(gz);
    const std::string compressed = readBytes(path("hull.stl.gz"));
    expectFailure(writeBytes("cut.stl.gz", compressed.substr(0, compressed.size() / 2)),
                  "truncated: the gzip stream ends");
    expectFailure(writeBytes("fake.obj.gz", "v 0 0 0\n"), "not gzip-compressed");
}

TEST_F(GeometryImportChecks, FilesWithoutTriangles)
{
    expectFailure(writeBytes("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"),
                  "the file holds no triangles (2 point or line primitives)");
    expectFailure(writeBytes("garbage.ply", "ply\nthis is not a header\n"),
                  "assimp could not read it");
}

TEST_F(GeometryImportChecks, NonFiniteCoordinatesAreDroppedAndLocated)
{
    const TriSurface box = makeBox(Vec3::Zero(), Vec3(2.0, 1.0, 1.0));
    std::string stl = binaryStl(box);
    setCorner(stl, 3, 1, std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f);
    setCorner(stl, 8, 0, 0.0f, std::numeric_limits<float>::infinity(), 0.0f);
    const ImportedSurface imported = importGeometry(writeBytes("nan.stl", stl));
    const SurfaceCleanupReport& r = imported.report.cleanup;
    EXPECT_EQ(r.nonFiniteTriangles.count, 2);
    EXPECT_EQ(r.nonFiniteTriangles.triangles, (LabelList{3, 8}));
    EXPECT_EQ(imported.surface.nTriangles(), 10);
    // Two triangles missing: two holes of three open edges each.
    EXPECT_EQ(r.openEdges, 6);
    EXPECT_FALSE(r.closed);
    const std::string summary = imported.report.summary();
    EXPECT_NE(summary.find("2 triangles with NaN or infinite coordinates dropped (triangle 3 of"),
              std::string::npos)
        << summary;
    EXPECT_NE(summary.find("6 open edges at ("), std::string::npos) << summary;
}

TEST_F(GeometryImportChecks, NanInAsciiStl)
{
    writeStl(path("text.stl"), makeBox(Vec3::Zero(), Vec3::Ones()), StlEncoding::Ascii);
    std::string text = readBytes(path("text.stl"));
    const std::size_t vertex = text.find("vertex ", text.find("facet", 200));
    text.replace(vertex, 8, "vertex nan");
    const ImportedSurface imported = importGeometry(writeBytes("nan-text.stl", text));
    EXPECT_EQ(imported.report.cleanup.nonFiniteTriangles.count, 1);
    EXPECT_EQ(imported.surface.nTriangles(), 11);
}

TEST_F(GeometryImportChecks, DuplicateAndDegenerateTrianglesAreDroppedAndCounted)
{
    const TriSurface box = makeBox(Vec3::Zero(), Vec3(2.0, 1.0, 1.0));
    std::string stl = binaryStl(box);
    const auto corner = [&](int t, int k) { return box.points()[box.triangles()[t][k]]; };
    appendTriangle(stl, corner(5, 0), corner(5, 1), corner(5, 2));  // duplicate
    appendTriangle(stl, corner(2, 0), corner(2, 0), corner(2, 1));  // collapsed
    const ImportedSurface imported = importGeometry(writeBytes("dirty.stl", stl));
    const SurfaceCleanupReport& r = imported.report.cleanup;
    EXPECT_EQ(r.duplicateTriangles.count, 1);
    EXPECT_EQ(r.duplicateTriangles.triangles, (LabelList{12}));
    EXPECT_EQ(r.collapsedTriangles.count, 1);
    EXPECT_EQ(r.collapsedTriangles.triangles, (LabelList{13}));
    EXPECT_TRUE(r.closed);
    EXPECT_EQ(imported.surface.nTriangles(), 12);
    EXPECT_NEAR(imported.surface.volume(), 2.0, 1e-6);
    const std::string summary = imported.report.summary();
    EXPECT_NE(summary.find("1 duplicate triangles dropped"), std::string::npos) << summary;
    EXPECT_NE(summary.find("1 collapsed triangles (repeated corner) dropped"), std::string::npos)
        << summary;
}

TEST_F(GeometryImportChecks, InvertedNormalsAreReorientedOutward)
{
    const TriSurface sphere = makeSphere(Vec3(0.0, 0.0, 1.0), 1.0, 8, 16);
    TriSurface oneInverted = sphere;
    oneInverted.flip(17);
    writeStl(path("one.stl"), oneInverted);
    const ImportedSurface one = importGeometry(path("one.stl"));
    EXPECT_EQ(one.report.cleanup.orientation.flippedTriangles, 1);
    EXPECT_TRUE(one.report.cleanup.closed);
    EXPECT_NEAR(one.surface.volume(), sphere.volume(), 1e-6);
    EXPECT_NE(one.report.summary().find("1 triangles reoriented"), std::string::npos);

    TriSurface insideOut = sphere;
    insideOut.flipAll();
    writeStl(path("inside-out.stl"), insideOut);
    const ImportedSurface all = importGeometry(path("inside-out.stl"));
    EXPECT_EQ(all.report.cleanup.orientation.flippedTriangles, sphere.nTriangles());
    EXPECT_NEAR(all.surface.volume(), sphere.volume(), 1e-6);
}

TEST_F(GeometryImportChecks, OpenSurfaceImportsButRefusesHydrostatics)
{
    const TriSurface box = makeBox(Vec3(0.0, -0.5, 0.0), Vec3(4.0, 0.5, 1.0));
    auto triangles = box.triangles();
    triangles.erase(triangles.begin() + 2);
    writeStl(path("open.stl"), TriSurface(box.points(), triangles));
    const ImportedSurface imported = importGeometry(path("open.stl"));
    EXPECT_EQ(imported.surface.nTriangles(), 11);
    EXPECT_EQ(imported.report.cleanup.openEdges, 3);
    EXPECT_FALSE(imported.report.cleanup.closed);
    EXPECT_FALSE(imported.report.cleanup.halfModel);
    EXPECT_NE(imported.report.summary().find("not for hydrostatics"), std::string::npos);
    try {
        const HydrostaticHull hull(imported.surface);
        FAIL() << "hydrostatics accepted an open surface";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("need a closed surface"), std::string::npos)
            << error.what();
        EXPECT_NE(std::string(error.what()).find("3 open edges"), std::string::npos)
            << error.what();
    }
}

TEST_F(GeometryImportChecks, HalfModelIsRecognisedAndMirrored)
{
    WigleyHullParameters p;
    p.halfModel = true;
    writeStl(path("half.stl"), makeWigleyHull(p));
    const ImportedSurface imported = importGeometry(path("half.stl"));
    EXPECT_FALSE(imported.report.cleanup.closed);
    EXPECT_TRUE(imported.report.cleanup.halfModel);
    EXPECT_NE(imported.report.summary().find("half model"), std::string::npos);
    const HydrostaticHull hull(imported.surface);
    EXPECT_TRUE(hull.mirroredHalfModel());
    p.halfModel = false;
    EXPECT_NEAR(hull.totalVolume(), makeWigleyHull(p).volume(), 1e-7);
}
