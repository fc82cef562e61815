// Geometry import through assimp: formats, gzip, units, axes, transforms, regions and
// several named surfaces. Each fixture is written by the test into a temporary folder.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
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

// STL stores 32-bit floats: coordinates of order one carry ~6e-8 relative error, so
// volumes and positions agree with the double-precision body to ~1e-6.
constexpr Scalar kFloatTolerance = 1e-6;

class GeometryImport : public ::testing::Test {
protected:
    void SetUp() override
    {
        folder_ = fs::temp_directory_path() /
                  ("keelson-geometry-import-" + std::to_string(::getpid()) + "-" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }

    fs::path path(const std::string& name) const { return folder_ / name; }

    fs::path writeText(const std::string& name, const std::string& text) const
    {
        std::ofstream(path(name), std::ios::binary) << text;
        return path(name);
    }

    fs::path folder_;
};

// A 2 × 1 × 0.5 box with one corner at the origin, 8 points, 6 quads.
const char* const kBoxPoints =
    "0 0 0\n2 0 0\n2 1 0\n0 1 0\n0 0 0.5\n2 0 0.5\n2 1 0.5\n0 1 0.5\n";
// Quads counter-clockwise seen from outside (0-based).
const int kBoxQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

void expectBox(const TriSurface& s, const Vec3& lo, const Vec3& hi)
{
    EXPECT_EQ(s.nPoints(), 8);
    EXPECT_EQ(s.nTriangles(), 12);
    EXPECT_NEAR(s.volume(), (hi - lo).prod(), kFloatTolerance);
    EXPECT_LT((s.boundingBox().min - lo).norm(), kFloatTolerance);
    EXPECT_LT((s.boundingBox().max - hi).norm(), kFloatTolerance);
}

std::string base64(const std::string& bytes)
{
    static const char* const table =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                           (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                           static_cast<unsigned char>(bytes[i + 2]);
        for (int k = 3; k >= 0; --k) {
            out += table[(v >> (6 * k)) & 63];
        }
    }
    if (i + 1 == bytes.size()) {
        const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
        out += std::string{table[(v >> 18) & 63], table[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == bytes.size()) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                           (static_cast<unsigned char>(bytes[i + 1]) << 8);
        out += std::string{table[(v >> 18) & 63], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
    }
    return out;
}

}  // namespace

TEST_F(GeometryImport, BinaryStlBecomesAClosedSurface)
{
    const TriSurface box = makeBox(Vec3(0.0, 0.0, 0.0), Vec3(2.0, 1.0, 0.5));
    writeStl(path("box.stl"), box, StlEncoding::Binary);
    const ImportedSurface imported = importGeometry(path("box.stl"));
    EXPECT_EQ(imported.name, "box");
    expectBox(imported.surface, Vec3::Zero(), Vec3(2.0, 1.0, 0.5));
    const ImportReport& r = imported.report;
    EXPECT_EQ(r.format, "stl");
    EXPECT_EQ(r.fileBytes, 84u + 50u * 12u);
    EXPECT_EQ(r.cleanup.mergedPoints, 36 - 8);  // STL stores three corners per facet
    EXPECT_TRUE(r.cleanup.closed);
    EXPECT_EQ(r.cleanup.orientation.flippedTriangles, 0);
    EXPECT_NE(r.summary().find("closed surface"), std::string::npos) << r.summary();
}

TEST_F(GeometryImport, AsciiStlSolidsBecomeRegions)
{
    // Two solids (hull and a separate appendage), each closed.
    const TriSurface hull = makeBox(Vec3(0.0, -0.5, 0.0), Vec3(4.0, 0.5, 1.0), 2, 1, 1);
    TriSurface rudder = makeBox(Vec3(-0.3, -0.05, 0.1), Vec3(-0.1, 0.05, 0.6));
    VectorList points = hull.points();
    auto triangles = hull.triangles();
    LabelList regions(triangles.size(), 0);
    for (const auto& t : rudder.triangles()) {
        triangles.push_back({t[0] + hull.nPoints(), t[1] + hull.nPoints(), t[2] + hull.nPoints()});
        regions.push_back(1);
    }
    points.insert(points.end(), rudder.points().begin(), rudder.points().end());
    writeStl(path("ship.stl"), TriSurface(points, triangles, regions, {"hull", "rudder"}),
             StlEncoding::Ascii);

    const ImportedSurface imported = importGeometry(path("ship.stl"));
    const TriSurface& s = imported.surface;
    ASSERT_EQ(imported.report.meshes.size(), 2u);
    EXPECT_EQ(imported.report.meshes[0].name, "hull");
    EXPECT_EQ(imported.report.meshes[1].name, "rudder");
    EXPECT_EQ(s.regionNames(), (std::vector<std::string>{"hull", "rudder"}));
    Label rudderTriangles = 0;
    for (const Label r : s.triangleRegions()) {
        rudderTriangles += r == 1 ? 1 : 0;
    }
    EXPECT_EQ(rudderTriangles, 12);
    EXPECT_TRUE(imported.report.cleanup.closed);
    EXPECT_EQ(imported.report.cleanup.orientation.closedComponents, 2);
    EXPECT_NEAR(s.volume(), 4.0 + 0.2 * 0.1 * 0.5, kFloatTolerance);
}

TEST_F(GeometryImport, ObjQuadsAreTriangulatedAndGroupsNamed)
{
    std::string obj = "# box\n";
    for (const char* line = kBoxPoints; *line != '\0';) {
        const char* end = std::strchr(line, '\n');
        obj += "v " + std::string(line, end) + "\n";
        line = end + 1;
    }
    obj += "g hull\n";
    for (const auto& q : kBoxQuads) {
        obj += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " +
               std::to_string(q[2] + 1) + " " + std::to_string(q[3] + 1) + "\n";
    }
    const ImportedSurface imported = importGeometry(writeText("hull.obj", obj));
    expectBox(imported.surface, Vec3::Zero(), Vec3(2.0, 1.0, 0.5));
    EXPECT_TRUE(imported.report.cleanup.closed);
    ASSERT_EQ(imported.report.meshes.size(), 1u);
    EXPECT_EQ(imported.report.meshes[0].name, "hull");
    // Assimp's OBJ reader gives every face its own corners (24 for the 6 quads); the
    // merge restores the 8 shared points.
    EXPECT_EQ(imported.report.cleanup.mergedPoints, 24 - 8);
}

TEST_F(GeometryImport, PlyAndOffAreRead)
{
    std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
        "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
    ply += kBoxPoints;
    std::string off = "OFF\n8 6 0\n";
    off += kBoxPoints;
    for (const auto& q : kBoxQuads) {
        const std::string face = "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " +
                                 std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
        ply += face;
        off += face;
    }
    for (const fs::path& file : {writeText("box.ply", ply), writeText("box.off", off)}) {
        SCOPED_TRACE(file.string());
        const ImportedSurface imported = importGeometry(file);
        expectBox(imported.surface, Vec3::Zero(), Vec3(2.0, 1.0, 0.5));
        EXPECT_TRUE(imported.report.cleanup.closed);
    }
}

TEST_F(GeometryImport, GltfNodeTransformsAreApplied)
{
    // A glTF 2.0 box in an embedded buffer (float positions, uint16 indices), placed by
    // its node 10 m along x.
    std::string buffer;
    const float corners[8][3] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0},
                                 {0, 0, 0.5f}, {2, 0, 0.5f}, {2, 1, 0.5f}, {0, 1, 0.5f}};
    buffer.append(reinterpret_cast<const char*>(corners), sizeof(corners));
    for (const auto& q : kBoxQuads) {
        for (const int k : {q[0], q[1], q[2], q[0], q[2], q[3]}) {
            const auto index = static_cast<std::uint16_t>(k);
            buffer.append(reinterpret_cast<const char*>(&index), sizeof(index));
        }
    }
    const std::string gltf =
        R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
        R"("nodes":[{"mesh":0,"name":"keel","translation":[10,0,0]}],)"
        R"("meshes":[{"name":"keel","primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
        R"("buffers":[{"byteLength":168,"uri":"data:application/octet-stream;base64,)" +
        base64(buffer) +
        R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},)"
        R"({"buffer":0,"byteOffset":96,"byteLength":72}],)"
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3",)"
        R"("min":[0,0,0],"max":[2,1,0.5]},)"
        R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
    ASSERT_EQ(buffer.size(), 168u);
    const ImportedSurface imported = importGeometry(writeText("keel.gltf", gltf));
    expectBox(imported.surface, Vec3(10.0, 0.0, 0.0), Vec3(12.0, 1.0, 0.5));
    EXPECT_TRUE(imported.report.cleanup.closed);
    EXPECT_EQ(imported.report.format, "gltf");
}

