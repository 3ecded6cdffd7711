#include <synvis/version.hpp>

#include "examples/synvis/info_command.hpp"
#include "examples/synvis/cli_report.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "backends/backend_registry.hpp"
#if SYNVIS_WITH_EMBREE
#include "backends/raycast/raycast_device.hpp"
#endif
#include "core/rhi/backend.hpp"
#include "core/rhi/caps.hpp"
#include "core/rhi/context.hpp"
#include "examples/synvis/cli_output.hpp"

namespace synvis::cli {

namespace {

struct BackendVerdict {
    std::string name;
    std::string why_not;  // empty: can run
    std::string depth;    // how its scene passes hold depth here (sceneDepthText)
};

// What one provider gave: a context and its caps, or what it said.
struct ProviderReport {
    std::string name, summary;
    bool works = false;
    std::string description;  // of the context, when one was made
    std::string error;        // when it did not work
    std::optional<Caps> caps;
    std::vector<BackendVerdict> backends;
};

std::vector<std::pair<const char*, bool>> capabilityFlags(const Caps& caps) {
    return {{"shaders", caps.shaders},
            {"glsl_330", caps.glsl_330},
            {"framebuffer_object", caps.framebuffer_object},
            {"texture_float", caps.texture_float},
            {"texture_integer", caps.texture_integer},
            {"depth_texture", caps.depth_texture},
            {"occlusion_query", caps.occlusion_query},
            {"timer_query", caps.timer_query},
            {"compute_shader", caps.compute_shader},
            {"pixel_buffer_object", caps.pixel_buffer_object},
            {"vertex_array_object", caps.vertex_array_object},
            {"clip_control", caps.clip_control},
            {"depth_buffer_float", caps.depth_buffer_float},
            {"texture_multisample", caps.texture_multisample},
            {"sample_shading", caps.sample_shading},
            {"fixed_function", caps.fixed_function},
            {"default_framebuffer", caps.default_framebuffer}};
}

ProviderReport probeProvider(const ContextProviderInfo& provider, const InfoOptions& options) {
    ProviderReport report;
    report.name = provider.name;
    report.summary = provider.summary;
    ContextOptions context_options;
    context_options.log = logToStderr(options.verbose);
    Result<std::unique_ptr<Context>> context = createContext(provider.name, context_options);
    if (!context) {
        report.error = context.error().message;
        return report;
    }
    report.description = (*context)->description();
    Result<Caps> caps = queryCaps(**context, options.disable);
    if (!caps) {
        report.error = caps.error().message;
        return report;
    }
    report.works = true;
    for (const BackendInfo& backend : backends())
        if (!backendNeedsNoContext(backend.name))  // needs no context: listed on its own below
            report.backends.push_back(
                {backend.name, whyBackendCannotRun(backend.name, *caps), sceneDepthText(backend.name, *caps)});
    report.caps = std::move(*caps);
    return report;
}

std::string joinWith(const std::vector<std::string>& names, const char* separator) {
    std::string joined;
    for (const std::string& name : names) joined += (joined.empty() ? "" : separator) + name;
    return joined;
}

// "a, b, c" broken into lines of at most kLineWidth columns, continuation lines under the first item.
constexpr std::size_t kLineWidth = 110;
constexpr std::size_t kValueColumn = 16;  // where the values after "  has:          " start

std::string wrappedList(const std::vector<std::string>& items) {
    if (items.empty()) return "-";
    std::string text, line;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string item = items[i] + (i + 1 < items.size() ? "," : "");
        if (!line.empty() && kValueColumn + line.size() + 1 + item.size() > kLineWidth) {
            text += line + "\n" + std::string(kValueColumn, ' ');
            line.clear();
        }
        line += (line.empty() ? "" : " ") + item;
    }
    return text + line;
}

void printCaps(std::ostream& out, const Caps& caps) {
    out << "  " << caps.versionLine() << "\n";
    out << "  vendor:       " << caps.vendor << "\n";
    out << "  renderer:     " << caps.renderer << "\n";
    out << "  version:      " << caps.version << "\n";
    out << "  limits:       max texture size " << caps.max_texture_size << ", max renderbuffer size "
        << caps.max_renderbuffer_size << ", max viewport " << caps.max_viewport_width << "x"
        << caps.max_viewport_height << ",\n"
        << "                max colour attachments " << caps.max_color_attachments << ", max draw buffers "
        << caps.max_draw_buffers << ",\n"
        << "                max texture samples " << caps.max_color_texture_samples << " colour, "
        << caps.max_depth_texture_samples << " depth\n";
    std::vector<std::string> present, missing;
    for (const auto& [name, has] : capabilityFlags(caps)) (has ? present : missing).push_back(name);
    out << "  has:          " << wrappedList(present) << "\n";
    out << "  lacks:        " << wrappedList(missing) << "\n";
    if (!caps.disabled.empty())
        out << "  disabled:     " << joinWith(caps.disabled, ", ") << " (capability mask)\n";
}

// The back end that draws with no GL context, as `info` lists it: what it casts with, and what
// `auto` does with it on the GL found here.
struct GpuFreeReport {
    std::string name, description, auto_rule;
};

std::optional<GpuFreeReport> gpuFreeReport(const std::vector<ProviderReport>& reports) {
    const std::string name = autoBackendWithoutGpu();
    if (name.empty()) return std::nullopt;
    GpuFreeReport r;
    r.name = name;
#if SYNVIS_WITH_EMBREE
    r.description = raycastDescription();
#endif
    const ProviderReport* first = nullptr;
    for (const ProviderReport& report : reports)
        if (report.works && !first) first = &report;
    const bool on = autoPrefersBackendWithoutGpu();
    if (!first)
        r.auto_rule = "no GL context works here: auto " + std::string(on ? "takes " : "would take ") + name;
    else if (isSoftwareRenderer(*first->caps))
        r.auto_rule = "the GL here is a software rasteriser (" + first->caps->renderer + "): auto " +
                      (on ? "takes " + name : "would take " + name + " with SYNVIS_AUTO_RAYCAST=1");
    else
        r.auto_rule = "the GL here is a hardware GPU (" + first->caps->renderer + "): auto takes a GL back end";
    return r;
}

void printReports(std::ostream& out, const std::vector<ProviderReport>& reports) {
    out << "synvis " << SYNVIS_VERSION_STRING << "\n";
    for (const ProviderReport& report : reports) {
        out << "\ncontext " << report.name << " \u2014 " << report.summary << "\n";
        if (!report.works) {
            out << "  unavailable:  " << report.error << "\n";
            continue;
        }
        out << "  works:        " << report.description << "\n";
        printCaps(out, *report.caps);
        for (const BackendVerdict& backend : report.backends)
            out << "  back end " << backend.name << ": "
                << (backend.why_not.empty() ? "can run (depth: " + backend.depth + ")"
                                            : "cannot run: " + backend.why_not)
                << "\n";
    }
    if (const auto gpu_free = gpuFreeReport(reports)) {
        out << "\nback end " << gpu_free->name << " (no GL context): " << gpu_free->description << "\n";
        out << "  auto:         " << gpu_free->auto_rule << "\n";
    }
    out << "\nback ends:\n";
    for (const BackendInfo& backend : backends())
        out << "  " << backend.name << " \u2014 " << backend.summary << " (needs " << backend.needs << ")\n";
}

nlohmann::ordered_json capsObject(const Caps& caps) {
    nlohmann::ordered_json j;
    j["version_line"] = caps.versionLine();
    j["vendor"] = caps.vendor;
    j["renderer"] = caps.renderer;
    j["version"] = caps.version;
    j["gl_version"] = {caps.gl_major, caps.gl_minor};
    j["glsl_version"] = {caps.glsl_major, caps.glsl_minor};
    j["core_profile"] = caps.core_profile;
    j["limits"] = {{"max_texture_size", caps.max_texture_size},
                   {"max_renderbuffer_size", caps.max_renderbuffer_size},
                   {"max_viewport", {caps.max_viewport_width, caps.max_viewport_height}},
                   {"max_color_attachments", caps.max_color_attachments},
                   {"max_draw_buffers", caps.max_draw_buffers},
                   {"max_texture_samples", {caps.max_color_texture_samples, caps.max_depth_texture_samples}},
                   {"max_target_size", {caps.maxTargetWidth(), caps.maxTargetHeight()}}};
    nlohmann::ordered_json flags = nlohmann::ordered_json::object();
    for (const auto& [name, has] : capabilityFlags(caps)) flags[name] = has;
    j["capabilities"] = flags;
    j["disabled"] = caps.disabled;
    return j;
}

nlohmann::ordered_json reportsObject(const std::vector<ProviderReport>& reports) {
    nlohmann::ordered_json j;
    j["synvis_version"] = SYNVIS_VERSION_STRING;
    j["contexts"] = nlohmann::ordered_json::array();
    for (const ProviderReport& report : reports) {
        nlohmann::ordered_json c;
        c["name"] = report.name;
        c["summary"] = report.summary;
        c["works"] = report.works;
        if (!report.works) {
            c["error"] = report.error;
        } else {
            c["description"] = report.description;
            c["caps"] = capsObject(*report.caps);
            c["backends"] = nlohmann::ordered_json::array();
            for (const BackendVerdict& backend : report.backends)
                c["backends"].push_back({{"name", backend.name},
                                         {"can_run", backend.why_not.empty()},
                                         {"why_not", backend.why_not},
                                         {"depth", backend.depth}});
        }
        j["contexts"].push_back(c);
    }
    if (const auto gpu_free = gpuFreeReport(reports))
        j["without_gl"] = {{"name", gpu_free->name}, {"description", gpu_free->description},
                           {"auto", gpu_free->auto_rule}};
    j["backends"] = nlohmann::ordered_json::array();
    for (const BackendInfo& backend : backends())
        j["backends"].push_back(
            {{"name", backend.name}, {"summary", backend.summary}, {"needs", backend.needs}});
    return j;
}

}  // namespace

int infoCommand(const InfoOptions& options) {
    std::vector<ProviderReport> reports;
    bool any_works = false;
    // One context at a time: each is destroyed before the next provider is tried.
    for (const ContextProviderInfo& provider : contextProviders()) {
        reports.push_back(probeProvider(provider, options));
        any_works = any_works || reports.back().works;
    }
    if (options.json)
        resultOutput() << reportsObject(reports).dump(2) << "\n";
    else
        printReports(resultOutput(), reports);
    if (!any_works) std::cerr << "synvis: no context provider works here\n";
    return any_works ? 0 : 3;
}

}  // namespace synvis::cli
