// Draws the frame out of textured rectangles: the main view, the tiles, and the overlay. One tiny
// shader program in GLSL 3.30 (core) or 1.20 (a 2.1 context); nearest sampling everywhere, so an ID
// colour in a tile is exactly the colour the pass wrote.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "gl_api.hpp"
#include "strip_layout.hpp"

namespace synvis_demo {

class Texture {
public:
    Texture() = default;
    ~Texture();
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;
    // RGBA8, width * height * 4 bytes, first row the bottom one (GL's order).
    void upload(int width, int height, const std::uint8_t* rgba);
    GLuint id() const { return id_; }
    bool empty() const { return id_ == 0 || width_ == 0; }

private:
    GLuint id_ = 0;
    int width_ = 0, height_ = 0;
};

class QuadRenderer {
public:
    QuadRenderer() = default;
    ~QuadRenderer();
    QuadRenderer(const QuadRenderer&) = delete;
    QuadRenderer& operator=(const QuadRenderer&) = delete;

    std::string init(bool core_profile);  // empty on success
    void beginFrame(int window_width, int window_height, std::array<float, 3> clear);
    // The texture stretched over `rect` (window coordinates); flip_rows for top-down pictures.
    void drawTexture(const Texture& texture, Rect rect, bool flip_rows = false, bool blend = false);
    void drawSolid(Rect rect, std::array<float, 4> color);

private:
    void draw(GLuint texture, Rect rect, bool flip_rows, std::array<float, 4> tint);
    GLuint program_ = 0, vao_ = 0, vbo_ = 0;
    GLint tint_location_ = -1;
    Texture white_;
    int window_width_ = 1, window_height_ = 1;
};

}  // namespace synvis_demo
