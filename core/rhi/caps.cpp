#include "core/rhi/caps.hpp"

#include <algorithm>
#include <sstream>

namespace synvis {

int Caps::maxTextureTargetWidth() const {
    return max_viewport_width > 0 ? std::min(max_texture_size, max_viewport_width) : max_texture_size;
}

int Caps::maxTextureTargetHeight() const {
    return max_viewport_height > 0 ? std::min(max_texture_size, max_viewport_height) : max_texture_size;
}

int Caps::maxTargetWidth() const {
    const int m = maxTextureTargetWidth();
    return framebuffer_object && max_renderbuffer_size > 0 ? std::min(m, max_renderbuffer_size) : m;
}

int Caps::maxTargetHeight() const {
    const int m = maxTextureTargetHeight();
    return framebuffer_object && max_renderbuffer_size > 0 ? std::min(m, max_renderbuffer_size) : m;
}

std::string Caps::versionLine() const {
    std::ostringstream s;
    s << "GL " << gl_major << "." << gl_minor << (core_profile ? " (core)" : " (compat)");
    if (shaders)
        s << ", GLSL " << glsl_major << "." << (glsl_minor < 10 ? "0" : "") << glsl_minor;
    else
        s << ", no GLSL";
    s << ", " << renderer;
    return s.str();
}

namespace {

struct MaskEntry {
    const char* name;
    void (*remove)(Caps&);
};

// Removing a capability also removes what cannot exist without it.
const MaskEntry kMaskEntries[] = {
    {"shaders", [](Caps& c) { c.shaders = false; c.glsl_330 = false; c.compute_shader = false; c.glsl_major = c.glsl_minor = 0; }},
    {"glsl_330", [](Caps& c) { c.glsl_330 = false; }},
    {"fixed_function", [](Caps& c) { c.fixed_function = false; }},
    {"framebuffer_object", [](Caps& c) { c.framebuffer_object = false; }},
    {"mrt", [](Caps& c) { c.max_draw_buffers = 1; c.max_color_attachments = std::min(c.max_color_attachments, 1); }},
    {"texture_float", [](Caps& c) { c.texture_float = false; }},
    {"texture_integer", [](Caps& c) { c.texture_integer = false; }},
    {"depth_texture", [](Caps& c) { c.depth_texture = false; }},
    {"occlusion_query", [](Caps& c) { c.occlusion_query = false; }},
    {"timer_query", [](Caps& c) { c.timer_query = false; }},
    {"compute_shader", [](Caps& c) { c.compute_shader = false; }},
    {"pixel_buffer_object", [](Caps& c) { c.pixel_buffer_object = false; }},
    {"vertex_array_object", [](Caps& c) { c.vertex_array_object = false; }},
    // Either one gone takes reversed float depth with it: fbo-mrt then declares 24-bit depth.
    {"clip_control", [](Caps& c) { c.clip_control = false; }},
    {"depth_buffer_float", [](Caps& c) { c.depth_buffer_float = false; }},
    // Gone: multisampled cut-out surfaces (alpha_cutoff) are cut per pixel, not per sample.
    {"sample_shading", [](Caps& c) { c.sample_shading = false; }},
    // Gone: fbo-mrt supersamples every --samples count on a regular grid instead.
    {"texture_multisample", [](Caps& c) {
         c.texture_multisample = false;
         c.max_color_texture_samples = c.max_depth_texture_samples = 0;
     }},
};

}  // namespace

const std::vector<std::string>& maskableCapabilityNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const MaskEntry& e : kMaskEntries) n.push_back(e.name);
        return n;
    }();
    return names;
}

std::string applyCapabilityMask(Caps& caps, const std::string& mask) {
    std::stringstream in(mask);
    std::string item;
    while (std::getline(in, item, ',')) {
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (item.empty()) continue;
        if (item.rfind("GL_ARB_", 0) == 0 || item.rfind("GL_EXT_", 0) == 0) item = item.substr(7);
        const auto* entry = std::find_if(std::begin(kMaskEntries), std::end(kMaskEntries),
                                         [&](const MaskEntry& e) { return item == e.name; });
        if (entry == std::end(kMaskEntries)) {
            std::string known;
            for (const MaskEntry& e : kMaskEntries) known += std::string(known.empty() ? "" : ", ") + e.name;
            return "unknown capability '" + item + "' in the disable mask; known: " + known;
        }
        entry->remove(caps);
        if (std::find(caps.disabled.begin(), caps.disabled.end(), item) == caps.disabled.end())
            caps.disabled.push_back(item);
    }
    return {};
}

}  // namespace synvis