TEST_F(GeometryImport, GzippedStlIsInflatedInMemory)
{
    const TriSurface sphere = makeSphere(Vec3(0.0, 0.0, 1.0), 1.0, 10, 20);
    writeStl(path("plain.stl"), sphere, StlEncoding::Ascii);
    std::ifstream in(path("plain.stl"), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    gzFile gz = gzopen(path("sphere.stl.gz").c_str(), "wb");
    ASSERT_NE(gz, nullptr);
    ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())),
              static_cast<int>(text.size()));
    gzclose(gz);

    const ImportedSurface imported = importGeometry(path("sphere.stl.gz"));
    EXPECT_EQ(imported.name, "sphere");
    EXPECT_TRUE(imported.report.gzipped);
    EXPECT_EQ(imported.report.format, "stl");
    EXPECT_EQ(imported.report.decompressedBytes, text.size());
    EXPECT_EQ(imported.surface.nTriangles(), sphere.nTriangles());
    EXPECT_EQ(imported.surface.nPoints(), sphere.nPoints());
    EXPECT_NEAR(imported.surface.volume(), sphere.volume(), kFloatTolerance);
    EXPECT_TRUE(isSupportedGeometryFile(path("sphere.stl.gz")));
}

TEST_F(GeometryImport, UnitsAxesAndTransformAreAppliedInOrder)
{
    // A CAD export in millimetres, y-up, with the bow towards −z: a box 2000 long (along
    // −z), 500 high (y) and 1000 wide (x).
    const TriSurface cad = makeBox(Vec3(0.0, 0.0, -2000.0), Vec3(1000.0, 500.0, 0.0));
    writeStl(path("cad.stl"), cad);
    GeometryImportOptions options;
    options.name = "hull";
    options.unit = LengthUnit::Millimetre;
    options.axes.forward = Axis::MinusZ;
    options.axes.up = Axis::PlusY;
    options.transform.translation = Vec3(0.0, 0.0, -0.1);
    const ImportedSurface imported = importGeometry(path("cad.stl"), options);
    EXPECT_EQ(imported.name, "hull");
    // Keelson x = −z_file, z = y_file, y = z × x = −x_file; then 0.1 m down.
    expectBox(imported.surface, Vec3(0.0, -1.0, -0.1), Vec3(2.0, 0.0, 0.4));
    EXPECT_TRUE(imported.report.cleanup.closed);
    EXPECT_GT(imported.surface.volume(), 0.0);  // a proper rotation keeps normals outward

    // A mirroring scale keeps normals outward too.
    options.transform.scale = Vec3(1.0, -1.0, 1.0);
    const ImportedSurface mirrored = importGeometry(path("cad.stl"), options);
    expectBox(mirrored.surface, Vec3(0.0, 0.0, -0.1), Vec3(2.0, 1.0, 0.4));
    EXPECT_EQ(mirrored.report.cleanup.orientation.flippedTriangles, 0);

    options.axes.up = Axis::MinusZ;
    EXPECT_THROW(importGeometry(path("cad.stl"), options), std::invalid_argument);
}

