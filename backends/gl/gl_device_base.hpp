// What the three GL back ends (fbo-mrt, rtt-copy, cpu-readback) keep the same way, once: the
// context, its caps and the device's declaration; the GL entry points; the tables behind the RHI's
// texture, render-target and program handles; the uploaded scene; the two shadow-map slots;
// counters, the GPU timer, occlusion counts and error checks. A back end adds how it draws.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "backends/gl/device_records.hpp"
#include "backends/gl/fullscreen_triangle.hpp"
#include "backends/gl/gl_functions.hpp"
#include "backends/gl/gl_object_ledger.hpp"
#include "backends/gl/glsl_dialect.hpp"
#include "backends/gl/gpu_timer.hpp"
#include "backends/gl/mesh_buffers.hpp"
#include "backends/gl/pixel_pack_reads.hpp"
#include "backends/gl/sample_counter.hpp"
#include "backends/gl/scene_shader.hpp"
#include "core/query/lighting.hpp"
#include "core/rhi/context.hpp"
#include "core/rhi/device_declaration.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis::gl {

// How a device keeps the scene's meshes: each in a vertex array (GL 3.0), in vertex buffers bound
// for each draw (GL 1.5), or not at all (fixed-function client arrays straight from the scene).
enum class MeshStorage { VertexArrays, VertexBuffers, ClientArrays };

class DeviceBase : public rhi::Device {
public:
    // The creator table's `create` for a device D: D::missing(caps) says what the context lacks
    // (empty when nothing), then D is made from the context and its caps and initialised.
    template <class D>
    static Result<std::unique_ptr<rhi::Device>> create(Context& context, const Caps& caps);
    ~DeviceBase() override;

    const char* name() const final { return name_; }
    const Caps& caps() const final { return caps_; }
    const rhi::DeviceDeclaration& declaration() const final { return declaration_; }
    std::string choices() const final { return choices_; }

    Status uploadScene(const Scene& scene, const std::vector<MeshLevels>& levels = {}) override;
    const std::vector<MeshLevels>& meshLevels() const override { return levels_; }
    void destroyRenderTarget(rhi::RenderTargetId target) override;
    rhi::TextureId attachment(rhi::RenderTargetId target, int index) const override;
    rhi::TextureId depthAttachment(rhi::RenderTargetId target) const override;
    // drawFullscreen inside a GL_SAMPLES_PASSED query.
    Result<std::uint64_t> countSamples(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) override;
    // Without shaders (a device whose declaration says it compares on the CPU) both refuse.
    Result<rhi::ProgramId> createProgram(const rhi::ProgramDesc& desc) override;
    Status drawFullscreen(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) override;
    void finish() override;
    void beginGpuTimer() override;
    double endGpuTimer() override;
    Status checkErrors(const char* where) override;
    const rhi::Counters& counters() const override { return counters_; }
    void resetCounters() override { counters_ = {}; }
    rhi::GlObjectCounts liveGlObjects() const override { return ledger_; }

protected:
    // `caps` are the context's, kept as they are; `declaration` is what this device does with them,
    // its largest render target filled in here (the renderbuffer limit counts unless it draws into
    // its drawable and copies).
    DeviceBase(const char* name, Context& context, const Caps& caps, rhi::DeviceDeclaration declaration,
               MeshStorage meshes);
    // What the device draws with (programs, buffers), made once the context is current; says
    // what it chose in choices_ ("MRT: native; read-back: glReadPixels ...").
    virtual Status init() = 0;
    // Makes the context current and resolves the GL entry points: the first step of every init().
    // Vertex buffers bound per draw need a vertex array bound on a core profile: one is, for good.
    Status loadFunctions();
    std::string where(const std::string& what) const { return std::string(name_) + ": " + what; }

    // ---- textures: index 0 is "none"; ids are never reused
    Result<rhi::TextureId> createTexture(int width, int height, rhi::TextureFormat format);  // exact, GL
    rhi::TextureId keepTexture(TextureRecord record);
    const TextureRecord* texture(rhi::TextureId id) const;  // null for none, unknown or released
    TextureRecord* texture(rhi::TextureId id);
    void releaseTexture(rhi::TextureId id);
    // The texture a read-back of `rect` into `dst_bytes` reads, or the error that says what is wrong.
    Result<const TextureRecord*> textureToRead(rhi::TextureId id, rhi::Rect rect, std::size_t dst_bytes) const;

    // ---- render targets
    using MakeAttachment = std::function<Result<rhi::TextureId>(int width, int height, rhi::TextureFormat format)>;
    // A render target within the declared size whose attachments `make` creates (the depth texture
    // in rhi::depthTextureFormat(declaration_.scene_depth)); what was made before a failure is released again.
    Result<rhi::RenderTargetId> keepRenderTarget(const rhi::RenderTargetDesc& desc, const MakeAttachment& make);
    const TargetRecord* target(rhi::RenderTargetId id) const;  // null for none, unknown or destroyed
    TargetRecord* target(rhi::RenderTargetId id);

