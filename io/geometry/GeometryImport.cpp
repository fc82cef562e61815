#include "io/geometry/GeometryImport.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "io/geometry/AssimpSceneConversion.h"
#include "io/geometry/Gzip.h"
#include "io/geometry/StlInspection.h"

namespace keelson {

GeometryImportError::GeometryImportError(std::filesystem::path file, const std::string& reason)
    : std::runtime_error("geometry import of '" + file.string() + "': " + reason),
      file_(std::move(file))
{
}

namespace {

std::string lowercase(std::string text)
{
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

// "hull.stl.gz" → {"stl", true}; "hull.OBJ" → {"obj", false}.
std::pair<std::string, bool> formatOf(const std::filesystem::path& file)
{
    std::string extension = lowercase(file.extension().string());
    bool gzipped = false;
    if (extension == ".gz") {
        gzipped = true;
        extension = lowercase(file.stem().extension().string());
    }
    if (!extension.empty() && extension.front() == '.') {
        extension.erase(extension.begin());
    }
    return {extension, gzipped};
}

std::string surfaceName(const std::filesystem::path& file, const GeometryImportOptions& options)
{
    if (!options.name.empty()) {
        return options.name;
    }
    std::filesystem::path stem = file.filename();
    while (stem.has_extension()) {
        stem = stem.stem();
    }
    return stem.string();
}

std::vector<char> readBytes(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw GeometryImportError(file, "cannot be opened for reading");
    }
    const auto size = std::filesystem::file_size(file);
    std::vector<char> bytes(size);
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    if (static_cast<std::uintmax_t>(in.gcount()) != size) {
        throw GeometryImportError(file, "could not be read completely");
    }
    return bytes;
}

std::string formatBytes(std::uintmax_t bytes)
{
    std::ostringstream out;
    if (bytes >= 1000000) {
        out << std::fixed << std::setprecision(1) << static_cast<double>(bytes) / 1e6 << " MB";
    } else if (bytes >= 1000) {
        out << std::fixed << std::setprecision(1) << static_cast<double>(bytes) / 1e3 << " kB";
    } else {
        out << bytes << " bytes";
    }
    return out.str();
}

// Only triangulation: every other repair is SurfaceCleanup's, which counts it.
constexpr unsigned kAssimpSteps = aiProcess_Triangulate;

}  // namespace

std::string ImportReport::describeTriangle(Label triangle) const
{
    for (const ImportedMesh& mesh : meshes) {
        if (triangle >= mesh.firstTriangle && triangle < mesh.firstTriangle + mesh.nTriangles) {
            return "triangle " + std::to_string(triangle - mesh.firstTriangle) + " of '" +
                   mesh.name + "'";
        }
    }
    return "triangle " + std::to_string(triangle);
}

std::string ImportReport::summary() const
{
    std::ostringstream out;
    out << file.string() << ": " << (format.empty() ? "?" : format) << (gzipped ? ", gzipped" : "")
        << ", " << formatBytes(fileBytes);
    if (gzipped) {
        out << " (" << formatBytes(decompressedBytes) << " inflated)";
    }
    out << "; " << meshes.size() << (meshes.size() == 1 ? " mesh" : " meshes");
    for (std::size_t i = 0; i < meshes.size() && i < 8; ++i) {
        out << (i == 0 ? ": " : ", ") << "'" << meshes[i].name << "' (" << meshes[i].nTriangles
            << ")";
    }
    if (meshes.size() > 8) {
        out << ", ...";
    }
    out << "\n";
    if (ignoredFaces > 0) {
        out << ignoredFaces << " point and line primitives ignored (not surfaces)\n";
    }
    if (invalidFaces > 0) {
        out << invalidFaces << " faces with a corner index out of range dropped\n";
    }
    for (const std::string& warning : warnings) {
        out << warning << "\n";
    }
    out << cleanup.summary([this](Label t) { return describeTriangle(t); });
    return out.str();
}

ImportedSurface importGeometry(const std::filesystem::path& file,
                               const GeometryImportOptions& options)
{
    std::error_code error;
    if (!std::filesystem::exists(file, error)) {
        throw GeometryImportError(file, "the file does not exist");
    }
    if (!std::filesystem::is_regular_file(file, error)) {
        throw GeometryImportError(file, "is not a regular file");
    }
    SurfaceTransform toKeelson;
    try {
        options.transform.validate();
        toKeelson.scale = Vec3::Constant(metresPer(options.unit));
        toKeelson.rotation = options.axes.toKeelson();
    } catch (const std::invalid_argument& invalid) {
        throw std::invalid_argument("geometry import of '" + file.string() +
                                    "': " + invalid.what());
    }

    ImportReport report;
    report.file = file;
    report.fileBytes = std::filesystem::file_size(file);
    const auto [format, gzipped] = formatOf(file);
    report.format = format;
    report.gzipped = gzipped;
    if (report.fileBytes == 0) {
        throw GeometryImportError(file, "the file is empty (0 bytes)");
    }
    if (format.empty()) {
        throw GeometryImportError(file, "has no file extension to tell its format");
    }
    Assimp::Importer importer;
    if (!importer.IsExtensionSupported("." + format)) {
        throw GeometryImportError(file, "assimp does not read the format '." + format + "'");
    }
    // Keep Collada's coordinates as stored (see AssimpSceneConversion for 3DS).
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);

