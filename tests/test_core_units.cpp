// Pure-CPU checks of the small core pieces the GL paths rely on: count encodings, reductions'
// names, the capability mask, per-pixel classes and screen rectangles. Expected values are worked
// out by hand in each case.
#include <doctest/doctest.h>

#include <cstring>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/query/pixel_compare.hpp"
#include "core/rhi/caps.hpp"
#include "core/counting/count_encoding.hpp"
#include "core/scene/mesh_primitives.hpp"
#include <synvis/observer.hpp>
#include <synvis/reduction.hpp>
#include "core/query/screen_rect.hpp"

using namespace synvis;

TEST_SUITE_BEGIN("core");

TEST_CASE("reductions parse and print") {
    CHECK(parseReduction("auto")->kind == Reduction::Kind::Auto);
    CHECK(parseReduction("cpu")->kind == Reduction::Kind::Cpu);
    CHECK(parseReduction("pingpong")->name() == "pingpong:1");
    CHECK(parseReduction("pingpong:64")->stop_size == 64);
    CHECK(parseReduction("copy-reduce:16")->name() == "copy-reduce:16");
    CHECK(parseReduction("copy-reduce")->kind == Reduction::Kind::CopyReduce);
    CHECK(parseReduction("occlusion")->name() == "occlusion");
    for (const char* bad : {"", "ping", "pingpong:", "pingpong:0", "pingpong:-3", "pingpong:2x", "copy-reduce:1e3",
                            "pingpong:9999999", "cpu:4"})
        CHECK_MESSAGE(!parseReduction(bad), bad);
}

TEST_CASE("RGBA8 digits decode as base-256 numbers, lowest digit in red") {
    // 0x01020304 = 16909060, then 255 + 256 * 1 = 511: summed in 64 bits.
    const std::vector<std::uint8_t> texels = {4, 3, 2, 1, 255, 1, 0, 0};
    CHECK(sumCountTexels(CountEncoding::Rgba8Digits, texels).channel[0] == 16909060u + 511u);
    // The largest 32-bit count, twice: past 2^32 only because the CPU adds in 64 bits.
    const std::vector<std::uint8_t> max2 = {255, 255, 255, 255, 255, 255, 255, 255};
    CHECK(sumCountTexels(CountEncoding::Rgba8Digits, max2).channel[0] == 2ull * 4294967295ull);
}

TEST_CASE("uint32 and float32 texels add per channel") {
    std::vector<std::uint8_t> bytes(32);
    const std::uint32_t u[8] = {1, 2, 3, 4, 4000000000u, 5, 6, 7};
    std::memcpy(bytes.data(), u, 32);
    const ChannelSums s = sumCountTexels(CountEncoding::Uint32, bytes);
    CHECK(s.channel[0] == 4000000001ull);
    CHECK(s.channel[3] == 11u);
    const float f[8] = {16777216.0f, 1, 0, 0, 16777216.0f, 2, 0, 255};
    std::memcpy(bytes.data(), f, 32);
    const ChannelSums g = sumCountTexels(CountEncoding::Float32, bytes);
    CHECK(g.channel[0] == 33554432ull);  // 2^25: each texel exact, the sum in 64 bits
    CHECK(g.channel[1] == 3u);
    CHECK(g.channel[3] == 255u);
}

TEST_CASE("the count encoding follows the capabilities") {
    Caps caps;
    CHECK(chooseCountEncoding(caps) == CountEncoding::Rgba8Digits);
    caps.texture_float = true;
    CHECK(chooseCountEncoding(caps) == CountEncoding::Float32);
    caps.texture_integer = true;
    CHECK(chooseCountEncoding(caps) == CountEncoding::Float32);  // uint outputs need GLSL 3.30
    caps.glsl_330 = true;
    CHECK(chooseCountEncoding(caps) == CountEncoding::Uint32);
    CHECK(maxReductionSteps(CountEncoding::Float32) == 12);  // 4^12 = 2^24 pixels per texel
}