    // ---- programs
    // The scene program (shaders/scene_*.glsl) in `dialect`, writing `outputs`.
    Status buildSceneProgram(const std::string& label, GlslDialect dialect, const std::vector<rhi::ShaderOutput>& outputs,
                             const std::vector<std::string>& defines = {});
    // A full-screen program (shaders/fullscreen_vertex.glsl and the desc's fragment) in `dialect`,
    // `defines` ahead of the fragment source.
    Result<rhi::ProgramId> buildFullscreenProgram(const rhi::ProgramDesc& desc, GlslDialect dialect,
                                                  const std::string& label,
                                                  const std::vector<std::string>& defines = {});
    Result<rhi::ProgramId> keepProgram(Result<GLuint> program);
    GLuint programName(rhi::ProgramId id) const;  // 0 for none or unknown
    // Binds each texture to its unit and sampler; an internal error names a dead one.
    Status bindPassTextures(GLuint program, const std::string& label, const std::vector<rhi::TextureBinding>& textures);
    // Draw state of a full-screen pass (no depth test, blending or scissor), its viewport, program,
    // textures and uniforms; returns the program. endFullscreenPass counts the pass and checks errors.
    Result<GLuint> beginFullscreenPass(const rhi::FullscreenPassDesc& pass);
    Status endFullscreenPass(const rhi::FullscreenPassDesc& pass);

    // ---- the scene
    // The target of a scene pass, with the scene there and every draw naming one of its objects.
    Result<const TargetRecord*> scenePassTarget(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass) const;
    // A scene pass where MRT is emulated (one pass per attachment, drawn into one surface): the
    // target checked, `bind_surface` given its size, then viewport, scissor and depth state set.
    struct AttachmentPasses {
        const TargetRecord* target = nullptr;
        rhi::Rect region;  // the pass's scissor, or the whole target
    };
    Result<AttachmentPasses> beginAttachmentPasses(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass,
                                                   const std::function<Status(int width, int height)>& bind_surface);
    const Material& materialOf(const rhi::ObjectDraw& draw) const;
    // One object with the scene program in use: its uniforms, then its mesh (blending and depth
    // writes are the caller's). `shadowed`: the pass has a shadow map.
    void drawObjectMesh(const rhi::ObjectDraw& draw, bool shadowed);
    void releaseScene();

    // ---- shadow maps
    // The slot `pass` draws into, the pass checked first (slot, size, scene, casters, depth textures);
    // a slot of another size is remade (its framebuffer, where the device has one, released too).
    Result<ShadowSlot*> shadowSlotFor(const rhi::ShadowMapPassDesc& pass);
    // Counts a drawn shadow-map pass and checks errors; the slot's texture, for ScenePassDesc::shadow_map.
    Result<rhi::TextureId> finishShadowMapPass(const rhi::ShadowMapPassDesc& pass, const ShadowSlot& slot);
    GLuint shadowTextureName(rhi::TextureId id) const;  // 0 unless `id` is a live shadow map

    Context& context_;
    const Caps caps_;
    std::string choices_;
    // What init() learns of the context may be added (fbo-mrt: its multisample counts and positions).
    rhi::DeviceDeclaration declaration_;
    GlObjectLedger ledger_;  // what gl_ made minus what it deleted; before gl_, which points at it
    Functions gl_;
    std::vector<TextureRecord> textures_{1};
    std::vector<TargetRecord> targets_{1};
    std::vector<GLuint> programs_{0};
    GLuint scene_program_ = 0;
    SceneShaderUniforms scene_uniforms_{};
    const Scene* scene_ = nullptr;
    Lighting lighting_;
    std::vector<GLuint> scene_textures_;
    std::vector<MeshBuffers> meshes_;
    std::vector<MeshLevels> levels_;  // one per mesh, or none
    ShadowSlot shadow_slots_[2];
    FullscreenTriangle fullscreen_;  // created by devices with full-screen passes
    PixelPackReads pixel_reads_;     // read-backs begun now and taken later
    rhi::Counters counters_;

private:
    void releaseAll();  // every object this base holds (the destructor, with the context current)
    void releaseTarget(rhi::RenderTargetId id);
    void releaseShadowSlot(ShadowSlot& slot);

    const char* name_;
    const MeshStorage mesh_storage_;
    GLuint core_vertex_array_ = 0;  // see loadFunctions
    GpuTimer timer_;
    SampleCounter sample_counter_;
};

template <class D>
Result<std::unique_ptr<rhi::Device>> DeviceBase::create(Context& context, const Caps& caps) {
    if (std::string why = D::missing(caps); !why.empty()) return unavailable(why);
    std::unique_ptr<DeviceBase> device = std::make_unique<D>(context, caps);
    SYNVIS_TRY(device->init());
    return std::unique_ptr<rhi::Device>(std::move(device));
}

}  // namespace synvis::gl
