#include "backends/cpu_readback/cpu_readback_device.hpp"

#include <algorithm>
#include <cstring>

#include <synvis/scene.hpp>

#include "backends/gl/pixel_rows.hpp"

namespace synvis {
namespace {

// No shader passes: every pass is read back and compared on the CPU, so `cpu` is the only
// reduction and no class buffer needs an encoding. Its surface is an FBO where there is one.
rhi::DeviceDeclaration cpuReadbackDeclaration(const Caps& caps) {
    rhi::DeviceDeclaration d;
    d.targets = rhi::TargetStorage::CpuMemory;
    d.compares_on_cpu = true;
    d.reductions = {Reduction::Kind::Cpu};
    d.needs_drawable = !caps.framebuffer_object;
    d.mrt = rhi::MrtSupport::Emulated;
    return d;
}

}  // namespace

std::string CpuReadbackDevice::missing(const Caps& c) {
    if (!c.fixed_function)
        return "cpu-readback needs a compatibility context with the fixed-function pipeline; this context has " +
               c.versionLine() +
               (c.core_profile ? " (a core profile)" : " (fixed function removed by the capability mask)");
    if (!c.framebuffer_object && !c.default_framebuffer)
        return "cpu-readback needs framebuffer objects or a context with its own drawable (osmesa, glfw); "
               "this context has neither";
    return {};
}

CpuReadbackDevice::CpuReadbackDevice(Context& context, const Caps& caps)
    : DeviceBase("cpu-readback", context, caps, cpuReadbackDeclaration(caps), gl::MeshStorage::ClientArrays) {}

Status CpuReadbackDevice::init() {
    SYNVIS_TRY(loadFunctions());
    use_fbo_ = caps_.framebuffer_object;
    choices_ = std::string("drawing: fixed function, per-vertex Lambert computed on the CPU; MRT: emulated, one pass "
                           "per attachment; surface: ") +
               (use_fbo_ ? "a framebuffer object" : "the context's own drawable") +
               "; compare and count: on the CPU after glReadPixels" +
               (caps_.pixel_buffer_object ? " into a pixel buffer object"
                                          : " straight into memory (no pixel buffer objects)");
    return checkErrors("cpu-readback: creating the device");
}

CpuReadbackDevice::~CpuReadbackDevice() {
    if (!context_.makeCurrent()) return;
    releaseSurface();
}

void CpuReadbackDevice::releaseSurface() {
    if (framebuffer_) gl_.DeleteFramebuffers(1, &framebuffer_);
    if (color_buffer_) gl_.DeleteRenderbuffers(1, &color_buffer_);
    if (depth_buffer_) gl_.DeleteRenderbuffers(1, &depth_buffer_);
    framebuffer_ = color_buffer_ = depth_buffer_ = 0;
    surface_width_ = surface_height_ = 0;
}

// One drawing surface, grown to the largest target asked for; passes use its lower-left corner.
Status CpuReadbackDevice::bindSurface(int width, int height) {
    if (width > surface_width_ || height > surface_height_) {
        const int w = std::max(width, surface_width_), h = std::max(height, surface_height_);
        if (use_fbo_) {
            releaseSurface();
            gl_.GenFramebuffers(1, &framebuffer_);
            gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
            gl_.GenRenderbuffers(1, &color_buffer_);
            gl_.BindRenderbuffer(GL_RENDERBUFFER, color_buffer_);
            gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
            gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_buffer_);
            gl_.GenRenderbuffers(1, &depth_buffer_);
            gl_.BindRenderbuffer(GL_RENDERBUFFER, depth_buffer_);
            gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
            gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer_);
            if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
                return glFailure("cpu-readback: a " + std::to_string(w) + "x" + std::to_string(h) +
                                 " RGBA8 + depth framebuffer is incomplete on this driver");
        } else {
            SYNVIS_TRY(context_.resizeDefaultFramebuffer(w, h));
        }
        surface_width_ = w;
        surface_height_ = h;
        SYNVIS_TRY(checkErrors("cpu-readback: creating the drawing surface"));
    }
    if (use_fbo_) {
        gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        gl_.DrawBuffer(GL_COLOR_ATTACHMENT0);
        gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    }
    return {};
}

Result<rhi::RenderTargetId> CpuReadbackDevice::createRenderTarget(const rhi::RenderTargetDesc& desc) {
    for (const rhi::AttachmentDesc& a : desc.colors)
        if (a.format != rhi::TextureFormat::RGBA8)
            return unavailable("cpu-readback: only RGBA8 attachments exist here (no integer textures on GL 1.x)");
    return keepRenderTarget(desc, [&](int w, int h, rhi::TextureFormat f) -> Result<rhi::TextureId> {
        return newMemoryTexture(w, h, f);
    });
}

