// The context providers as a creator table (bgfx's s_rendererCreator[]): one row per provider;
// `auto` walks the rows marked for it, in order. Every context handed out is wrapped so that
// binding it first releases what another synvis context left bound on the thread (see
// ExclusivelyBoundContext below).
#include <GL/gl.h>  // GLubyte, GL_VERSION: entry points still come from getProcAddress

#include <cstdio>
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "backends/context/egl_common.hpp"
#include "core/rhi/context.hpp"

namespace synvis {

namespace context_detail {

#ifdef SYNVIS_WITH_OSMESA
// osmesa_context.cpp
Result<std::unique_ptr<Context>> createOsmesaContext(const ContextOptions& options);
void releaseCurrentOsmesaContext();
#endif
#ifdef SYNVIS_WITH_GLFW
// glfw_context.cpp
Result<std::unique_ptr<Context>> createGlfwContext(const ContextOptions& options);
void releaseCurrentGlfwContext();
#endif
// legacy/egl_pbuffer_context.cpp (always built: it needs only EGL); released through EGL
Result<std::unique_ptr<Context>> createEglPbufferContext(const ContextOptions& options);
#ifdef SYNVIS_WITH_GLX
// legacy/glx_pbuffer_context.cpp
Result<std::unique_ptr<Context>> createGlxPbufferContext(const ContextOptions& options);
void releaseCurrentGlxPbufferContext();
#endif

// auto's all-failed message: one line per provider, "name: what it said". Multi-line reasons are
// folded into their line so that the line count stays the provider count.
std::string describeAllProvidersFailed(const std::vector<std::pair<std::string, std::string>>& failures) {
    std::string message;
    for (const auto& [name, reason] : failures) {
        std::string line;
        for (char c : reason) {
            if (c == '\n') {
                line += "; ";
            } else {
                line += c;
            }
        }
        const std::string prefix = name + ": ";
        if (line.compare(0, prefix.size(), prefix) != 0) line = prefix + line;
        if (!message.empty()) message += '\n';
        message += line;
    }
    return message;
}

}  // namespace context_detail

namespace {

using CreateFn = Result<std::unique_ptr<Context>> (*)(const ContextOptions& options, bool chosen_by_auto);

// Which window-system binding a provider goes through. Mesa's EGL, GLX and OSMesa all set the one
// current-dispatch of libglapi, but each keeps its own idea of what it made current.
enum class BindingApi { Egl, Osmesa, Glx };

enum class ProviderId { EglDevice, Egl, Osmesa, Glfw, EglPbuffer, Glx, Count };

struct ProviderRow {
    ProviderId id;
    const char* name;
    const char* summary;
    BindingApi api;
    CreateFn create;
    void (*release_current)();  // leaves what this API has current on the thread
    bool tried_by_auto;         // false: only when asked for by name
};

Result<std::unique_ptr<Context>> createEglDevice(const ContextOptions& options, bool chosen_by_auto) {
    // auto leaves Mesa's software device to the "egl" row: same renderer, simpler display.
    return context_detail::createEglDeviceContext(options, /*require_hardware=*/chosen_by_auto);
}

Result<std::unique_ptr<Context>> createEgl(const ContextOptions& options, bool) {
    return context_detail::createEglSurfacelessContext(options);
}

Result<std::unique_ptr<Context>> createOsmesa([[maybe_unused]] const ContextOptions& options, bool) {
#ifdef SYNVIS_WITH_OSMESA
    return context_detail::createOsmesaContext(options);
#else
    return unavailable("osmesa: not built in (configure with -DSYNVIS_WITH_OSMESA=ON)");
#endif
}

Result<std::unique_ptr<Context>> createGlfw([[maybe_unused]] const ContextOptions& options, bool) {
#ifdef SYNVIS_WITH_GLFW
    return context_detail::createGlfwContext(options);
#else
    return unavailable("glfw: not built in (configure with -DSYNVIS_WITH_GLFW=ON)");
#endif
}

void releaseOsmesa() {
#ifdef SYNVIS_WITH_OSMESA
    context_detail::releaseCurrentOsmesaContext();
#endif
}

void releaseGlfw() {
#ifdef SYNVIS_WITH_GLFW
    context_detail::releaseCurrentGlfwContext();
#endif
}

Result<std::unique_ptr<Context>> createEglPbuffer(const ContextOptions& options, bool) {
    return context_detail::createEglPbufferContext(options);
}

Result<std::unique_ptr<Context>> createGlx([[maybe_unused]] const ContextOptions& options, bool) {
#ifdef SYNVIS_WITH_GLX
    return context_detail::createGlxPbufferContext(options);
#else
    return unavailable("glx: not built in (configure with -DSYNVIS_WITH_GLX=ON)");
#endif
}

void releaseGlx() {
#ifdef SYNVIS_WITH_GLX
    context_detail::releaseCurrentGlxPbufferContext();
#endif
}

#ifdef SYNVIS_WITH_OSMESA
#define SYNVIS_OSMESA_SUMMARY "OSMesa: Mesa's off-screen renderer into a buffer in main memory"
#else
#define SYNVIS_OSMESA_SUMMARY \
    "OSMesa off-screen buffer (not built in: configure with -DSYNVIS_WITH_OSMESA=ON)"
#endif
#ifdef SYNVIS_WITH_GLFW
#define SYNVIS_GLFW_SUMMARY "hidden GLFW window (GLX; needs an X server: DISPLAY, or xvfb-run)"
#else
#define SYNVIS_GLFW_SUMMARY "hidden GLFW window (not built in: configure with -DSYNVIS_WITH_GLFW=ON)"
#endif
#ifdef SYNVIS_WITH_GLX
#define SYNVIS_GLX_SUMMARY "GLX 1.3 pbuffer (needs an X server: DISPLAY, or xvfb-run); for rtt-copy"
#else
#define SYNVIS_GLX_SUMMARY "GLX 1.3 pbuffer (not built in: configure with -DSYNVIS_WITH_GLX=ON)"
#endif

// First the rows `auto` tries, in its order; then the rows only asked for by name (pbuffer
// drawables for the rtt-copy back end: auto's contexts already serve every back end, and a GLX
// pbuffer needs an X server). This is also the order `synvis info` and the valid-names list show.
constexpr ProviderRow kProviders[] = {
    {ProviderId::EglDevice, "egl-device",
     "EGL device platform (EGL_EXT_platform_device): headless on a real GPU, surfaceless", BindingApi::Egl,
     createEglDevice, egl::releaseCurrentContext, true},
    {ProviderId::Egl, "egl",
     "EGL surfaceless platform (EGL_MESA_platform_surfaceless): headless, Mesa anywhere", BindingApi::Egl,
     createEgl, egl::releaseCurrentContext, true},
    {ProviderId::Osmesa, "osmesa", SYNVIS_OSMESA_SUMMARY, BindingApi::Osmesa, createOsmesa, releaseOsmesa,
     true},
    {ProviderId::Glfw, "glfw", SYNVIS_GLFW_SUMMARY, BindingApi::Glx, createGlfw, releaseGlfw, true},
    {ProviderId::EglPbuffer, "egl-pbuffer",
     "EGL pbuffer surface (surfaceless platform or default display) as the drawable; for rtt-copy",
     BindingApi::Egl, createEglPbuffer, egl::releaseCurrentContext, false},
    {ProviderId::Glx, "glx", SYNVIS_GLX_SUMMARY, BindingApi::Glx, createGlx, releaseGlx, false},
};

constexpr bool rowsFollowTheEnum() {
    for (std::size_t i = 0; i < std::size(kProviders); ++i) {
        if (static_cast<std::size_t>(kProviders[i].id) != i) return false;
    }
    return std::size(kProviders) == static_cast<std::size_t>(ProviderId::Count);
}
static_assert(rowsFollowTheEnum(), "kProviders must have one row per ProviderId, in enum order");

constexpr bool autoRowsComeFirst() {
    bool named_only_seen = false;
    for (const ProviderRow& row : kProviders) {
        if (row.tried_by_auto && named_only_seen) return false;
        named_only_seen = named_only_seen || !row.tried_by_auto;
    }
    return true;
}
static_assert(autoRowsComeFirst(), "kProviders lists auto's rows first, in auto order, then named-only rows");

// What synvis last bound on this thread. Binding another context releases it first, through its
// own API: two providers must never be bound at once. Otherwise eglMakeCurrent/glXMakeCurrent
// skip a bind they think is already in place (while OSMesa holds libglapi's dispatch), libglvnd
// refuses GLX while EGL is current (BadAccess), and OSMesa's Mesa copy would flush, or bind, EGL's
// context when it saves and restores "the current context".
struct Binding {
    const Context* context = nullptr;
    const ProviderRow* row = nullptr;
};
thread_local Binding t_bound;

void releaseBound() {
    if (t_bound.row != nullptr) t_bound.row->release_current();
    t_bound = {};
}

// A provider's context, bound only through the tracking above.
class ExclusivelyBoundContext final : public Context {
public:
    ExclusivelyBoundContext(const ProviderRow& row, std::unique_ptr<Context> inner, std::string description)
        : row_(row), inner_(std::move(inner)), description_(std::move(description)) {}

