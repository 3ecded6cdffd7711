// What a host simulation that renders for hours relies on: a session's GL objects stop growing
// after the first frames, every destroyed device leaves no GL object behind, and resident memory
// neither creeps with frames nor with sessions made and destroyed. The GL object counts are the
// device's ledger (rhi::Device::liveGlObjects, counted in gl::Functions' glGen*/glCreate*/glDelete*
// entries); the destroyed devices' counts are what ~gl::DeviceBase recorded (gl_object_ledger.hpp).
#include <doctest/doctest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "backends/gl/gl_functions.hpp"
#include "backends/gl/gl_object_ledger.hpp"
#include "core/query/session_access.hpp"
#include "core/rhi/rhi.hpp"
#include <synvis/algorithm.hpp>
#include <synvis/default_scene.hpp>
#include <synvis/session.hpp>
#include "tests/support/every_combination.hpp"

using namespace synvis;

namespace {

// The issue asks for 1,000 of each. Measured here (llvmpipe, 2 cores, RelWithDebInfo): an evaluation
// of the default scene takes about 3 ms, a create/evaluate/destroy cycle about 46 ms (context and
// shader compilation dominate), per back end alike. 1,000 evaluations fit (about 9 s for three back
// ends); 1,000 cycles take about 140 s, the longest suite, which ctest -j2 runs beside the others.
constexpr int kEvaluations = 1000;
constexpr int kCycles = 1000;
constexpr int kWarmUpFrames = 10;

// Resident memory, from /proc/self/status (kB); -1 where there is none (not Linux).
long long residentKb() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmRSS:", 0) == 0) {
            std::istringstream fields(line.substr(6));
            long long kb = -1;
            fields >> kb;
            return kb;
        }
    return -1;
}

std::string describe(const rhi::GlObjectCounts& c) {
    std::ostringstream s;
    s << "textures " << c.textures << ", framebuffers " << c.framebuffers << ", renderbuffers " << c.renderbuffers
      << ", buffers " << c.buffers << ", vertex arrays " << c.vertex_arrays << ", programs " << c.programs
      << ", shaders " << c.shaders << ", queries " << c.queries;
    return s.str();
}

// The back ends that work here, each on a context it runs on (rtt-copy needs a drawable).
std::vector<std::pair<std::string, std::string>> contextsAndBackends() {
    std::vector<std::pair<std::string, std::string>> list = {{"egl", "fbo-mrt"}, {"egl", "cpu-readback"}};
#if SYNVIS_WITH_OSMESA
    list.emplace_back("osmesa", "rtt-copy");
#else
    MESSAGE("rtt-copy not tested: the library was built without SYNVIS_WITH_OSMESA (EGL has no drawable)");
#endif
    return list;
}

// Runs `check(context, backend)` for each pair, both named in the messages of its assertions.
template <class Check>
void forEachContextAndBackend(const Check& check) {
    for (const auto& pair : contextsAndBackends()) {
        const std::string& context_name = pair.first;
        const std::string& backend_name = pair.second;
        CAPTURE(context_name);
        CAPTURE(backend_name);
        check(context_name, backend_name);
    }
}

Algorithm algorithmForFrame(int frame) {
    const std::vector<Algorithm>& algorithms = allAlgorithms();
    return algorithms[std::size_t(frame) % algorithms.size()];
}

// Fakes for the ledger's own case: names 1..n, and nothing deleted.
void fakeGen(GLsizei n, GLuint* names) {
    for (GLsizei i = 0; i < n; ++i) names[i] = GLuint(i + 1);
}
void fakeDelete(GLsizei, const GLuint*) {}
GLuint fakeCreate() { return 7; }
void fakeDeleteOne(GLuint) {}

}  // namespace

