#include "io/render/OffscreenRenderer.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

// GL/osmesa.h uses GLAPI, which GL/gl.h defines; if GLEW's header came first it has not
// (DESIGN.md).
#ifndef GLAPI
#define GLAPI extern
#endif
#include <GL/osmesa.h>

namespace keelson::render {

namespace {

// Collects the text of VTK errors raised by an object, so a failed OpenGL initialisation
// becomes an exception with VTK's own reason instead of a message on stderr.
void collectVtkError(vtkObject* /*caller*/, unsigned long /*event*/, void* clientData,
                     void* callData)
{
    auto* errors = static_cast<std::string*>(clientData);
    if (callData != nullptr) {
        if (!errors->empty()) errors->append("; ");
        errors->append(static_cast<const char*>(callData));
    }
}

void checkSize(int width, int height)
{
    // 16384 is Mesa's OSMESA_MAX_WIDTH/HEIGHT.
    if (width < 1 || height < 1 || width > 16384 || height > 16384) {
        throw std::invalid_argument("off-screen rendering: image size " + std::to_string(width) +
                                    "x" + std::to_string(height) +
                                    " is outside 1x1 ... 16384x16384");
    }
}

// Copies the window's colour buffer (rendered already) into an RGB image, bottom row first.
vtkSmartPointer<vtkImageData> grabImage(vtkRenderWindow* window)
{
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    return image;
}

// The link-time arrangement DESIGN.md describes, checked before VTK touches OpenGL: without
// it GLEW fails, VTK goes on to call null function pointers and the process crashes.
void checkLinkage()
{
    using DisplayFunction = void* (*)();
    auto display = reinterpret_cast<DisplayFunction>(dlsym(RTLD_DEFAULT, "glXGetCurrentDisplay"));
    if (display == nullptr || display() == nullptr) {
        throw std::runtime_error(
            "off-screen rendering: this executable lacks the GLX stand-ins GLEW needs "
            "(app/figures/GlxStandIns.cpp); link it with keelson_link_osmesa() "
            "(cmake/KeelsonOsmesa.cmake)");
    }
    // The library glGetString binds to must be the one OSMesaCreateContextAttribs is in.
    Dl_info gl{}, osmesa{};
    void* getString = dlsym(RTLD_DEFAULT, "glGetString");
    if (getString == nullptr || dladdr(getString, &gl) == 0 ||
        dladdr(reinterpret_cast<void*>(&OSMesaCreateContextAttribs), &osmesa) == 0 ||
        gl.dli_fbase != osmesa.dli_fbase) {
        throw std::runtime_error(
            "off-screen rendering: OpenGL functions bind to another library than libOSMesa; "
            "libOSMesa must be the executable's first library, as keelson_link_osmesa() "
            "(cmake/KeelsonOsmesa.cmake) links it");
    }
}

}  // namespace

struct OffscreenRenderer::Impl {
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer;  // RGBA, what OSMesa draws into
    int width = 0;
    int height = 0;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
    std::string errors;
    vtkNew<vtkCallbackCommand> errorObserver;

    void makeCurrent()
    {
        if (OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height) ==
            GL_FALSE) {
            throw std::runtime_error("off-screen rendering: OSMesaMakeCurrent failed for a " +
                                     std::to_string(width) + "x" + std::to_string(height) +
                                     " RGBA buffer");
        }
    }

    void throwIfVtkFailed(const std::string& during)
    {
        if (!errors.empty()) {
            std::string message = "off-screen rendering: VTK failed " + during + ": " + errors;
            errors.clear();
            throw std::runtime_error(message);
        }
    }
};

