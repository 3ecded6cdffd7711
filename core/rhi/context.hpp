// A GL context obtained from some provider (EGL, OSMesa, GLFW, ...). No GL types here:
// entry points are handed out as void* and cast by the back ends.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <synvis/log.hpp>
#include <synvis/status.hpp>

namespace synvis {

class Context;

struct ContextOptions {
    int width = 512;   // initial drawable size, for providers that have a drawable
    int height = 512;
    bool core_profile = false;  // false: compatibility profile (fixed function stays usable)
    LogCallback log;  // Debug: each provider auto tries, and what it said
    // For `auto`: a context for which this returns a reason is closed and the next provider tried
    // (e.g. no back end can run on it). Empty: any context that works is taken.
    std::function<std::string(Context&)> reject_for_auto;
};

class Context {
public:
    virtual ~Context() = default;
    virtual const char* provider() const = 0;           // "egl", "osmesa", ...
    virtual std::string description() const = 0;       // "EGL 1.5 (Mesa Project), surfaceless"
    virtual void* getProcAddress(const char* name) const = 0;  // any GL entry point, core 1.0 included
    virtual Status makeCurrent() = 0;

    // A default framebuffer (pbuffer, OSMesa buffer, window) that passes can draw into without FBOs.
    virtual bool hasDefaultFramebuffer() const = 0;
    virtual Status resizeDefaultFramebuffer(int width, int height) = 0;

    // Whether the drawable can be bound as a texture image (EGL_BIND_TO_TEXTURE_RGBA with
    // eglBindTexImage, the EGL form of WGL_ARB_render_texture), which would make copies needless.
    virtual bool drawableBindsToTexture() const { return false; }
};

// One row per provider: docs/design.md's creator table.
struct ContextProviderInfo {
    const char* name;
    const char* summary;
};
const std::vector<ContextProviderInfo>& contextProviders();

// `name` is a provider name or "auto". `auto` tries an EGL device that is real hardware, then
// egl, osmesa, glfw; when all fail the error has one line per provider saying what it said.
Result<std::unique_ptr<Context>> createContext(const std::string& name, const ContextOptions& options);

}  // namespace synvis
