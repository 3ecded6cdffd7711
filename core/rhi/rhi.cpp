#include "core/rhi/rhi.hpp"

#include "core/rhi/device_declaration.hpp"

namespace synvis::rhi {

std::size_t bytesPerPixel(TextureFormat format) {
    switch (format) {
        case TextureFormat::RGBA8: return 4;
        case TextureFormat::RGBA32UI: return 16;
        case TextureFormat::RGBA32F: return 16;
        case TextureFormat::Depth24: return 4;
        case TextureFormat::DepthFloat32: return 4;
    }
    return 0;
}

Status checkRenderTargetSize(const char* device, const RenderTargetDesc& desc, const DeviceDeclaration& declaration) {
    const int max_w = declaration.max_target_width, max_h = declaration.max_target_height;
    if (desc.width > 0 && desc.height > 0 && desc.width <= max_w && desc.height <= max_h) return {};
    return badInput(std::string(device) + ": render target '" + desc.label + "' of " + std::to_string(desc.width) +
                    "x" + std::to_string(desc.height) + " is outside 1.." + std::to_string(max_w) + " x 1.." +
                    std::to_string(max_h));
}

Status checkReadBack(const char* device, Rect rect, int width, int height, std::size_t bytes_per_pixel,
                     std::size_t dst_bytes) {
    if (rect.x >= 0 && rect.y >= 0 && rect.width >= 0 && rect.height >= 0 && rect.x + rect.width <= width &&
        rect.y + rect.height <= height && dst_bytes >= std::size_t(rect.area()) * bytes_per_pixel)
        return {};
    return internalError(std::string(device) + ": read-back rectangle outside the texture or buffer too small");
}

Uniform Uniform::ints(std::string name, int a, int b, int c, int d, int n) {
    Uniform u;
    u.name = std::move(name);
    u.components = n;
    u.integer = true;
    u.i = {a, b, c, d};
    return u;
}

Uniform Uniform::floats(std::string name, float a, float b, float c, float d, int n) {
    Uniform u;
    u.name = std::move(name);
    u.components = n;
    u.f = {a, b, c, d};
    return u;
}

// The synchronous defaults of the deferred calls: answer now, keep the answer in a free slot.
namespace {
template <class T>
std::uint32_t keep(std::vector<std::optional<T>>& slots, T value) {
    for (std::size_t i = 0; i < slots.size(); ++i)
        if (!slots[i]) {
            slots[i] = std::move(value);
            return std::uint32_t(i + 1);
        }
    slots.push_back(std::move(value));
    return std::uint32_t(slots.size());
}
}  // namespace

Result<SampleQueryId> Device::beginCountSamples(RenderTargetId target, const FullscreenPassDesc& pass) {
    auto samples = countSamples(target, pass);
    if (!samples) return samples.error();
    return keep(settled_samples_, *samples);
}

Result<std::uint64_t> Device::sampleCount(SampleQueryId query) {
    if (query == 0 || query > settled_samples_.size() || !settled_samples_[query - 1])
        return internalError(std::string(name()) + ": sampleCount of a query that was not begun or was taken");
    const std::uint64_t samples = *settled_samples_[query - 1];
    settled_samples_[query - 1].reset();
    return samples;
}

Result<ReadBackId> Device::beginReadTexture(TextureId texture, int level, Rect rect, TextureFormat format) {
    std::vector<std::uint8_t> bytes(std::size_t(rect.area()) * bytesPerPixel(format));
    SYNVIS_TRY(readTextureLevel(texture, level, rect, bytes.data(), bytes.size()));
    return keep(settled_reads_, std::move(bytes));
}

Status Device::takeReadBack(ReadBackId read, const std::function<void(const std::uint8_t*, std::size_t)>& use) {
    if (read == 0 || read > settled_reads_.size() || !settled_reads_[read - 1])
        return internalError(std::string(name()) + ": takeReadBack of a read-back that was not begun or was taken");
    use(settled_reads_[read - 1]->data(), settled_reads_[read - 1]->size());
    settled_reads_[read - 1].reset();
    return {};
}

}  // namespace synvis::rhi
