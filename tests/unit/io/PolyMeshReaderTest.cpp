// readPolyMesh on OpenFOAM's own output (ASCII, binary, compressed) and on malformed
// input, whose errors must name the file, the line and the reason.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include "io/openfoam/PolyMeshReader.h"
#include "tests/unit/io/PolyMeshTestSupport.h"

namespace keelson {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path fixture(const std::string& name) { return meshtest::fixtureDir() / name / "constant/polyMesh"; }

std::string errorOf(const fs::path& dir)
{
    try {
        openfoam::readPolyMesh(dir);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "no error";
}

// 1-based line of the first occurrence of `text` in `content`.
int lineOf(const std::string& content, const std::string& text)
{
    const std::size_t at = content.find(text);
    EXPECT_NE(at, std::string::npos) << text;
    return 1 + static_cast<int>(std::count(content.begin(), content.begin() + static_cast<long>(at), '\n'));
}

// A copy of the ASCII gradedBlocks fixture in which `file` has `from` replaced by `to`.
class BrokenCopy {
public:
    BrokenCopy(const std::string& file, const std::string& from, const std::string& to)
        : scratch_("reader-" + file)
    {
        fs::copy(fixture("gradedBlocks"), scratch_.path());
        content_ = meshtest::readText(scratch_.path() / file);
        const std::size_t at = content_.find(from);
        if (at == std::string::npos) throw std::logic_error("'" + from + "' is not in " + file);
        line_ = lineOf(content_, from);
        content_.replace(at, from.size(), to);
        meshtest::writeText(scratch_.path() / file, content_);
    }
    const fs::path& dir() const { return scratch_.path(); }
    std::string at(const std::string& file) const
    {
        return (scratch_.path() / file).string() + ":" + std::to_string(line_) + ": ";
    }

private:
    meshtest::ScratchDir scratch_;
    std::string content_;
    int line_ = 0;
};

TEST(PolyMeshReader, ReadsDamBreakFixture)
{
    const PolyMesh mesh = openfoam::readPolyMesh(fixture("damBreak"));
    // blockMesh's report for this mesh (v1912).
    EXPECT_EQ(mesh.nPoints(), 4746);
    EXPECT_EQ(mesh.nCells(), 2268);
    EXPECT_EQ(mesh.nFaces(), 9176);
    EXPECT_EQ(mesh.nInternalFaces(), 4432);
    const struct {
        const char* name;
        PatchType type;
        Label start, size;
    } expected[] = {{"leftWall", PatchType::Wall, 4432, 50},
                    {"rightWall", PatchType::Wall, 4482, 50},
                    {"lowerWall", PatchType::Wall, 4532, 62},
                    {"atmosphere", PatchType::Patch, 4594, 46},
                    {"defaultFaces", PatchType::Empty, 4640, 4536}};
    ASSERT_EQ(mesh.patches().size(), 5u);
    for (std::size_t p = 0; p < 5; ++p) {
        EXPECT_EQ(mesh.patches()[p].name, expected[p].name);
        EXPECT_EQ(mesh.patches()[p].type, expected[p].type);
        EXPECT_EQ(mesh.patches()[p].start, expected[p].start);
        EXPECT_EQ(mesh.patches()[p].size, expected[p].size);
    }
    // checkMesh (v1912): total volume 0.0049625991288240363; sums of 2268 volumes
    // agree to a few ulps.
    EXPECT_NEAR(mesh.totalVolume(), 0.0049625991288240363, 1e-17);
}

TEST(PolyMeshReader, AsciiBinaryAndCompressedFixturesAreTheSameMesh)
{
    const PolyMesh ascii = openfoam::readPolyMesh(fixture("gradedBlocks"));
    // The ASCII points have 17 significant digits, which identify a double exactly.
    meshtest::expectSameMesh(openfoam::readPolyMesh(fixture("gradedBlocksBinary")), ascii, 0.0);
    meshtest::expectSameMesh(openfoam::readPolyMesh(fixture("gradedBlocksCompressed")), ascii, 0.0);
    EXPECT_EQ(ascii.nCells(), 60);
    ASSERT_EQ(ascii.patches().size(), 5u);
    EXPECT_EQ(ascii.patches()[2].name, "sym");
    EXPECT_EQ(ascii.patches()[2].type, PatchType::Symmetry);  // symmetryPlane in the file
}

TEST(PolyMeshReader, MissingFolderAndFilesAreNamed)
{
    EXPECT_THAT(errorOf("/nonexistent/polyMesh"), HasSubstr("/nonexistent/polyMesh: no such polyMesh folder"));
    meshtest::ScratchDir scratch("reader-missing");
    fs::copy(fixture("gradedBlocks"), scratch.path());
    fs::remove(scratch.path() / "owner");
    EXPECT_THAT(errorOf(scratch.path()), HasSubstr("owner: no such file (nor owner.gz)"));
}

TEST(PolyMeshReader, MalformedAsciiNamesFileLineAndReason)
{
    {
        BrokenCopy copy("points", "(0.5 0 0)", "(0.5 abc 0)");
        EXPECT_THAT(errorOf(copy.dir()), HasSubstr(copy.at("points") + "expected a number, found 'abc'"));
    }
    {
        BrokenCopy copy("owner", "234\n(", "236\n(");
        EXPECT_THAT(errorOf(copy.dir()), HasSubstr("the list ends after 234 of its 236 entries"));
    }
    {
        BrokenCopy copy("faces", "4(1 5 25 21)", "4(1 5 25 21 7)");
        EXPECT_THAT(errorOf(copy.dir()), HasSubstr(copy.at("faces") + "the face has more than its 4 points"));
    }
    {
        BrokenCopy copy("faces", "4(1 5 25 21)", "4(1 5 2.5 21)");
        EXPECT_THAT(errorOf(copy.dir()), HasSubstr(copy.at("faces") + "expected an integer, found '2.5'"));
    }
    {
        BrokenCopy copy("neighbour", "FoamFile", "FoamFil");
        EXPECT_THAT(errorOf(copy.dir()), HasSubstr(copy.at("neighbour") + "expected the FoamFile header"));
    }
    {
        BrokenCopy copy("points", "format      ascii;", "format      text;");
        EXPECT_THAT(errorOf(copy.dir()), HasSubstr(copy.at("points") + "unknown format 'text'"));
    }
    {
        BrokenCopy copy("boundary", "type            patch;", "type            cyclic;");
        EXPECT_THAT(errorOf(copy.dir()),
                    HasSubstr("patch 'inlet' has type 'cyclic', which Keelson does not support"));
    }
    {
        BrokenCopy copy("boundary", "startFace       134;", "startFace       135;");
        EXPECT_THAT(errorOf(copy.dir()), HasSubstr("inconsistent polyMesh: mesh: patch 'walls' starts at face 135"));
    }
    {
        BrokenCopy copy("owner", "\n0\n", "\n0\n0\n");
        EXPECT_THAT(errorOf(copy.dir()), HasSubstr("the list has more than its 234 entries"));
    }
}

TEST(PolyMeshReader, TruncatedBinaryAndCorruptCompressedFilesAreReported)
{
    meshtest::ScratchDir scratch("reader-binary");
    fs::copy(fixture("gradedBlocksBinary"), scratch.path());
    std::string points = meshtest::readText(scratch.path() / "points");
    points.resize(points.size() - 400);
    meshtest::writeText(scratch.path() / "points", points);
    EXPECT_THAT(errorOf(scratch.path()),
                HasSubstr("points:21: the binary list needs 3096 bytes but only"));

    meshtest::ScratchDir gz("reader-gz");
    fs::copy(fixture("gradedBlocksCompressed"), gz.path());
    std::string faces = meshtest::readText(gz.path() / "faces.gz");
    faces.resize(faces.size() / 2);
    meshtest::writeText(gz.path() / "faces.gz", faces);
    EXPECT_THAT(errorOf(gz.path()), HasSubstr("faces.gz: the compressed data is truncated or corrupt"));
}

// Binary list content as OpenFOAM lays it out: size, '(', raw values, ')'. `components`
// values make one element (3 for vectors).
template <class T>
std::string binaryList(const std::vector<T>& values, std::size_t components = 1)
{
    // Appended piece by piece: "literal" + std::string trips GCC 12's -Wrestrict.
    std::string s(1, '\n');
    s += std::to_string(values.size() / components);
    s += "\n(";
    s.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    return s + ")\n";
}

std::string binaryHeader(const std::string& cls, const std::string& object, const std::string& arch)
{
    return "FoamFile\n{\n    format binary;\n    class " + cls + ";\n    arch \"" + arch +
           "\";\n    object " + object + ";\n}\n";
}

TEST(PolyMeshReader, HonoursArchLabelAndScalarSizes)
{
    // One tetrahedron, written with 64-bit labels and 32-bit scalars.
    meshtest::ScratchDir scratch("reader-arch");
    const fs::path& dir = scratch.path();
    const std::string arch = "LSB;label=64;scalar=32";
    const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    meshtest::writeText(dir / "points", binaryHeader("vectorField", "points", arch) + binaryList(xyz, 3));
    std::vector<std::int64_t> offsets = {0, 3, 6, 9, 12};
    std::vector<std::int64_t> labels = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    meshtest::writeText(dir / "faces", binaryHeader("faceCompactList", "faces", arch) +
                                          binaryList(offsets) + binaryList(labels));
    meshtest::writeText(dir / "owner", binaryHeader("labelList", "owner", arch) +
                                          binaryList(std::vector<std::int64_t>{0, 0, 0, 0}));
    // An empty binary list is its size alone.
    meshtest::writeText(dir / "neighbour", binaryHeader("labelList", "neighbour", arch) + "\n0\n");
    meshtest::writeText(dir / "boundary",
                       "FoamFile { format ascii; class polyBoundaryMesh; object boundary; }\n"
                       "1 ( walls { type wall; inGroups List<word> 1(wall); nFaces 4; "
                       "startFace 0; } )\n");
    const PolyMesh mesh = openfoam::readPolyMesh(dir);
    EXPECT_EQ(mesh.nCells(), 1);
    EXPECT_EQ(mesh.nInternalFaces(), 0);
    ASSERT_EQ(mesh.nPoints(), 4);
    EXPECT_EQ(mesh.points()[3], Vec3(0, 0, 1));
    EXPECT_EQ(mesh.faceLists()[3], (PolyMesh::Face{1, 2, 3}));
    // Volume of the unit corner tetrahedron, 1/6, to round-off.
    EXPECT_NEAR(mesh.totalVolume(), 1.0 / 6.0, 1e-15);

    meshtest::writeText(dir / "owner", binaryHeader("labelList", "owner", arch) +
                                          binaryList(std::vector<std::int64_t>{0, 0, 0, 1LL << 40}));
    EXPECT_THAT(errorOf(dir), HasSubstr("the 64-bit label 1099511627776 does not fit 32 bits"));
}

TEST(PolyMeshReader, AcceptsNeighbourPaddedWithMinusOne)
{
    meshtest::ScratchDir scratch("reader-padded");
    fs::copy(fixture("gradedBlocks"), scratch.path());
    std::string neighbour = meshtest::readText(scratch.path() / "neighbour");
    const std::size_t close = neighbour.rfind(')');
    std::string padding;
    for (int f = 126; f < 234; ++f) padding += "-1\n";
    neighbour.insert(close, padding);
    neighbour.replace(neighbour.find("\n126\n"), 5, "\n234\n");
    meshtest::writeText(scratch.path() / "neighbour", neighbour);
    meshtest::expectSameMesh(openfoam::readPolyMesh(scratch.path()),
                            openfoam::readPolyMesh(fixture("gradedBlocks")), 0.0);
}

}  // namespace
}  // namespace keelson