    ~ExclusivelyBoundContext() override {
        // Mesa binds a context it destroys for a moment and then restores "the current one"; if
        // that were another provider's, one Mesa copy would bind the other's. Release it first.
        if (t_bound.context != this && t_bound.row != nullptr && t_bound.row->api != row_.api) releaseBound();
        inner_.reset();  // releases itself when it is the bound one
        if (t_bound.context == this) t_bound = {};
    }

    ExclusivelyBoundContext(const ExclusivelyBoundContext&) = delete;
    ExclusivelyBoundContext& operator=(const ExclusivelyBoundContext&) = delete;

    const char* provider() const override { return inner_->provider(); }
    std::string description() const override { return description_; }
    void* getProcAddress(const char* name) const override { return inner_->getProcAddress(name); }

    Status makeCurrent() override {
        if (t_bound.context != this) releaseBound();
        Status status = inner_->makeCurrent();
        t_bound = status.ok() ? Binding{this, &row_} : Binding{};
        return status;
    }

    bool hasDefaultFramebuffer() const override { return inner_->hasDefaultFramebuffer(); }
    Status resizeDefaultFramebuffer(int width, int height) override {
        return inner_->resizeDefaultFramebuffer(width, height);
    }
    bool drawableBindsToTexture() const override { return inner_->drawableBindsToTexture(); }

private:
    const ProviderRow& row_;
    std::unique_ptr<Context> inner_;
    std::string description_;
};

// "OpenGL 4.5 (Compatibility Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)", read through
// the context's own getProcAddress; also the proof that the bound context answers GL calls.
Result<std::string> describeGl(const Context& context, const char* provider) {
    using GetStringFn = const GLubyte*(APIENTRY*)(GLenum);
    auto get_string = reinterpret_cast<GetStringFn>(context.getProcAddress("glGetString"));
    if (get_string == nullptr) {
        return unavailable(std::string(provider) + ": getProcAddress(\"glGetString\") returned null");
    }
    const GLubyte* version = get_string(GL_VERSION);
    const GLubyte* renderer = get_string(GL_RENDERER);
    if (version == nullptr) {
        return unavailable(std::string(provider) +
                           ": the context was made current but glGetString(GL_VERSION) returned null");
    }
    std::string text = "OpenGL " + std::string(reinterpret_cast<const char*>(version));
    if (renderer != nullptr) text += ", " + std::string(reinterpret_cast<const char*>(renderer));
    return text;
}

// `auto_note` is "" for a provider asked for by name.
Result<std::unique_ptr<Context>> createWithRow(const ProviderRow& row, const ContextOptions& options,
                                               bool chosen_by_auto, const std::string& auto_note) {
    releaseBound();  // creating binds the new context (to check it works): nothing else may be bound
    auto created = row.create(options, chosen_by_auto);
    if (!created) return created.error();
    std::unique_ptr<Context> inner = std::move(*created);
    auto gl = describeGl(*inner, row.name);
    if (!gl) return gl.error();  // `inner` goes, releasing itself
    std::string description = inner->description() + "; " + *gl + auto_note;
    auto bound = std::make_unique<ExclusivelyBoundContext>(row, std::move(inner), std::move(description));
    t_bound = {bound.get(), &row};
    return std::unique_ptr<Context>(std::move(bound));
}

std::string validNames() {
    std::string names = "auto";
    for (const ProviderRow& row : kProviders) names += std::string(", ") + row.name;
    return names;
}

Result<std::unique_ptr<Context>> createAuto(const ContextOptions& options) {
    std::vector<std::pair<std::string, std::string>> failures;
    for (const ProviderRow& row : kProviders) {
        if (!row.tried_by_auto) continue;
        std::string note = std::string("; chosen by auto");
        for (std::size_t i = 0; i < failures.size(); ++i) {
            note += (i == 0 ? " after " : " | ") + failures[i].second;
        }
        auto context = createWithRow(row, options, /*chosen_by_auto=*/true, note);
        // A context the caller cannot use (no back end runs on it) is passed over like a failed one.
        std::string rejected;
        if (context && options.reject_for_auto) rejected = options.reject_for_auto(**context);
        if (context && rejected.empty()) {
            if (options.log) options.log(LogLevel::Debug, std::string("context auto: using ") + row.name);
            return context;
        }
        // A rejected context was created: its reason is the rejection, not an error it never had.
        failures.emplace_back(row.name, context ? std::string(row.name) + ": " + rejected : context.error().message);
        if (options.log) options.log(LogLevel::Debug, "context auto: " + failures.back().second);
    }
    return unavailable(context_detail::describeAllProvidersFailed(failures));
}

}  // namespace

const std::vector<ContextProviderInfo>& contextProviders() {
    static const std::vector<ContextProviderInfo> providers = [] {
        std::vector<ContextProviderInfo> rows;
        for (const ProviderRow& row : kProviders) rows.push_back({row.name, row.summary});
        return rows;
    }();
    return providers;
}

Result<std::unique_ptr<Context>> createContext(const std::string& name, const ContextOptions& options) {
    const ProviderRow* chosen = nullptr;
    for (const ProviderRow& row : kProviders) {
        if (name == row.name) chosen = &row;
    }
    if (chosen == nullptr && name != "auto") {
        return badInput("unknown context provider '" + name + "'; valid names: " + validNames());
    }
    if (options.width <= 0 || options.height <= 0) {
        return badInput(name + ": drawable size " + std::to_string(options.width) + "x" +
                        std::to_string(options.height) + " is invalid; width and height must be positive");
    }
    if (chosen == nullptr) return createAuto(options);
    return createWithRow(*chosen, options, /*chosen_by_auto=*/false, "");
}

}  // namespace synvis
