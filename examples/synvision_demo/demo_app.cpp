#include "demo_app.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <synvis/default_scene.hpp>
#include <synvis/results.hpp>
#include <synvis/scene_file.hpp>

#include "demo_session.hpp"
#include "demo_window.hpp"
#include "observer_controls.hpp"
#include "overlay.hpp"
#include "quad_renderer.hpp"
#include "screenshot.hpp"
#include "strip_layout.hpp"

namespace synvis_demo {

namespace {

const std::vector<std::string> kBackends = {"fbo-mrt", "rtt-copy", "cpu-readback"};
const std::vector<std::string> kReductions = {"auto", "pingpong", "pingpong:16", "copy-reduce", "copy-reduce:16",
                                              "cpu",  "occlusion", "compute",   "mipmap"};

struct AppState {
    std::shared_ptr<const synvis::Scene> scene;
    synvis::Observer observer;
    std::size_t observer_index = 0, target_focus = 0, reduction_index = 0;
    std::vector<std::string> reductions = kReductions;  // and the one asked for, if not among them
    synvis::Algorithm algorithm = synvis::Algorithm::Color;
    std::vector<std::string> notes;  // what the last key did, or why it could not
    int screenshots = 0;
    bool quit = false;
};

void fail(const std::string& message) { std::fprintf(stderr, "synvision-demo: %s\n", message.c_str()); }

std::size_t indexOf(const std::vector<std::string>& list, const std::string& value) {
    const auto found = std::find(list.begin(), list.end(), value);
    return found == list.end() ? 0 : std::size_t(found - list.begin());
}

// Opens on `context`; where that context cannot run the back end (rtt-copy wants a drawable the
// surfaceless EGL context lacks), the library's own choice of context is tried before giving up.
std::string openSession(DemoSession& session, const std::string& context, const std::string& backend,
                        const std::shared_ptr<const synvis::Scene>& scene, synvis::LogCallback log,
                        std::vector<std::string>& notes) {
    std::string error = session.open(context, backend, scene, log);
    if (error.empty() || context == "auto") return error;
    const std::string retry = session.open("auto", backend, scene, log);
    if (!retry.empty()) return error + "; with context auto: " + retry;
    notes.push_back(backend + " does not run on " + context + ": context auto");
    return {};
}

void handleKeys(const WindowInput& input, AppState& state, DemoSession& session, const DemoOptions& options,
                synvis::LogCallback log, bool& want_screenshot) {
    const float step = stepFor(state.observer);
    for (int key : input.keys) {
        switch (key) {
            case GLFW_KEY_A: sidestep(state.observer, -step); break;
            case GLFW_KEY_D: sidestep(state.observer, step); break;
            case GLFW_KEY_W: moveForward(state.observer, step); break;
            case GLFW_KEY_S: moveForward(state.observer, -step); break;
            case GLFW_KEY_1: state.algorithm = synvis::Algorithm::Color; break;
            case GLFW_KEY_2: state.algorithm = synvis::Algorithm::FalseColor; break;
            case GLFW_KEY_3: state.algorithm = synvis::Algorithm::Hazy; break;
            case GLFW_KEY_B: {
                const std::string& next =
                    kBackends[(indexOf(kBackends, session.session().backendName()) + 1) % kBackends.size()];
                DemoSession replacement;
                const std::string error =
                    openSession(replacement, options.context, next, state.scene, log, state.notes);
                if (error.empty())
                    session = std::move(replacement);
                else
                    state.notes.push_back("b: " + next + ": " + error);
                break;
            }
            case GLFW_KEY_R: state.reduction_index = (state.reduction_index + 1) % state.reductions.size(); break;
            case GLFW_KEY_O:
                if (!state.scene->observers.empty()) {
                    state.observer_index = (state.observer_index + 1) % state.scene->observers.size();
                    state.observer = state.scene->observers[state.observer_index];
                }
                break;
            case GLFW_KEY_T: ++state.target_focus; break;
            case GLFW_KEY_P: want_screenshot = true; break;
            case GLFW_KEY_Q:
            case GLFW_KEY_ESCAPE: state.quit = true; break;
            default: break;
        }
    }
    if (input.drag_x != 0 || input.drag_y != 0)
        turn(state.observer, float(input.drag_x) * 0.2f, float(-input.drag_y) * 0.2f);
}

// A character of --keys as the key GLFW would report for it.
int glfwKeyFor(char c) {
    if (c >= 'a' && c <= 'z') return GLFW_KEY_A + (c - 'a');
    if (c >= '0' && c <= '9') return GLFW_KEY_0 + (c - '0');
    return GLFW_KEY_UNKNOWN;
}

std::string focusName(const AppState& state) {
    const std::vector<int> targets = state.scene->targetIndices();
    if (targets.empty()) return {};
    return state.scene->objects[std::size_t(targets[state.target_focus % targets.size()])].name;
}

}  // namespace

int runDemo(const DemoOptions& options) {
    AppState state;
    if (options.scene_file.empty()) {
        state.scene = std::make_shared<const synvis::Scene>(synvis::defaultScene(options.eye_x));
    } else {
        auto loaded = synvis::loadSceneFile(options.scene_file);
        if (!loaded) {
            fail(loaded.error().message);
            return 2;
        }
        state.scene = std::make_shared<const synvis::Scene>(std::move(*loaded));
    }
    const auto algorithm = synvis::parseAlgorithm(options.algorithm);
    const auto reduction = synvis::parseReduction(options.reduction);
    if (!algorithm || !reduction) {
        fail(!algorithm ? "unknown algorithm '" + options.algorithm + "'"
                        : "unknown reduction '" + options.reduction + "'");
        return 2;
    }
    state.algorithm = *algorithm;
    if (std::find(state.reductions.begin(), state.reductions.end(), reduction->name()) == state.reductions.end())
        state.reductions.insert(state.reductions.begin(), reduction->name());
    state.reduction_index = indexOf(state.reductions, reduction->name());
    for (std::size_t i = 0; i < state.scene->observers.size(); ++i)
        if (state.scene->observers[i].name == options.observer) state.observer_index = i;
    if (!options.observer.empty() && state.scene->findObserver(options.observer) == nullptr) {
        fail("the scene has no observer '" + options.observer + "'");
        return 2;
    }
    if (!state.scene->observers.empty()) state.observer = state.scene->observers[state.observer_index];

    DemoWindow window;
    if (const std::string error = window.open(options.width, options.height, options.force_gl21); !error.empty()) {
        fail("no window: " + error);
        return 3;
    }
    QuadRenderer renderer;
    if (const std::string error = renderer.init(window.coreProfile()); !error.empty()) {
        fail(error);
        return 1;
    }
    // A GL 2.1 window says this machine is of the rtt-copy era: the session starts on that back end too.
    const std::string backend = options.backend == "auto" && !window.coreProfile() ? "rtt-copy" : options.backend;
    synvis::LogCallback log;
    if (options.verbose)
        log = [](synvis::LogLevel level, const std::string& message) {
            std::fprintf(stderr, "synvis %s: %s\n", synvis::to_string(level), message.c_str());
        };
    window.releaseCurrent();
    DemoSession session;
    if (const std::string error = openSession(session, options.context, backend, state.scene, log, state.notes);
        !error.empty()) {
        fail("no synvis session: " + error);
        return 3;
    }

    Texture main_texture, overlay_texture;
    std::array<Texture, kSlotCount> tile_textures;
    TextCanvas canvas;
    std::optional<synvis::QueryResult> last_result;
    double frame_ms = 0;
    int exit_code = 0;
    for (int frame_number = 1; !state.quit && !window.shouldClose(); ++frame_number) {
        const auto frame_start = std::chrono::steady_clock::now();
        bool want_screenshot = false;
        window.releaseCurrent();  // 'b' opens a session
        WindowInput input = window.takeInput();
        if (std::size_t(frame_number) <= options.keys.size())
            input.keys.push_back(glfwKeyFor(options.keys[std::size_t(frame_number) - 1]));
        handleKeys(input, state, session, options, log, want_screenshot);
        int width = 0, height = 0;
        window.framebufferSize(width, height);
        const StripLayout layout = layoutFor(width, height);
        // The off-screen passes follow the window, within what the session's context renders.
        state.observer.width = std::min(layout.main_view.width, session.session().maxViewWidth());
        state.observer.height = std::min(layout.main_view.height, session.session().maxViewHeight());
        const synvis::Reduction chosen = *synvis::parseReduction(state.reductions[state.reduction_index]);
        window.releaseCurrent();
        Frame frame = session.evaluate(state.observer, state.algorithm, chosen);

        window.makeCurrent();  // evaluate() made the library's context current
        renderer.beginFrame(width, height, {0.1f, 0.1f, 0.1f});
        const auto scene_image = frame.passes.find("scene");
        if (scene_image != frame.passes.end()) {
            main_texture.upload(scene_image->second.width, scene_image->second.height, scene_image->second.rgba.data());
            renderer.drawTexture(main_texture, layout.main_view);
        } else {
            renderer.drawSolid(layout.main_view, {0.0f, 0.0f, 0.0f, 1.0f});
        }
        const std::array<Tile, kSlotCount> tiles = tilesFor(frame.passes, state.algorithm, focusName(state));
        for (int i = 0; i < kSlotCount; ++i) {
            const Tile& tile = tiles[std::size_t(i)];
            const Rect& rect = layout.tiles[std::size_t(i)];
            if (tile.image.rgba.empty()) {
                renderer.drawSolid(rect, {0.2f, 0.2f, 0.2f, 1.0f});
                continue;
            }
            tile_textures[std::size_t(i)].upload(tile.image.width, tile.image.height, tile.image.rgba.data());
            renderer.drawTexture(tile_textures[std::size_t(i)], rect);
        }

        OverlayFacts facts;
        facts.scene = state.scene->source;
        facts.backend = session.session().backendName();
        facts.context = session.session().contextName();
        facts.algorithm = synvis::algorithmName(state.algorithm);
        facts.reduction = chosen.name();
        facts.observer = &state.observer;
        facts.result = frame.result ? &*frame.result : nullptr;
        facts.frame_ms = frame_ms;
        facts.notes = state.notes;
        if (!frame.error.empty()) facts.notes.push_back("error: " + frame.error);
        if (frame.main_view_extra_pass)
            facts.notes.push_back("main view: an extra colour pass (this query drew no shaded scene)");
        canvas.reset(width, height);
        paintOverlay(canvas, layout, overlayLines(facts), tiles);
        overlay_texture.upload(canvas.width(), canvas.height(), canvas.data());
        renderer.drawTexture(overlay_texture, {0, 0, width, height}, /*flip_rows=*/true, /*blend=*/true);

        const bool last_frame = options.frames > 0 && frame_number >= options.frames;
        std::string shot = last_frame ? options.screenshot : std::string();
        if (want_screenshot) shot = "synvision-demo-" + std::to_string(++state.screenshots) + ".png";
        if (!shot.empty()) {
            const std::string error = saveScreenshot(shot, width, height);
            state.notes.assign(1, error.empty() ? "saved " + shot : error);
            if (!error.empty() && last_frame) {
                fail(error);
                exit_code = 1;
            }
        } else if (!want_screenshot && !state.notes.empty() && frame_number % 120 == 0) {
            state.notes.clear();  // notes fade after a couple of seconds
        }
        window.swapBuffers();
        last_result = frame.result;
        if (last_frame && !frame.result) {
            fail("the last frame's query failed: " + frame.error);
            exit_code = 1;
        }
        frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
        if (last_frame) break;
    }
    if (options.print_counts && last_result) std::printf("%s\n", synvis::toJson(*last_result).c_str());
    // The session goes first, with no window context current (its own must become current to free
    // its objects); the window's textures and renderer then go with the window's context current.
    window.releaseCurrent();
    session = DemoSession();
    window.makeCurrent();
    return exit_code;
}

}  // namespace synvis_demo