TEST_F(GeometryImport, SeveralNamedSurfaces)
{
    writeStl(path("hull.stl"), makeBox(Vec3(0.0, -0.5, 0.0), Vec3(5.0, 0.5, 1.0)));
    writeStl(path("part.stl"), makeSphere(Vec3(-0.2, 0.0, 0.3), 0.1, 6, 12));
    GeometrySource hull{path("hull.stl"), {}};
    GeometrySource propeller{path("part.stl"), {}};
    propeller.options.name = "propeller";
    const auto surfaces = importGeometries({hull, propeller});
    ASSERT_EQ(surfaces.size(), 2u);
    EXPECT_EQ(surfaces[0].name, "hull");
    EXPECT_EQ(surfaces[1].name, "propeller");
    EXPECT_TRUE(surfaces[1].report.cleanup.closed);

    GeometrySource again{path("part.stl"), {}};
    again.options.name = "hull";
    EXPECT_THROW(importGeometries({hull, again}), std::invalid_argument);
}

TEST(GeometryImportFormats, ListsWhatAssimpReads)
{
    const auto extensions = supportedGeometryExtensions();
    for (const char* wanted : {"stl", "obj", "ply", "gltf", "glb", "3ds", "off", "stl.gz",
                               "obj.gz"}) {
        EXPECT_NE(std::find(extensions.begin(), extensions.end(), wanted), extensions.end())
            << wanted;
    }
    EXPECT_FALSE(isSupportedGeometryFile("hull.xyz"));
    EXPECT_FALSE(isSupportedGeometryFile("hull"));
}

