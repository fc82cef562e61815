#include "io/geometry/AssimpSceneConversion.h"

#include <set>
#include <string>

#include <assimp/scene.h>

namespace keelson {

namespace {

struct Collector {
    const aiScene& scene;
    VectorList points;
    std::vector<TriSurface::Triangle> triangles;
    LabelList regions;
    std::vector<std::string> names;
    std::set<std::string> used;
    std::vector<bool> meshSeen;
    SceneTriangles out;

    std::string uniqueName(std::string name)
    {
        if (used.insert(name).second) {
            return name;
        }
        for (int copy = 2;; ++copy) {
            const std::string candidate = name + "#" + std::to_string(copy);
            if (used.insert(candidate).second) {
                return candidate;
            }
        }
    }

    void addMesh(unsigned meshIndex, const aiMatrix4x4& transform, const std::string& nodeName)
    {
        const aiMesh& mesh = *scene.mMeshes[meshIndex];
        meshSeen[meshIndex] = true;
        std::string name = mesh.mName.length > 0 ? std::string(mesh.mName.C_Str()) : nodeName;
        if (name.empty()) {
            name = "mesh" + std::to_string(meshIndex);
        }
        name = uniqueName(name);
        const auto region = static_cast<Label>(names.size());
        names.push_back(name);
        const auto base = static_cast<Label>(points.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
            points.emplace_back(p.x, p.y, p.z);
        }
        ImportedMesh record{name, static_cast<Label>(triangles.size()), 0};
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices < 3) {
                ++out.ignoredFaces;
                continue;
            }
            bool valid = true;
            for (unsigned k = 0; k < face.mNumIndices; ++k) {
                valid = valid && face.mIndices[k] < mesh.mNumVertices;
            }
            if (!valid) {
                ++out.invalidFaces;
                continue;
            }
            // aiProcess_Triangulate leaves only triangles; fan anything else defensively.
            for (unsigned k = 1; k + 1 < face.mNumIndices; ++k) {
                triangles.push_back({base + static_cast<Label>(face.mIndices[0]),
                                     base + static_cast<Label>(face.mIndices[k]),
                                     base + static_cast<Label>(face.mIndices[k + 1])});
                regions.push_back(region);
            }
        }
        record.nTriangles = static_cast<Label>(triangles.size()) - record.firstTriangle;
        out.meshes.push_back(record);
    }

    // `transform` already includes this node's own transformation.
    void walk(const aiNode& node, const aiMatrix4x4& transform)
    {
        for (unsigned i = 0; i < node.mNumMeshes; ++i) {
            if (node.mMeshes[i] < scene.mNumMeshes) {
                addMesh(node.mMeshes[i], transform, node.mName.C_Str());
            }
        }
        for (unsigned c = 0; c < node.mNumChildren; ++c) {
            walk(*node.mChildren[c], transform * node.mChildren[c]->mTransformation);
        }
    }
};

}  // namespace

SceneTriangles collectSceneTriangles(const aiScene& scene)
{
    Collector c{scene, {}, {}, {}, {}, {}, std::vector<bool>(scene.mNumMeshes, false), {}};
    std::size_t nVertices = 0;
    std::size_t nFaces = 0;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        nVertices += scene.mMeshes[m]->mNumVertices;
        nFaces += scene.mMeshes[m]->mNumFaces;
    }
    c.points.reserve(nVertices);
    c.triangles.reserve(nFaces);
    c.regions.reserve(nFaces);
    if (scene.mRootNode != nullptr) {
        // Assimp's 3DS reader turns the file's z-up frame to y-up in a root node of its own;
        // leaving that out keeps the coordinates as the file stores them, which is what
        // GeometryImportOptions::axes describes. (Collada's turn is switched off by an
        // importer property in GeometryImport.)
        const aiNode& root = *scene.mRootNode;
        const bool syntheticRoot = std::string(root.mName.C_Str()) == "<3DSDummyRoot>";
        c.walk(root, syntheticRoot ? aiMatrix4x4() : root.mTransformation);
    }
    // Meshes no node refers to still belong to the file's geometry.
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        if (!c.meshSeen[m]) {
            c.addMesh(m, aiMatrix4x4(), "");
        }
    }
    c.out.surface = TriSurface(std::move(c.points), std::move(c.triangles), std::move(c.regions),
                               std::move(c.names));
    return std::move(c.out);
}

}  // namespace keelson
