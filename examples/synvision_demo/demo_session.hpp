// The synvis side of the demo: a session on a context of its own (not the window's), the scene,
// and one evaluation per frame with every pass's picture handed back in memory.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include <synvis/session.hpp>

#include "pass_tiles.hpp"

namespace synvis_demo {

struct Frame {
    std::optional<synvis::QueryResult> result;
    std::string error;                 // the evaluation's error, when there is no result
    PassImages passes;                 // by PassImage::what
    bool main_view_extra_pass = false;  // the algorithm draws no shaded scene: a colour query drew it
};

class DemoSession {
public:
    // Empty on success, else the library's message (the session stays as it was).
    std::string open(const std::string& context, const std::string& backend, std::shared_ptr<const synvis::Scene> scene,
                     synvis::LogCallback log);
    bool isOpen() const { return session_ != nullptr; }
    synvis::Session& session() { return *session_; }
    const std::string& backendAsked() const { return backend_; }

    Frame evaluate(const synvis::Observer& observer, synvis::Algorithm algorithm, const synvis::Reduction& reduction);

private:
    std::unique_ptr<synvis::Session> session_;
    std::string context_, backend_;
    std::shared_ptr<const synvis::Scene> scene_;
    synvis::LogCallback log_;
};

}  // namespace synvis_demo