TEST(GeometryImportOptionsParsing, UnitsAndAxesFromText)
{
    EXPECT_EQ(lengthUnitFromString("MM"), LengthUnit::Millimetre);
    EXPECT_EQ(lengthUnitFromString("feet"), LengthUnit::Foot);
    EXPECT_EQ(lengthUnitFromString("furlong"), std::nullopt);
    EXPECT_DOUBLE_EQ(metresPer(LengthUnit::Inch), 0.0254);
    EXPECT_DOUBLE_EQ(metresPer(LengthUnit::Foot), 0.3048);
    EXPECT_DOUBLE_EQ(metresPer(LengthUnit::Centimetre), 0.01);
    EXPECT_EQ(axisFromString("-Y"), Axis::MinusY);
    EXPECT_EQ(axisFromString("z"), Axis::PlusZ);
    EXPECT_EQ(axisFromString("w"), std::nullopt);
    AxisConvention yUp{Axis::PlusX, Axis::PlusY};
    EXPECT_LT((yUp.toKeelson() * Vec3::UnitY() - Vec3::UnitZ()).norm(), 1e-15);
    EXPECT_NEAR(yUp.toKeelson().determinant(), 1.0, 1e-15);
}

TEST_F(GeometryImport, ThreeDsKeepsTheFileCoordinates)
{
    // A minimal 3DS file: main chunk, editor, object "keel", triangle mesh with its
    // vertex and face lists. Each chunk is a uint16 id and a uint32 length (with header).
    const auto chunk = [](std::uint16_t id, const std::string& data) {
        std::string out(6, '\0');
        const auto length = static_cast<std::uint32_t>(6 + data.size());
        std::memcpy(out.data(), &id, 2);
        std::memcpy(out.data() + 2, &length, 4);
        return out + data;
    };
    const auto bytes = [](const auto& value) {
        return std::string(reinterpret_cast<const char*>(&value), sizeof(value));
    };
    const float corners[8][3] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0},
                                 {0, 0, 0.5f}, {2, 0, 0.5f}, {2, 1, 0.5f}, {0, 1, 0.5f}};
    std::string vertices = bytes(std::uint16_t{8});
    vertices.append(reinterpret_cast<const char*>(corners), sizeof(corners));
    std::string faces = bytes(std::uint16_t{12});
    for (const auto& q : kBoxQuads) {
        for (const auto& t : {std::array{q[0], q[1], q[2]}, std::array{q[0], q[2], q[3]}}) {
            for (const int k : t) {
                faces += bytes(static_cast<std::uint16_t>(k));
            }
            faces += bytes(std::uint16_t{0});  // edge flags
        }
    }
    const std::string mesh = chunk(0x4100, chunk(0x4110, vertices) + chunk(0x4120, faces));
    const std::string object = chunk(0x4000, std::string("keel", 5) + mesh);
    const std::string file =
        chunk(0x4D4D, chunk(0x0002, bytes(std::uint32_t{3})) + chunk(0x3D3D, object));
    const ImportedSurface imported = importGeometry(writeText("keel.3ds", file));
    expectBox(imported.surface, Vec3::Zero(), Vec3(2.0, 1.0, 0.5));
    EXPECT_TRUE(imported.report.cleanup.closed);
}

TEST_F(GeometryImport, ColladaKeepsTheFileCoordinates)
{
    // Z_UP Collada: assimp would turn it to y-up unless told not to.
    std::string positions;
    std::string indices;
    for (const char* p = kBoxPoints; *p != '\0'; ++p) {
        positions += *p == '\n' ? ' ' : *p;
    }
    for (const auto& q : kBoxQuads) {
        for (const int k : {q[0], q[1], q[2], q[0], q[2], q[3]}) {
            indices += std::to_string(k) + " ";
        }
    }
    const std::string dae =
        R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="box" name="box"><mesh>
    <source id="box-positions"><float_array id="box-array" count="24">)" +
        positions + R"(</float_array>
      <technique_common><accessor source="#box-array" count="8" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="box-vertices"><input semantic="POSITION" source="#box-positions"/></vertices>
    <triangles count="12"><input semantic="VERTEX" source="#box-vertices" offset="0"/>
      <p>)" + indices + R"(</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="hull" name="hull"><instance_geometry url="#box"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
    const ImportedSurface imported = importGeometry(writeText("hull.dae", dae));
    expectBox(imported.surface, Vec3::Zero(), Vec3(2.0, 1.0, 0.5));
    EXPECT_TRUE(imported.report.cleanup.closed);
}