rhi::TextureId CpuReadbackDevice::newMemoryTexture(int width, int height, rhi::TextureFormat format) {
    gl::TextureRecord t;
    t.format = format;  // RGBA8, or Depth24 read back as one uint32 per pixel: 4 bytes either way
    t.width = width;
    t.height = height;
    t.bytes.assign(std::size_t(width) * std::size_t(height) * rhi::bytesPerPixel(format), 0);
    return keepTexture(std::move(t));
}

// glReadPixels of the drawing surface's region into the same region of a texture in memory.
void CpuReadbackDevice::readRegionInto(rhi::TextureId texture_id, const rhi::Rect& region, GLenum format, GLenum type) {
    gl::TextureRecord& t = *texture(texture_id);
    const auto copyRows = [&](const std::uint8_t* block) { gl::copyRectIn(block, region, 4, t.bytes.data(), t.width); };
    counters_.pixels_read_back += region.area();
    const std::size_t bytes = std::size_t(region.area()) * 4;
    if (caps_.pixel_buffer_object) {
        // Through a pixel buffer object, mapped at once: the shadow pass edits these rows right
        // after, so the copy cannot wait for the next pass here. A failure falls back to glReadPixels
        // into memory (GL errors still surface at the pass boundary).
        auto read = pixel_reads_.begin(gl_, true, name(), region.x, region.y, region.width, region.height, format,
                                       type, bytes);
        if (read && pixel_reads_.take(gl_, name(), *read, [&](const std::uint8_t* b, std::size_t) { copyRows(b); }))
            return;
    }
    std::vector<std::uint8_t>& block = read_scratch_;  // kept between passes: no allocation per frame
    block.resize(bytes);
    gl_.ReadPixels(region.x, region.y, region.width, region.height, format, type, block.data());
    copyRows(block.data());
}

void CpuReadbackDevice::drawObjects(const rhi::ScenePassDesc& pass, rhi::AttachmentRole role,
                                    const Lighting& pass_lighting) {
    const bool shaded = role == rhi::AttachmentRole::ShadedColor;
    Lighting lighting = pass_lighting;
    if (!pass.fog) lighting.fog_density = 0.0f;
    gl_.MatrixMode(GL_MODELVIEW);
    gl_.LoadIdentity();
    gl_.MatrixMode(GL_PROJECTION);
    gl_.EnableClientState(GL_VERTEX_ARRAY);
    gl_.ShadeModel(GL_SMOOTH);
    for (const rhi::ObjectDraw& draw : pass.draws) {
        const Object& object = scene_->objects[std::size_t(draw.object)];
        const MeshData& mesh = scene_->meshes[std::size_t(object.mesh)];
        const Material& material = scene_->materials[std::size_t(object.material)];
        // The very matrix the shader back ends use, with an identity model-view: same coverage.
        gl_.LoadMatrixf(&draw.mvp[0][0]);
        gl::applyDrawOverrides(gl_, draw);
        gl_.VertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
        const bool cut_out = material.alpha_cutoff > 0.0f && material.texture >= 0 && !mesh.uvs.empty();
        const bool textured = (shaded || cut_out) && material.texture >= 0 && !mesh.uvs.empty();
        // Translucent: blended in the colour pass only; no depth written, as in the shader back ends.
        const bool translucent = material.alpha < 1.0f;
        if (translucent && shaded) {
            gl_.Enable(GL_BLEND);
            gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        } else {
            gl_.Disable(GL_BLEND);
        }
        gl_.DepthMask(translucent ? GL_FALSE : GL_TRUE);
        if (cut_out) {
            gl_.Enable(GL_ALPHA_TEST);
            gl_.AlphaFunc(GL_GEQUAL, material.alpha_cutoff);
        } else {
            gl_.Disable(GL_ALPHA_TEST);
        }
        if (shaded) {
            const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(draw.eye_model)));
            vertex_colors_.resize(mesh.positions.size() * 4);
            for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
                // From an eye at the origin, as the shader back ends light (ObjectDraw::eye_model).
                const glm::vec3 p = glm::vec3(draw.eye_model * glm::vec4(mesh.positions[v], 1.0f));
                const glm::vec3 c = shadePoint(lighting, material.color, p, normal_matrix * mesh.normals[v], glm::vec3(0.0f));
                std::memcpy(&vertex_colors_[v * 4], &c[0], sizeof(float) * 3);
                vertex_colors_[v * 4 + 3] = material.alpha;
            }
            gl_.EnableClientState(GL_COLOR_ARRAY);
            gl_.ColorPointer(4, GL_FLOAT, 0, vertex_colors_.data());
        } else {
            gl_.DisableClientState(GL_COLOR_ARRAY);
            gl_.Color4ub(GLubyte(draw.id & 0xFF), GLubyte((draw.id >> 8) & 0xFF), GLubyte((draw.id >> 16) & 0xFF), 255);
        }
        if (textured) {
            // ID passes keep the ID colour and take only the texture's alpha (for the cut-off).
            gl_.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, shaded ? GL_MODULATE : GL_COMBINE);
            if (!shaded) {
                gl_.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
                gl_.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
                gl_.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
                gl_.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE);
            }
            gl_.Enable(GL_TEXTURE_2D);
            gl_.BindTexture(GL_TEXTURE_2D, scene_textures_[std::size_t(material.texture)]);
            gl_.EnableClientState(GL_TEXTURE_COORD_ARRAY);
            gl_.TexCoordPointer(2, GL_FLOAT, 0, mesh.uvs.data());
        } else {
            gl_.Disable(GL_TEXTURE_2D);
            gl_.DisableClientState(GL_TEXTURE_COORD_ARRAY);
        }
        const std::vector<std::uint32_t>& indices =
            levels_.empty() ? mesh.indices : levelIndices(mesh, levels_[std::size_t(object.mesh)], draw.level);
        gl_.DrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, indices.data());
        ++counters_.draw_calls;
    }
    gl_.DisableClientState(GL_COLOR_ARRAY);
    gl_.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    gl_.Disable(GL_TEXTURE_2D);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_ALPHA_TEST);
    gl_.DepthMask(GL_TRUE);
}

