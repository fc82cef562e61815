#pragma once
// Triangles of an assimp scene as a raw TriSurface (io-internal; no assimp type in the
// interface beyond the forward declaration).

#include <vector>

#include "io/geometry/GeometryImport.h"
#include "solver/geometry/TriSurface.h"

struct aiScene;

namespace keelson {

struct SceneTriangles {
    TriSurface surface;  // file coordinates with node transforms applied, unchecked
    std::vector<ImportedMesh> meshes;
    Label ignoredFaces = 0;  // points and lines
    Label invalidFaces = 0;  // corner index past the mesh's vertices (a corrupt file)
};

// Walks the node graph from the root, accumulating node transforms (except the turn to
// y-up in the root assimp makes up for 3DS files); every mesh instance
// becomes one region named after the mesh (or its node, or "mesh<i>"), made unique.
// Faces with fewer than three corners are counted in ignoredFaces, faces with a corner
// index out of range in invalidFaces; neither is kept.
SceneTriangles collectSceneTriangles(const aiScene& scene);

}  // namespace keelson