TEST_SUITE("growth") {
    TEST_CASE("the ledger adds generated names and takes off deleted ones, ignoring 0") {
        gl::GlObjectLedger ledger;
        gl::CountedNames<decltype(&fakeGen), &gl::GlObjectLedger::buffers> gen{&fakeGen, &ledger};
        gl::DeletedNames<decltype(&fakeDelete), &gl::GlObjectLedger::buffers> del{&fakeDelete, &ledger};
        gl::CreatedName<decltype(&fakeCreate), &gl::GlObjectLedger::programs> create{&fakeCreate, &ledger};
        gl::DeletedName<decltype(&fakeDeleteOne), &gl::GlObjectLedger::programs> del_one{&fakeDeleteOne, &ledger};
        GLuint names[3] = {};
        gen(3, names);
        CHECK(ledger.buffers == 3);
        names[1] = 0;  // glDelete* ignores 0
        del(3, names);
        CHECK(ledger.buffers == 1);
        CHECK(create() == 7);
        del_one(0);
        CHECK(ledger.programs == 1);
        del_one(7);
        CHECK(ledger.total() == 1);
    }

    TEST_CASE("one session's GL objects and memory stop growing after the first frames") {
        SKIP_WITHOUT_GL();
        const Scene scene = defaultScene();
        const Observer& eye = scene.observers.front();
        forEachContextAndBackend([&](const std::string& context, const std::string& backend) {
            const std::unique_ptr<Session> session = testing::requireSession(context, backend, eye.width, eye.height);
            REQUIRE(session->setScene(scene));
            const rhi::Device& device = SessionAccess::device(*session);
            rhi::GlObjectCounts after_warm_up;
            long long rss_after_warm_up = 0;
            for (int frame = 1; frame <= kEvaluations; ++frame) {
                const auto result = session->evaluate(eye, algorithmForFrame(frame));
                REQUIRE_MESSAGE(result, "frame ", frame, ": ", result.error().message);
                if (frame == kWarmUpFrames) {
                    after_warm_up = device.liveGlObjects();
                    rss_after_warm_up = residentKb();
                }
            }
            const rhi::GlObjectCounts at_end = device.liveGlObjects();
            CHECK(after_warm_up.total() > 0);  // the ledger counts: a scene and its targets are held
            CHECK_MESSAGE(at_end == after_warm_up, "after frame ", kWarmUpFrames, ": ", describe(after_warm_up),
                          "; after frame ", kEvaluations, ": ", describe(at_end));
            // llvmpipe and malloc settle within a few hundred kB after the first frames (rtt-copy on
            // OSMesa measured 1 to 2 MB, frames that read the contrast's pixels back included); 4 MB
            // over 1,000 frames would still be a leak of under 4 kB a frame, which this bound lets
            // pass, but a leaked target (512x512 RGBA8 = 1 MB) or read-back buffer per frame fails it.
            const long long growth_kb = residentKb() - rss_after_warm_up;
            MESSAGE(backend, ": RSS grew ", growth_kb, " kB over frames ", kWarmUpFrames, "-", kEvaluations);
            if (rss_after_warm_up > 0) CHECK(growth_kb < 4096);
        });
    }

    TEST_CASE("devices made and destroyed again and again leave no GL objects and little memory") {
        SKIP_WITHOUT_GL();
        const Scene scene = defaultScene();
        const Observer& eye = scene.observers.front();
        forEachContextAndBackend([&](const std::string& context, const std::string& backend) {
            const gl::DestroyedDeviceTally before = gl::destroyedDeviceTally();
            long long rss_after_first = 0;
            int devices_holding_objects = 0;
            for (int cycle = 1; cycle <= kCycles; ++cycle) {
                {
                    std::unique_ptr<Session> session = testing::requireSession(context, backend, eye.width, eye.height);
                    REQUIRE(session->setScene(scene));
                    const auto result = session->evaluate(eye, algorithmForFrame(cycle));
                    REQUIRE_MESSAGE(result, "cycle ", cycle, ": ", result.error().message);
                    // What destruction must release: a device that counted nothing would pass trivially.
                    devices_holding_objects += SessionAccess::device(*session).liveGlObjects().total() > 0;
                }  // the session, its device (which records its ledger) and its context go here
                if (cycle == 1) rss_after_first = residentKb();
            }
            const gl::DestroyedDeviceTally after = gl::destroyedDeviceTally();
            CHECK(devices_holding_objects == kCycles);
            CHECK(after.destroyed - before.destroyed == kCycles);
            CHECK_MESSAGE(after.with_live_objects == before.with_live_objects,
                          (after.with_live_objects - before.with_live_objects),
                          " destroyed devices still held GL objects; the latest: ", describe(after.last));
            // llvmpipe keeps the machine code it compiled for each destroyed context's shaders (about
            // 8-20 kB a context, executable mappings outside synvis's heap; fbo-mrt compiles the most
            // programs and measured about 28 kB a cycle over 400 cycles, cpu-readback 9 kB, rtt-copy on
            // OSMesa 0), so a cycle may grow by that much while the ledger says no GL object was left.
            // 48 kB a cycle leaves room for it and allocator noise; a leaked device (its 512x512
            // targets alone are over 1 MB) or context fails at once.
            const long long growth_kb = residentKb() - rss_after_first;
            const double per_cycle_kb = double(growth_kb) / double(kCycles - 1);
            MESSAGE(backend, ": RSS grew ", growth_kb, " kB over ", (kCycles - 1), " cycles (", per_cycle_kb,
                    " kB a cycle)");
            if (rss_after_first > 0) CHECK(per_cycle_kb < 48.0);
        });
    }
}
