#pragma once
// Import of hull, propeller, rudder and appendage surfaces through assimp into the solver's
// TriSurface (the solver never sees assimp). Reads every format the installed assimp reads
// (STL ASCII and binary, OBJ, PLY, glTF/GLB, 3DS, Collada, OFF, ...; see
// supportedGeometryExtensions()) and gzip-compressed files (*.stl.gz, *.obj.gz, ... as
// OpenFOAM ships them), which are inflated into memory and handed to assimp with the
// inner extension as the format hint.
//
// Assimp is asked to triangulate polygons and nothing else: merging points, dropping bad
// triangles and fixing normals is done by SurfaceCleanup so that each repair is counted
// and reported (ImportReport). Each mesh of the file (an STL solid, an OBJ group, a glTF
// mesh) becomes a named region of the surface; the file's node transforms are applied,
// but not the turns to a y-up frame assimp adds for 3DS and Collada, so the coordinates
// are those the file stores.
// Then the options' unit, axes and transform (GeometryImportOptions.h) are applied, and
// the cleanup runs in Keelson's axes and metres, so reported locations are in those.
//
// Failures (missing, empty, truncated or unreadable files, no triangles) throw
// GeometryImportError naming the file and the reason. Open or non-manifold surfaces are
// not failures: they are reported, stay usable for display, and HydrostaticHull refuses
// them with its own message.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/geometry/GeometryImportOptions.h"
#include "solver/geometry/SurfaceCleanup.h"
#include "solver/geometry/TriSurface.h"

namespace keelson {

class GeometryImportError : public std::runtime_error {
public:
    GeometryImportError(std::filesystem::path file, const std::string& reason);
    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
};

struct ImportedMesh {
    std::string name;         // region name in the surface
    Label firstTriangle = 0;  // in the file's triangle order (the cleanup's input order)
    Label nTriangles = 0;
};

struct ImportReport {
    std::filesystem::path file;
    std::string format;  // the extension assimp was told, e.g. "stl"
    bool gzipped = false;
    std::uintmax_t fileBytes = 0;
    std::uintmax_t decompressedBytes = 0;  // gzipped files only
    std::vector<ImportedMesh> meshes;
    Label ignoredFaces = 0;  // points and lines in the file (not surfaces)
    Label invalidFaces = 0;  // faces with a corner index out of range (dropped)
    std::vector<std::string> warnings;
    SurfaceCleanupReport cleanup;

    // "face k of mesh 'name'" for a triangle index in the file's order.
    std::string describeTriangle(Label triangle) const;
    // Human-readable summary: file, format, meshes, then every repair with counts and
    // locations (SurfaceCleanupReport::summary).
    std::string summary() const;
};

struct ImportedSurface {
    std::string name;
    TriSurface surface;
    ImportReport report;
};

ImportedSurface importGeometry(const std::filesystem::path& file,
                               const GeometryImportOptions& options = {});

// Several named surfaces of one case (hull, propeller, rudder, ...).
struct GeometrySource {
    std::filesystem::path file;
    GeometryImportOptions options;  // options.name names the surface
};

// Imports each source in order. Throws std::invalid_argument when two surfaces would have
// the same name (names default to the file name without extensions).
std::vector<ImportedSurface> importGeometries(const std::vector<GeometrySource>& sources);

// Lower-case extensions without the dot that importGeometry accepts, e.g. "stl", "obj",
// "stl.gz".
std::vector<std::string> supportedGeometryExtensions();
bool isSupportedGeometryFile(const std::filesystem::path& file);

}  // namespace keelson