OffscreenRenderer::OffscreenRenderer(int width, int height, OffscreenContextOptions options)
    : impl_(std::make_unique<Impl>())
{
    checkSize(width, height);
    checkLinkage();
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              options.glMajorVersion,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              options.glMinorVersion,
                              0};
    impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (impl_->context == nullptr) {
        throw std::runtime_error(
            "off-screen rendering: OSMesa could not create an OpenGL " +
            std::to_string(options.glMajorVersion) + "." + std::to_string(options.glMinorVersion) +
            " core-profile context (is libOSMesa from Debian's libosmesa6 installed and "
            "linked first? see cmake/KeelsonOsmesa.cmake)");
    }
    impl_->width = width;
    impl_->height = height;
    impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
    try {
        impl_->makeCurrent();
        impl_->errorObserver->SetCallback(collectVtkError);
        impl_->errorObserver->SetClientData(&impl_->errors);
        impl_->window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
        impl_->window->AddObserver(vtkCommand::ErrorEvent, impl_->errorObserver);
        impl_->window->SetSize(width, height);
        impl_->window->SetOffScreenRendering(1);
        // VTK's default 8x multisampling is done in software by llvmpipe and made a
        // 1600x1000 figure three times slower; figures are drawn without it.
        impl_->window->SetMultiSamples(0);
        impl_->window->SetReadyForRendering(true);
        impl_->window->SetIsCurrent(true);
        impl_->window->SetOwnContext(false);
        // Start() would try to create a window of its own and crashes (DESIGN.md).
        impl_->window->InitializeFromCurrentContext();
        impl_->throwIfVtkFailed(
            "to initialise OpenGL in the OSMesa context (GLEW needs the "
            "GLX stand-ins of app/batch/GlxStandIns.cpp in this "
            "executable)");
    } catch (...) {
        impl_->window = nullptr;
        OSMesaDestroyContext(impl_->context);
        throw;
    }
}

OffscreenRenderer::~OffscreenRenderer()
{
    if (impl_->window) {
        impl_->makeCurrent();
        impl_->window->RemoveAllObservers();
        impl_->window->GetRenderers()->RemoveAllItems();
        impl_->window->Finalize();
        impl_->window = nullptr;
    }
    OSMesaDestroyContext(impl_->context);
}

int OffscreenRenderer::width() const
{
    return impl_->width;
}
int OffscreenRenderer::height() const
{
    return impl_->height;
}

void OffscreenRenderer::resize(int width, int height)
{
    checkSize(width, height);
    if (width == impl_->width && height == impl_->height) return;
    impl_->width = width;
    impl_->height = height;
    impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
    impl_->makeCurrent();
    impl_->window->SetSize(width, height);
}

vtkRenderWindow* OffscreenRenderer::window()
{
    return impl_->window;
}

vtkRenderer* OffscreenRenderer::addRenderer()
{
    vtkNew<vtkRenderer> renderer;
    impl_->window->AddRenderer(renderer);
    return renderer;  // the window holds the reference
}

void OffscreenRenderer::removeRenderers()
{
    vtkRendererCollection* renderers = impl_->window->GetRenderers();
    renderers->InitTraversal();
    while (vtkRenderer* renderer = renderers->GetNextItem()) {
        renderer->ReleaseGraphicsResources(impl_->window);
    }
    renderers->RemoveAllItems();
}

void OffscreenRenderer::render()
{
    impl_->makeCurrent();
    impl_->window->Render();
    impl_->throwIfVtkFailed("to render");
}

std::vector<unsigned char> OffscreenRenderer::readRgb()
{
    render();
    vtkSmartPointer<vtkImageData> image = grabImage(impl_->window);
    auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
    const auto w = static_cast<std::size_t>(impl_->width);
    const auto h = static_cast<std::size_t>(impl_->height);
    if (pixels == nullptr || static_cast<std::size_t>(pixels->GetNumberOfValues()) != w * h * 3) {
        throw std::runtime_error("off-screen rendering: could not read the rendered image");
    }
    // VTK's images start with the bottom row.
    std::vector<unsigned char> rgb(w * h * 3);
    for (std::size_t row = 0; row < h; ++row) {
        const unsigned char* source =
            pixels->GetPointer(static_cast<vtkIdType>((h - 1 - row) * w * 3));
        std::copy(source, source + w * 3, rgb.begin() + static_cast<std::ptrdiff_t>(row * w * 3));
    }
    return rgb;
}

void OffscreenRenderer::writePng(const std::filesystem::path& file)
{
    render();
    vtkSmartPointer<vtkImageData> image = grabImage(impl_->window);
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(file.string().c_str());
    writer->SetInputData(image);
    writer->Write();
    if (writer->GetErrorCode() != 0) {
        throw std::runtime_error("cannot write the figure " + file.string() +
                                 " (is the folder writable and the disk not full?)");
    }
}

std::string OffscreenRenderer::describeContext() const
{
    impl_->makeCurrent();
    using GetString = const unsigned char* (*)(unsigned int);
    auto getString = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
    if (getString == nullptr) return "unknown OpenGL context";
    auto text = [&](unsigned int name) {
        const unsigned char* s = getString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return text(GL_RENDERER) + ", " + text(GL_VERSION);
}

}  // namespace keelson::render
