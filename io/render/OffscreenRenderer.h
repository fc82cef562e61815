#pragma once
// An OpenGL context with no display: OSMesa (Mesa's llvmpipe) renders VTK into a buffer in
// memory, the way DESIGN.md ("Headless rendering with OSMesa on Debian's VTK 9.1")
// describes. It works with DISPLAY unset and no X server.
//
// Only an executable linked through keelson_link_osmesa() (cmake/KeelsonOsmesa.cmake) may
// create one: that executable supplies the GLX stand-ins GLEW needs and links libOSMesa
// first. Construction throws std::runtime_error, with the reason, when no context can be
// made; it never waits for a display.
//
// Example:
//   keelson::render::OffscreenRenderer offscreen(1600, 1000);
//   vtkRenderer* renderer = offscreen.addRenderer();
//   ... add actors ...
//   offscreen.writePng("figure.png");

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

class vtkRenderWindow;
class vtkRenderer;

namespace keelson::render {

struct OffscreenContextOptions {
    // The OpenGL core profile version asked of OSMesa. VTK 9.1 needs 3.2; Mesa answers
    // with the newest it has (4.5 with llvmpipe).
    int glMajorVersion = 3;
    int glMinorVersion = 2;
};

class OffscreenRenderer {
public:
    OffscreenRenderer(int width, int height, OffscreenContextOptions options = {});
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    int width() const;
    int height() const;
    // Reallocates the colour buffer; the renderers and their actors are kept.
    void resize(int width, int height);

    // The vtkGenericOpenGLRenderWindow that draws into the OSMesa buffer.
    vtkRenderWindow* window();
    // Adds a renderer covering the whole window (layer 0) and returns it.
    vtkRenderer* addRenderer();
    // Removes every renderer, so the next figure starts from an empty window.
    void removeRenderers();

    void render();
    // The rendered image as 8-bit RGB, top row first (width * height * 3 bytes).
    std::vector<unsigned char> readRgb();
    // Renders and writes a PNG; creates the parent folder. Throws on an I/O failure.
    void writePng(const std::filesystem::path& file);

    // GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits),
    // 4.5 (Core Profile) Mesa 22.3.6", for logs.
    std::string describeContext() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace keelson::render
