#include "backends/gl/pixel_pack_reads.hpp"

#include <string>

namespace synvis::gl {

Result<std::uint32_t> PixelPackReads::begin(const Functions& gl, bool use_pbo, const char* device, int x, int y,
                                            int w, int h, GLenum format, GLenum type, std::size_t bytes) {
    std::size_t index = 0;
    while (index < slots_.size() && slots_[index].busy) ++index;
    if (index == slots_.size()) slots_.emplace_back();
    Slot& slot = slots_[index];
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    if (use_pbo && gl.MapBufferRange) {
        if (!slot.buffer) gl.GenBuffers(1, &slot.buffer);
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, slot.buffer);
        if (slot.capacity < bytes) {  // buffers only grow: nothing is allocated once sizes settle
            gl.BufferData(GL_PIXEL_PACK_BUFFER, GLsizeiptr(bytes), nullptr, GL_STREAM_READ);
            slot.capacity = bytes;
        }
        gl.ReadPixels(x, y, w, h, format, type, nullptr);  // offset 0 into the PBO
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    } else {
        slot.kept.resize(bytes);
        gl.ReadPixels(x, y, w, h, format, type, slot.kept.data());
    }
    slot.bytes = bytes;
    slot.in_pbo = use_pbo && gl.MapBufferRange;
    slot.busy = true;
    SYNVIS_TRY(errorStatus(gl, (std::string(device) + (use_pbo ? ": glReadPixels into a PBO" : ": glReadPixels")).c_str()));
    return std::uint32_t(index + 1);
}

Status PixelPackReads::take(const Functions& gl, const char* device, std::uint32_t id,
                            const std::function<void(const std::uint8_t*, std::size_t)>& use) {
    if (id == 0 || id > slots_.size() || !slots_[id - 1].busy)
        return internalError(std::string(device) + ": a read-back was taken that was not begun or was taken already");
    Slot& slot = slots_[id - 1];
    slot.busy = false;
    if (!slot.in_pbo) {
        use(slot.kept.data(), slot.bytes);
        return {};
    }
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, slot.buffer);
    const void* mapped = slot.bytes ? gl.MapBufferRange(GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(slot.bytes), GL_MAP_READ_BIT)
                                    : nullptr;
    if (slot.bytes && !mapped) {
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        return glFailure(std::string(device) + ": glMapBufferRange of a read-back PBO failed (" + drainErrors(gl) + ")");
    }
    use(static_cast<const std::uint8_t*>(mapped), slot.bytes);
    if (mapped) gl.UnmapBuffer(GL_PIXEL_PACK_BUFFER);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    return errorStatus(gl, (std::string(device) + ": mapping a read-back PBO").c_str());
}

void PixelPackReads::release(const Functions& gl) {
    for (Slot& slot : slots_)
        if (slot.buffer) gl.DeleteBuffers(1, &slot.buffer);
    slots_.clear();
}

}  // namespace synvis::gl