    const aiScene* scene = nullptr;
    std::vector<char> bytes;
    try {
        if (gzipped || format == "stl") {
            bytes = readBytes(file);
            if (gzipped) {
                bytes = gunzip(bytes, "the file");
                report.decompressedBytes = bytes.size();
                if (bytes.empty()) {
                    throw GeometryImportError(file, "decompresses to nothing (0 bytes)");
                }
            }
            std::size_t usable = bytes.size();
            if (format == "stl") {
                const StlInspection stl = inspectStl(bytes.data(), bytes.size(),
                                                     gzipped ? "the inflated file" : "the file");
                usable = stl.usableBytes;
                if (!stl.warning.empty()) {
                    report.warnings.push_back(stl.warning);
                }
            }
            scene = importer.ReadFileFromMemory(bytes.data(), usable, kAssimpSteps, format.c_str());
        } else {
            scene = importer.ReadFile(file.string(), kAssimpSteps);
        }
    } catch (const GeometryImportError&) {
        throw;
    } catch (const std::runtime_error& failure) {
        // gunzip and inspectStl name the file themselves.
        throw GeometryImportError(file, failure.what());
    }
    if (scene == nullptr) {
        throw GeometryImportError(
            file, std::string("assimp could not read it: ") + importer.GetErrorString());
    }
    if (scene->mNumMeshes == 0) {
        throw GeometryImportError(file, "the file holds no meshes (no surface geometry)");
    }

    SceneTriangles raw = collectSceneTriangles(*scene);
    importer.FreeScene();
    bytes = {};
    report.meshes = std::move(raw.meshes);
    report.ignoredFaces = raw.ignoredFaces;
    report.invalidFaces = raw.invalidFaces;
    if (raw.surface.empty()) {
        throw GeometryImportError(file, "the file holds no triangles (" +
                                            std::to_string(raw.ignoredFaces) +
                                            " point or line primitives)");
    }
    raw.surface.transform(toKeelson);
    raw.surface.transform(options.transform);

    SurfaceCleanupOptions cleanupOptions;
    cleanupOptions.mergeTolerance = options.mergeTolerance;
    CleanedSurface cleaned = cleanSurface(raw.surface, cleanupOptions);
    report.cleanup = std::move(cleaned.report);
    if (cleaned.surface.empty()) {
        throw GeometryImportError(file, "no usable triangles remain:\n" + report.summary());
    }
    return {surfaceName(file, options), std::move(cleaned.surface), std::move(report)};
}

std::vector<ImportedSurface> importGeometries(const std::vector<GeometrySource>& sources)
{
    std::set<std::string> names;
    for (const GeometrySource& source : sources) {
        const std::string name = surfaceName(source.file, source.options);
        if (!names.insert(name).second) {
            throw std::invalid_argument("geometry import: two surfaces are named '" + name +
                                        "' (set GeometryImportOptions::name to tell them apart)");
        }
    }
    std::vector<ImportedSurface> surfaces;
    surfaces.reserve(sources.size());
    for (const GeometrySource& source : sources) {
        surfaces.push_back(importGeometry(source.file, source.options));
    }
    return surfaces;
}

std::vector<std::string> supportedGeometryExtensions()
{
    Assimp::Importer importer;
    std::string list;
    importer.GetExtensionList(list);  // "*.3ds;*.obj;..."
    std::vector<std::string> extensions;
    std::stringstream stream(list);
    std::string item;
    while (std::getline(stream, item, ';')) {
        const std::size_t dot = item.find('.');
        if (dot != std::string::npos) {
            extensions.push_back(lowercase(item.substr(dot + 1)));
        }
    }
    const std::size_t plain = extensions.size();
    for (std::size_t i = 0; i < plain; ++i) {
        extensions.push_back(extensions[i] + ".gz");
    }
    return extensions;
}

bool isSupportedGeometryFile(const std::filesystem::path& file)
{
    const auto [format, gzipped] = formatOf(file);
    if (format.empty()) {
        return false;
    }
    Assimp::Importer importer;
    return importer.IsExtensionSupported("." + format);
}

}  // namespace keelson