TEST_CASE("the capability mask removes what it names, and what depends on it") {
    Caps caps;
    caps.shaders = caps.glsl_330 = caps.framebuffer_object = caps.texture_float = true;
    caps.glsl_major = 4;
    CHECK(applyCapabilityMask(caps, " framebuffer_object , GL_ARB_texture_float").empty());
    CHECK_FALSE(caps.framebuffer_object);
    CHECK_FALSE(caps.texture_float);
    CHECK(caps.shaders);
    CHECK(applyCapabilityMask(caps, "shaders").empty());
    CHECK_FALSE(caps.glsl_330);
    CHECK(caps.glsl_major == 0);
    CHECK(caps.disabled == std::vector<std::string>{"framebuffer_object", "texture_float", "shaders"});
    const std::string bad = applyCapabilityMask(caps, "warp_drive");
    CHECK(bad.find("warp_drive") != std::string::npos);
    CHECK(bad.find("framebuffer_object") != std::string::npos);  // lists the known names
}

TEST_CASE("colours match within 2 levels per channel; differences are RGB distance over sqrt(3)") {
    const std::uint8_t a[4] = {100, 100, 100, 255}, b[4] = {102, 98, 100, 0}, c[4] = {103, 100, 100, 255};
    CHECK(colorsMatch(a, b));
    CHECK_FALSE(colorsMatch(a, c));
    const std::uint8_t red[4] = {255, 0, 0, 255}, black[4] = {0, 0, 0, 255};
    CHECK(colorDifference(red, black) == 147);  // 255 / sqrt(3) = 147.22
    CHECK(colorDifference(a, a) == 0);
}

TEST_CASE("hazy classes: depth first, then colour") {
    const std::uint8_t green[4] = {40, 120, 30, 255}, fogged[4] = {90, 140, 120, 255};
    PixelInputs in;
    in.target_only_id = targetId(0);
    in.target_rgba = green;
    in.target_depth = 1000;
    in.scene_rgba = green;
    in.scene_depth = 1002;  // within kDepthToleranceUnits
    PixelClass c = classifyPixel(Algorithm::Hazy, targetId(0), in);
    CHECK((c.covered && c.visible && !c.hazy));
    in.scene_rgba = fogged;
    c = classifyPixel(Algorithm::Hazy, targetId(0), in);
    CHECK((c.covered && !c.visible && c.hazy));
    CHECK(c.color_difference == colorDifference(fogged, green));
    in.scene_depth = 1003;  // something else is nearer
    c = classifyPixel(Algorithm::Hazy, targetId(0), in);
    CHECK((c.covered && !c.visible && !c.hazy));
    in.target_only_id = targetId(1);  // another target's pixel
    CHECK_FALSE(classifyPixel(Algorithm::Hazy, targetId(0), in).covered);
}

TEST_CASE("screen rectangles: in view, off-screen, behind the eye") {
    Observer o;  // eye (0, 0, -100) looking at the origin, 60 degrees, 512 x 512
    const MeshData box = makeBox({10, 10, 10});
    // A 10-unit box at distance 100: half-height of the view is 100 tan 30 = 57.735 units, so the box
    // front face (distance 95) spans 5 / (95 tan 30) * 256 = 23.3 px each side of the centre.
    const rhi::Rect r = screenRect(box, modelViewProjection(o, glm::mat4(1.0f)), 512, 512);
    CHECK(r.x <= 256 - 23);
    CHECK(r.x + r.width >= 256 + 23);
    CHECK(r.width < 60);
    const glm::mat4 far_right = glm::translate(glm::mat4(1.0f), glm::vec3(-500, 0, 0));
    CHECK(screenRect(box, modelViewProjection(o, far_right), 512, 512).empty());
    const glm::mat4 behind = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -200));
    CHECK(screenRect(box, modelViewProjection(o, behind), 512, 512).empty());
}

TEST_SUITE_END();