Status CpuReadbackDevice::drawScene(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass) {
    auto passes = beginAttachmentPasses(id, pass, [&](int w, int h) { return bindSurface(w, h); });
    if (!passes) return passes.error();
    const gl::TargetRecord& rt = *passes->target;
    const rhi::Rect region = passes->region;
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_LIGHTING);
    gl_.Disable(GL_CULL_FACE);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    // MRT emulated: the same draws once per attachment, each read back into CPU memory.
    for (std::size_t i = 0; i < rt.colors.size(); ++i) {
        const rhi::AttachmentRole role = rt.colors[i].role;
        if (role == rhi::AttachmentRole::ShaderOutput) continue;
        // Every attachment pass leaves the same depths; the first one's are kept.
        const bool keep_depth = rt.depth_texture && i == 0;
        // Draws with a scissor of their own (ObjectDraw::scissor) leave theirs set: each attachment
        // pass clears the pass's whole region again.
        gl_.Scissor(region.x, region.y, region.width, region.height);
        if (pass.shadow_map && role == rhi::AttachmentRole::ShadedColor) {
            SYNVIS_TRY(drawShadowedColor(pass, rt.textures[i], region, keep_depth, rt.depth_texture));
        } else {
            clearSurface(role == rhi::AttachmentRole::ShadedColor ? pass.clear_color : glm::vec4(0.0f));
            drawObjects(pass, role, lighting_);
            readRegionInto(rt.textures[i], region, GL_RGBA, GL_UNSIGNED_BYTE);
            if (keep_depth) readRegionInto(rt.depth_texture, region, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT);
        }
        counters_.pixels_touched += region.area();
        ++counters_.passes;
    }
    gl_.Disable(GL_SCISSOR_TEST);
    return checkErrors(pass.label.c_str());
}

void CpuReadbackDevice::clearSurface(const glm::vec4& color) {
    gl_.ClearColor(color.r, color.g, color.b, color.a);
    gl_.ClearDepth(1.0);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

Status CpuReadbackDevice::readTexture(rhi::TextureId id, rhi::Rect rect, void* dst, std::size_t dst_bytes) {
    auto found = textureToRead(id, rect, dst_bytes);
    if (!found) return found.error();
    const gl::TextureRecord& t = **found;
    if (t.bytes.empty()) return internalError("cpu-readback: read-back of a shadow map, which lives on the GPU");
    gl::copyRectOut(t.bytes.data(), t.width, rect, 4, static_cast<std::uint8_t*>(dst));
    return {};
}

}  // namespace synvis
