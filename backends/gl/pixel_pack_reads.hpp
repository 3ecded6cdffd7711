// Read-backs started now and taken later. With pixel buffer objects (GL 2.1 /
// ARB_pixel_buffer_object) glReadPixels only queues a copy into a buffer the GPU fills while the
// CPU goes on, and the texture may be drawn into again at once; the buffer is mapped when the
// bytes are needed. Without them glReadPixels copies at once into memory kept until taken.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include <synvis/status.hpp>

#include "backends/gl/gl_functions.hpp"

namespace synvis::gl {

class PixelPackReads {
public:
    // Reads (x, y, w, h) of the bound read framebuffer; `bytes` is what the read writes
    // (PACK_ALIGNMENT 1). Returns the id (1-based) for take().
    Result<std::uint32_t> begin(const Functions& gl, bool use_pbo, const char* device, int x, int y, int w, int h,
                                GLenum format, GLenum type, std::size_t bytes);
    // Waits for read `id`, hands its bytes to `use` and frees the id.
    Status take(const Functions& gl, const char* device, std::uint32_t id,
                const std::function<void(const std::uint8_t*, std::size_t)>& use);
    void release(const Functions& gl);

private:
    struct Slot {
        GLuint buffer = 0;          // the PBO, or 0 where the bytes are kept in `kept`
        std::size_t capacity = 0;   // of the PBO
        std::size_t bytes = 0;      // of the read in flight
        std::vector<std::uint8_t> kept;
        bool in_pbo = false;
        bool busy = false;
    };
    std::vector<Slot> slots_;
};

}  // namespace synvis::gl
