// fbo-mrt's compute dispatches (GL 4.3): programs in the GLSL 4.30 dialect, std430 storage
// buffers, and reading them back once the dispatches that wrote them are done.
#include "backends/fbo_mrt/fbo_mrt_device.hpp"

#include <vector>

#include "backends/gl/gl_program.hpp"
#include "backends/gl/glsl_dialect.hpp"

namespace synvis {

Result<rhi::ProgramId> FboMrtDevice::createComputeProgram(const rhi::ComputeProgramDesc& desc) {
    if (!caps_.compute_shader)
        return unavailable("fbo-mrt: compute program '" + desc.name +
                           "' needs compute shaders (GL 4.3 / ARB_compute_shader); this context has " +
                           caps_.versionLine());
    SYNVIS_TRY(context_.makeCurrent());
    return keepProgram(gl::buildComputeProgram(
        gl_, desc.name, gl::glslPreamble(gl::GlslDialect::Glsl430, gl::ShaderStage::Compute, {}), desc.source));
}

const FboMrtDevice::StorageRecord* FboMrtDevice::storageBuffer(rhi::BufferId id) const {
    return (id > 0 && id < storage_buffers_.size() && storage_buffers_[id].name) ? &storage_buffers_[id] : nullptr;
}

Result<rhi::BufferId> FboMrtDevice::createStorageBuffer(std::size_t bytes) {
    if (!caps_.compute_shader || !gl_.BindBufferBase)
        return unavailable("fbo-mrt: storage buffers need GL 4.3 / ARB_shader_storage_buffer_object");
    const std::vector<std::uint8_t> zeros(bytes, 0);
    StorageRecord record{0, bytes};
    gl_.GenBuffers(1, &record.name);
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, record.name);
    gl_.BufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(bytes), zeros.data(), GL_DYNAMIC_READ);
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    if (std::string e = gl::drainErrors(gl_); !e.empty()) {
        gl_.DeleteBuffers(1, &record.name);
        return glFailure("fbo-mrt: creating a storage buffer of " + std::to_string(bytes) + " bytes failed: " + e);
    }
    storage_buffers_.push_back(record);
    return rhi::BufferId(storage_buffers_.size() - 1);
}

void FboMrtDevice::destroyStorageBuffer(rhi::BufferId id) {
    if (!storageBuffer(id)) return;
    gl_.DeleteBuffers(1, &storage_buffers_[id].name);
    storage_buffers_[id] = {};
}

Status FboMrtDevice::clearStorageBuffer(rhi::BufferId id) {
    const StorageRecord* b = storageBuffer(id);
    if (!b) return internalError("fbo-mrt: clearing a dead storage buffer");
    const std::vector<std::uint8_t> zeros(b->bytes, 0);  // a few bytes per target
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, b->name);
    gl_.BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(b->bytes), zeros.data());
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    return checkErrors("fbo-mrt: clearing a storage buffer");
}

Status FboMrtDevice::dispatchCompute(const rhi::ComputePassDesc& pass) {
    const GLuint program = programName(pass.program);
    if (!program) return internalError("fbo-mrt: compute pass '" + pass.label + "' names no live program");
    gl_.UseProgram(program);
    SYNVIS_TRY(bindPassTextures(program, pass.label, pass.textures));
    for (const rhi::Uniform& u : pass.uniforms) gl::setUniform(gl_, program, u);
    for (const rhi::StorageBinding& b : pass.buffers) {
        const StorageRecord* buffer = storageBuffer(b.buffer);
        if (!buffer) return internalError("fbo-mrt: compute pass '" + pass.label + "' binds a dead storage buffer");
        gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(b.binding), buffer->name);
    }
    gl_.DispatchCompute(GLuint(pass.groups_x), GLuint(pass.groups_y), 1);
    counters_.pixels_touched += pass.pixels;
    ++counters_.passes;
    return checkErrors(pass.label.c_str());
}

Status FboMrtDevice::readStorageBuffer(rhi::BufferId id, std::size_t offset, void* dst, std::size_t bytes) {
    const StorageRecord* b = storageBuffer(id);
    if (!b) return internalError("fbo-mrt: reading a dead storage buffer");
    if (offset + bytes > b->bytes) return internalError("fbo-mrt: storage buffer read past its end");
    // Shader writes to a buffer reach glGetBufferSubData only after this barrier.
    gl_.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, b->name);
    gl_.GetBufferSubData(GL_SHADER_STORAGE_BUFFER, GLintptr(offset), GLsizeiptr(bytes), dst);
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    return checkErrors("fbo-mrt: reading a storage buffer back");
}

}  // namespace synvis
