// "osmesa": Mesa's off-screen renderer into a plain RGBA buffer in main memory. It needs no
// display, device or EGL, and has a default framebuffer (the buffer) for passes without FBOs.
#include <GL/osmesa.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/rhi/context.hpp"

namespace synvis::context_detail {

namespace {

// OSMesaGetCurrentContext() cannot be trusted while another Mesa (EGL's or GLX's driver) has set
// the shared libglapi current context: it then returns that library's context cast to an
// OSMesaContext. So this file keeps its own record of what it bound on each thread.
thread_local OSMesaContext t_bound = nullptr;

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

class OsmesaContext final : public Context {
public:
    OsmesaContext(OSMesaContext context, int width, int height)
        : context_(context), width_(width), height_(height), buffer_(bufferBytes(width, height)) {}

    ~OsmesaContext() override {
        if (t_bound == context_) {
            OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
            t_bound = nullptr;
        }
        OSMesaDestroyContext(context_);
    }

    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;

    const char* provider() const override { return "osmesa"; }

    std::string description() const override {
        return "OSMesa, " + sizeText(width_, height_) + " RGBA8 buffer in main memory (depth 24, stencil 8)";
    }

    // Mesa's OSMesaGetProcAddress falls through to libglapi's table, which has every GL entry point
    // (glClear, glGetString, glReadPixels included), not only extensions.
    void* getProcAddress(const char* name) const override {
        return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
    }

    // OSMesaMakeCurrent binds for real each time (no "already current" shortcut in Mesa).
    Status makeCurrent() override {
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
            t_bound = nullptr;
            return unavailable("osmesa: OSMesaMakeCurrent failed for a " + sizeText(width_, height_) +
                               " RGBA buffer (larger than OSMESA_MAX_WIDTH/HEIGHT?)");
        }
        t_bound = context_;
        return {};
    }

    bool hasDefaultFramebuffer() const override { return true; }

    // The viewport is not touched: OSMesa only sets it on the first bind, so callers set their own.
    Status resizeDefaultFramebuffer(int width, int height) override {
        if (width <= 0 || height <= 0 || width > max_size_ || height > max_size_) {
            return badInput("osmesa: cannot resize the buffer to " + sizeText(width, height) +
                            "; each side must be 1.." + std::to_string(max_size_));
        }
        std::vector<std::uint8_t> old_buffer =
            std::exchange(buffer_, std::vector<std::uint8_t>(bufferBytes(width, height)));
        const int old_width = std::exchange(width_, width);
        const int old_height = std::exchange(height_, height);
        if (t_bound != context_) return {};  // the next makeCurrent binds the new buffer
        // Bound: finish drawing into the old buffer (still alive here), then bind the new one.
        using FinishFn = void (*)();
        if (auto finish = reinterpret_cast<FinishFn>(OSMesaGetProcAddress("glFinish"))) finish();
        Status status = makeCurrent();
        if (!status) {
            buffer_ = std::move(old_buffer);
            width_ = old_width;
            height_ = old_height;
            makeCurrent().ok();  // back to the old buffer, which worked
        }
        return status;
    }

    void setMaxSize(int max_size) { max_size_ = max_size; }

private:
    static std::size_t bufferBytes(int width, int height) {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    }

    OSMesaContext context_;
    int width_;
    int height_;
    int max_size_ = std::numeric_limits<int>::max();
    std::vector<std::uint8_t> buffer_;
};

}  // namespace

// Leaves the context OSMesa has bound on this thread, if any, so another provider can bind.
void releaseCurrentOsmesaContext() {
    if (t_bound == nullptr) return;
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    t_bound = nullptr;
}

Result<std::unique_ptr<Context>> createOsmesaContext(const ContextOptions& options) {
    if (options.width <= 0 || options.height <= 0) {
        return badInput("osmesa: buffer size " + sizeText(options.width, options.height) +
                        " is invalid; width and height must be positive");
    }
    // Mesa returns the highest version of the profile that is at least the one asked for: the
    // compatibility profile unversioned gives its highest (4.5 with llvmpipe), core asks for 3.3+.
    std::vector<int> attributes = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                                   OSMESA_STENCIL_BITS, 8,           OSMESA_ACCUM_BITS, 0};
    if (options.core_profile) {
        attributes.insert(attributes.end(),
                          {OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3});
    } else {
        attributes.insert(attributes.end(), {OSMESA_PROFILE, OSMESA_COMPAT_PROFILE});
    }
    attributes.push_back(0);
    OSMesaContext handle = OSMesaCreateContextAttribs(attributes.data(), nullptr);
    if (handle == nullptr) {
        return unavailable(
            std::string("osmesa: OSMesaCreateContextAttribs failed for an RGBA, depth 24, stencil 8 ") +
            (options.core_profile ? "OpenGL 3.3+ core profile" : "compatibility profile") + " context" +
            (options.core_profile ? "; ask for the compatibility profile instead" : ""));
    }
    auto context = std::make_unique<OsmesaContext>(handle, options.width, options.height);
    SYNVIS_TRY(context->makeCurrent());
    // Asked only now: OSMesaGetIntegerv reads "the current context", which must be ours.
    GLint max_width = 0, max_height = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
    if (max_width > 0 && max_height > 0) context->setMaxSize(std::min(max_width, max_height));
    return std::unique_ptr<Context>(std::move(context));
}

}  // namespace synvis::context_detail
