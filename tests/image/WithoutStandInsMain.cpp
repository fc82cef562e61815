// keelson-render-unlinked-test: an executable linked the wrong way for OSMesa (no GLX
// stand-ins, libOSMesa not first). Creating an off-screen renderer must fail with an
// explanation instead of crashing inside VTK. Exit 0 when it does.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "io/render/OffscreenRenderer.h"

int main()
{
    try {
        keelson::render::OffscreenRenderer renderer(64, 64);
    } catch (const std::runtime_error& e) {
        std::printf("refused as expected: %s\n", e.what());
        return std::string(e.what()).find("keelson_link_osmesa") != std::string::npos ? 0 : 1;
    }
    std::puts("an off-screen renderer was made without the GLX stand-ins");
    return 1;
}
