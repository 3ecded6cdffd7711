#include "backends/cpu_readback/cpu_readback_device.hpp"

#include <algorithm>
#include <cstring>

#include "backends/gl/scene_shader.hpp"
#include <synvis/scene.hpp>

namespace synvis {

std::string cpuReadbackMissing(const Caps& c) {
    if (!c.fixed_function)
        return "cpu-readback needs a compatibility context with the fixed-function pipeline; this context has " +
               c.versionLine() +
               (c.core_profile ? " (a core profile)" : " (fixed function removed by the capability mask)");
    if (!c.framebuffer_object && !c.default_framebuffer)
        return "cpu-readback needs framebuffer objects or a context with its own drawable (osmesa, glfw); "
               "this context has neither";
    return {};
}

Result<std::unique_ptr<rhi::Device>> createCpuReadbackDevice(Context& context, const Caps& caps) {
    if (std::string why = cpuReadbackMissing(caps); !why.empty()) return unavailable(why);
    auto device = std::make_unique<CpuReadbackDevice>(context, caps);
    SYNVIS_TRY(device->init());
    return std::unique_ptr<rhi::Device>(std::move(device));
}

CpuReadbackDevice::CpuReadbackDevice(Context& context, const Caps& caps) : context_(context), caps_(caps) {
    // What this device offers the algorithms: no shader passes, so they compare on the CPU.
    caps_.shaders = false;
    caps_.glsl_330 = false;
    caps_.compute_shader = false;
    caps_.texture_integer = false;
    caps_.max_draw_buffers = 1;
}

Status CpuReadbackDevice::init() {
    SYNVIS_TRY(context_.makeCurrent());
    gl_.load(context_);
    use_fbo_ = caps_.framebuffer_object;
    return checkErrors("cpu-readback: creating the device");
}

CpuReadbackDevice::~CpuReadbackDevice() {
    if (!context_.makeCurrent()) return;
    releaseSurface();
    timer_.release(gl_);
    pixel_reads_.release(gl_);
    if (!scene_textures_.empty()) gl_.DeleteTextures(GLsizei(scene_textures_.size()), scene_textures_.data());
    for (rhi::TextureId slot : shadow_slots_)
        if (slot) gl_.DeleteTextures(1, &textures_[slot].shadow_map);
}

std::string CpuReadbackDevice::choices() const {
    return std::string("drawing: fixed function, per-vertex Lambert computed on the CPU; MRT: emulated, one pass per "
                       "attachment; surface: ") +
           (use_fbo_ ? "a framebuffer object" : "the context's own drawable") +
           "; compare and count: on the CPU after glReadPixels" +
           (caps_.pixel_buffer_object ? " into a pixel buffer object" : " straight into memory (no pixel buffer objects)");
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

Status CpuReadbackDevice::uploadScene(const Scene& scene) {
    SYNVIS_TRY(context_.makeCurrent());
    if (!scene_textures_.empty()) gl_.DeleteTextures(GLsizei(scene_textures_.size()), scene_textures_.data());
    scene_textures_.clear();
    scene_textures_ = gl::uploadSceneTextures(gl_, scene);
    scene_ = &scene;
    lighting_ = lightingOf(scene);
    return checkErrors("cpu-readback: uploading the scene's textures");
}

Result<rhi::RenderTargetId> CpuReadbackDevice::createRenderTarget(const rhi::RenderTargetDesc& desc) {
    SYNVIS_TRY(checkRenderTargetSize("cpu-readback", desc, caps_));
    TargetRecord rt;
    rt.width = desc.width;
    rt.height = desc.height;
    rt.colors = desc.colors;
    rt.depth = desc.depth;
    rt.live = true;
    for (const rhi::AttachmentDesc& a : desc.colors) {
        if (a.format != rhi::TextureFormat::RGBA8)
            return unavailable("cpu-readback: only RGBA8 attachments exist here (no integer textures on GL 1.x)");
        rt.textures.push_back(newCpuTexture(desc.width, desc.height));
    }
    if (desc.depth && desc.depth_texture) rt.depth_texture = newCpuTexture(desc.width, desc.height);
    targets_.push_back(std::move(rt));
    return rhi::RenderTargetId(targets_.size() - 1);
}

rhi::TextureId CpuReadbackDevice::newCpuTexture(int width, int height) {
    CpuTexture t;
    t.width = width;
    t.height = height;
    t.rgba.assign(std::size_t(width) * std::size_t(height) * 4, 0);
    textures_.push_back(std::move(t));
    return rhi::TextureId(textures_.size() - 1);
}

// glReadPixels of the drawing surface's region into the same region of a CPU texture.
void CpuReadbackDevice::readRegionInto(rhi::TextureId texture, const rhi::Rect& region, GLenum format, GLenum type) {
    CpuTexture& t = textures_[texture];
    const auto copyRows = [&](const std::uint8_t* block) {
        for (int row = 0; row < region.height; ++row)
            std::memcpy(&t.rgba[(std::size_t(region.y + row) * std::size_t(t.width) + std::size_t(region.x)) * 4],
                        &block[std::size_t(row) * std::size_t(region.width) * 4], std::size_t(region.width) * 4);
    };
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

void CpuReadbackDevice::destroyRenderTarget(rhi::RenderTargetId id) {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return;
    for (rhi::TextureId t : targets_[id].textures) textures_[t] = {};
    if (targets_[id].depth_texture) textures_[targets_[id].depth_texture] = {};
    targets_[id] = {};
}

rhi::TextureId CpuReadbackDevice::attachment(rhi::RenderTargetId id, int index) const {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return 0;
    const auto& t = targets_[id].textures;
    return (index >= 0 && index < int(t.size())) ? t[std::size_t(index)] : 0;
}

rhi::TextureId CpuReadbackDevice::depthAttachment(rhi::RenderTargetId id) const {
    if (id == 0 || id >= targets_.size() || !targets_[id].live) return 0;
    return targets_[id].depth_texture;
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
            const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(object.model)));
            vertex_colors_.resize(mesh.positions.size() * 4);
            for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
                const glm::vec3 p = glm::vec3(object.model * glm::vec4(mesh.positions[v], 1.0f));
                const glm::vec3 c = shadePoint(lighting, material.color, p, normal_matrix * mesh.normals[v], pass.eye);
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
        gl_.DrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, mesh.indices.data());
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
    if (id == 0 || id >= targets_.size() || !targets_[id].live || !scene_)
        return internalError("cpu-readback: scene pass '" + pass.label + "' without a target or scene");
    SYNVIS_TRY(bindSurface(targets_[id].width, targets_[id].height));
    const TargetRecord& rt = targets_[id];
    const rhi::Rect region = pass.scissor.value_or(rhi::Rect{0, 0, rt.width, rt.height});
    gl_.Viewport(0, 0, rt.width, rt.height);
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor(region.x, region.y, region.width, region.height);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_LIGHTING);
    gl_.Disable(GL_CULL_FACE);
    gl_.DepthMask(GL_TRUE);
    gl_.DepthFunc(GL_LESS);
    if (rt.depth)
        gl_.Enable(GL_DEPTH_TEST);
    else
        gl_.Disable(GL_DEPTH_TEST);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    // MRT emulated: the same draws once per attachment, each read back into CPU memory.
    for (std::size_t i = 0; i < rt.colors.size(); ++i) {
        const rhi::AttachmentRole role = rt.colors[i].role;
        if (role == rhi::AttachmentRole::ShaderOutput) continue;
        // Every attachment pass leaves the same depths; the first one's are kept.
        const bool keep_depth = rt.depth_texture && i == 0;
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

Result<rhi::ProgramId> CpuReadbackDevice::createProgram(const rhi::ProgramDesc& desc) {
    return unavailable("cpu-readback runs no shaders (program '" + desc.name + "'): it compares on the CPU");
}

Status CpuReadbackDevice::drawFullscreen(rhi::RenderTargetId, const rhi::FullscreenPassDesc& pass) {
    return unavailable("cpu-readback runs no shaders (pass '" + pass.label + "'): it compares on the CPU");
}

Status CpuReadbackDevice::readTexture(rhi::TextureId id, rhi::Rect rect, void* dst, std::size_t dst_bytes) {
    if (id == 0 || id >= textures_.size() || textures_[id].rgba.empty())
        return internalError("cpu-readback: read-back of a dead texture");
    const CpuTexture& t = textures_[id];
    SYNVIS_TRY(rhi::checkReadBack("cpu-readback", rect, t.width, t.height, 4, dst_bytes));
    auto* out = static_cast<std::uint8_t*>(dst);
    for (int row = 0; row < rect.height; ++row)
        std::memcpy(out + std::size_t(row) * std::size_t(rect.width) * 4,
                    &t.rgba[(std::size_t(rect.y + row) * std::size_t(t.width) + std::size_t(rect.x)) * 4],
                    std::size_t(rect.width) * 4);
    return {};
}

void CpuReadbackDevice::finish() { gl_.Finish(); }

Status CpuReadbackDevice::checkErrors(const char* where) { return gl::errorStatus(gl_, where); }

}  // namespace synvis
