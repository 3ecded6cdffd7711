#include "backends/context/no_gl_context.hpp"

namespace synvis {
namespace {

class NoGlContext final : public Context {
public:
    const char* provider() const override { return "none"; }
    std::string description() const override { return "no GL context (the back end draws without GL)"; }
    void* getProcAddress(const char*) const override { return nullptr; }
    Status makeCurrent() override { return {}; }
    bool hasDefaultFramebuffer() const override { return false; }
    Status resizeDefaultFramebuffer(int, int) override {
        return unavailable("there is no GL context, so no drawable to resize");
    }
};

}  // namespace

std::unique_ptr<Context> createNoGlContext() { return std::make_unique<NoGlContext>(); }

}  // namespace synvis
