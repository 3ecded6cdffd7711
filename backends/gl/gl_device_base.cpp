// DeviceBase: its life (creation, release of everything it still holds), the texture and
// render-target tables, timing and error checks.
#include "backends/gl/gl_device_base.hpp"

#include "backends/gl/gl_formats.hpp"

namespace synvis::gl {

namespace {

rhi::DeviceDeclaration withMaxTargetSize(rhi::DeviceDeclaration declaration, const Caps& caps) {
    const bool renderbuffers = declaration.targets != rhi::TargetStorage::DrawableCopies;
    declaration.max_target_width = renderbuffers ? caps.maxTargetWidth() : caps.maxTextureTargetWidth();
    declaration.max_target_height = renderbuffers ? caps.maxTargetHeight() : caps.maxTextureTargetHeight();
    return declaration;
}

}  // namespace

DeviceBase::DeviceBase(const char* name, Context& context, const Caps& caps, rhi::DeviceDeclaration declaration,
                       MeshStorage meshes)
    : context_(context),
      caps_(caps),
      declaration_(withMaxTargetSize(std::move(declaration), caps)),
      name_(name),
      mesh_storage_(meshes) {}

DeviceBase::~DeviceBase() {
    if (context_.makeCurrent()) releaseAll();  // else the context is gone: so are its objects
    // After the back end's destructor and releaseAll: anything still counted was never deleted.
    recordDestroyedDevice(ledger_);
}

void DeviceBase::releaseAll() {
    releaseScene();
    for (ShadowSlot& slot : shadow_slots_) releaseShadowSlot(slot);
    for (std::size_t i = 1; i < targets_.size(); ++i) releaseTarget(rhi::RenderTargetId(i));
    for (std::size_t i = 1; i < textures_.size(); ++i) releaseTexture(rhi::TextureId(i));
    for (GLuint p : programs_)
        if (p) gl_.DeleteProgram(p);
    if (scene_program_) gl_.DeleteProgram(scene_program_);
    fullscreen_.release(gl_);
    pixel_reads_.release(gl_);
    timer_.release(gl_);
    sample_counter_.release(gl_);
    if (core_vertex_array_) gl_.DeleteVertexArrays(1, &core_vertex_array_);
}

Status DeviceBase::loadFunctions() {
    SYNVIS_TRY(context_.makeCurrent());
    gl_.load(context_, &ledger_);
    if (mesh_storage_ == MeshStorage::VertexBuffers && caps_.core_profile && gl_.GenVertexArrays) {
        gl_.GenVertexArrays(1, &core_vertex_array_);
        gl_.BindVertexArray(core_vertex_array_);
    }
    return {};
}

// ---- textures ---------------------------------------------------------------------------------

Result<rhi::TextureId> DeviceBase::createTexture(int width, int height, rhi::TextureFormat format) {
    auto name = createExactTexture(gl_, width, height, format, name_);
    if (!name) return name.error();
    return keepTexture({*name, format, width, height});
}

rhi::TextureId DeviceBase::keepTexture(TextureRecord record) {
    textures_.push_back(std::move(record));
    return rhi::TextureId(textures_.size() - 1);
}

const TextureRecord* DeviceBase::texture(rhi::TextureId id) const {
    return (id > 0 && id < textures_.size() && textures_[id].live()) ? &textures_[id] : nullptr;
}

TextureRecord* DeviceBase::texture(rhi::TextureId id) {
    return (id > 0 && id < textures_.size() && textures_[id].live()) ? &textures_[id] : nullptr;
}

void DeviceBase::releaseTexture(rhi::TextureId id) {
    TextureRecord* t = texture(id);
    if (!t) return;
    if (t->name) gl_.DeleteTextures(1, &t->name);
    *t = {};
}

Result<const TextureRecord*> DeviceBase::textureToRead(rhi::TextureId id, rhi::Rect rect, std::size_t dst_bytes) const {
    const TextureRecord* t = texture(id);
    if (!t) return internalError(where("read-back of a dead texture"));
    SYNVIS_TRY(rhi::checkReadBack(name_, rect, t->width, t->height, rhi::bytesPerPixel(t->format), dst_bytes));
    return t;
}

// ---- render targets ---------------------------------------------------------------------------

Result<rhi::RenderTargetId> DeviceBase::keepRenderTarget(const rhi::RenderTargetDesc& desc, const MakeAttachment& make) {
    SYNVIS_TRY(rhi::checkRenderTargetSize(name_, desc, declaration_));
    if (desc.multisample.samples() > 1 && !declaration_.multisamplePattern(desc.multisample.samples()))
        return internalError(where("render target '" + desc.label + "' asks for " +
                                   std::to_string(desc.multisample.samples()) +
                                   " samples multisampled, which this device does not declare"));
    TargetRecord rt;
    rt.width = desc.width;
    rt.height = desc.height;
    rt.colors = desc.colors;
    rt.depth = desc.depth;
    rt.live = true;
    const auto failed = [&](const Error& error) {
        for (rhi::TextureId t : rt.textures) releaseTexture(t);
        return error;
    };
    for (const rhi::AttachmentDesc& a : desc.colors) {
        auto texture = make(desc.width, desc.height, a.format);
        if (!texture) return failed(texture.error());
        rt.textures.push_back(*texture);
    }
    if (desc.depth && desc.depth_texture) {
        auto texture = make(desc.width, desc.height, rhi::depthTextureFormat(declaration_.scene_depth));
        if (!texture) return failed(texture.error());
        rt.depth_texture = *texture;
    }
    targets_.push_back(std::move(rt));
    return rhi::RenderTargetId(targets_.size() - 1);
}

const TargetRecord* DeviceBase::target(rhi::RenderTargetId id) const {
    return (id > 0 && id < targets_.size() && targets_[id].live) ? &targets_[id] : nullptr;
}

TargetRecord* DeviceBase::target(rhi::RenderTargetId id) {
    return (id > 0 && id < targets_.size() && targets_[id].live) ? &targets_[id] : nullptr;
}

void DeviceBase::destroyRenderTarget(rhi::RenderTargetId id) { releaseTarget(id); }

void DeviceBase::releaseTarget(rhi::RenderTargetId id) {
    TargetRecord* rt = target(id);
    if (!rt) return;
    for (rhi::TextureId t : rt->textures) releaseTexture(t);
    releaseTexture(rt->depth_texture);
    if (rt->depth_buffer) gl_.DeleteRenderbuffers(1, &rt->depth_buffer);
    if (rt->framebuffer) gl_.DeleteFramebuffers(1, &rt->framebuffer);
    MultisampledTwin& twin = rt->multisampled;
    for (GLuint color : twin.colors)
        if (color) gl_.DeleteTextures(1, &color);
    if (twin.depth) gl_.DeleteTextures(1, &twin.depth);
    if (twin.framebuffer) gl_.DeleteFramebuffers(1, &twin.framebuffer);
    *rt = {};
}

rhi::TextureId DeviceBase::attachment(rhi::RenderTargetId id, int index) const {
    const TargetRecord* rt = target(id);
    return (rt && index >= 0 && index < int(rt->textures.size())) ? rt->textures[std::size_t(index)] : 0;
}

rhi::TextureId DeviceBase::depthAttachment(rhi::RenderTargetId id) const {
    const TargetRecord* rt = target(id);
    return rt ? rt->depth_texture : 0;
}

// ---- timing and errors ------------------------------------------------------------------------

void DeviceBase::finish() { gl_.Finish(); }

void DeviceBase::beginGpuTimer() { timer_.begin(gl_, caps_.timer_query); }

double DeviceBase::endGpuTimer() { return timer_.end(gl_); }

Status DeviceBase::checkErrors(const char* where) { return errorStatus(gl_, where); }

}  // namespace synvis::gl
