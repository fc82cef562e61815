// GLX stand-ins for headless rendering through OSMesa (DESIGN.md, "Headless rendering with
// OSMesa on Debian's VTK 9.1").
//
// Debian's VTK is built against GLEW for GLX. GLEW resolves every OpenGL entry point through
// glXGetProcAddressARB and refuses to initialise unless glXGetCurrentDisplay() returns a
// display. An executable that renders through OSMesa defines these four functions and
// exports them (CMake ENABLE_EXPORTS), so the references in libGLEW bind here instead of to
// libGLX: OpenGL functions then come from OSMesa and no X server is ever contacted.
//
// They must live in the executable itself (not in a static library, where the linker would
// drop an object nobody references); cmake/KeelsonOsmesa.cmake adds this file to a target.
#include <cstring>

#include <GL/osmesa.h>

namespace {
// GLEW only compares the display pointer with null; it never dereferences it.
int dummyDisplay = 0;
}  // namespace

extern "C" {

using GlxFunctionPointer = void (*)();

__attribute__((visibility("default"))) void* glXGetCurrentDisplay()
{
    return &dummyDisplay;
}

__attribute__((visibility("default"))) GlxFunctionPointer glXGetProcAddressARB(
    const unsigned char* name)
{
    const char* functionName = reinterpret_cast<const char*>(name);
    if (std::strcmp(functionName, "glXGetCurrentDisplay") == 0) {
        return reinterpret_cast<GlxFunctionPointer>(&glXGetCurrentDisplay);
    }
    return reinterpret_cast<GlxFunctionPointer>(OSMesaGetProcAddress(functionName));
}

// GLX 1.4 is what GLEW's GLX layer asks for; the version only gates GLX extensions, which
// an OSMesa context never uses.
__attribute__((visibility("default"))) int glXQueryVersion(void* /*display*/, int* major,
                                                           int* minor)
{
    if (major != nullptr) *major = 1;
    if (minor != nullptr) *minor = 4;
    return 1;
}

__attribute__((visibility("default"))) const char* glXGetClientString(void* /*display*/,
                                                                      int /*name*/)
{
    return "";
}

}  // extern "C"
