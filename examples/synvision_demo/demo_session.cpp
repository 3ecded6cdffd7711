#include "demo_session.hpp"

namespace synvis_demo {

std::string DemoSession::open(const std::string& context, const std::string& backend,
                              std::shared_ptr<const synvis::Scene> scene, synvis::LogCallback log) {
    synvis::SessionOptions options;
    options.context = context;
    options.backend = backend;
    options.log = log;
    auto made = synvis::Session::create(options);
    if (!made) return made.error().message;
    std::unique_ptr<synvis::Session> session = std::move(*made);
    if (synvis::Status set = session->setScene(scene); !set) return set.error().message;
    session_ = std::move(session);
    context_ = context;
    backend_ = backend;
    scene_ = std::move(scene);
    log_ = std::move(log);
    return {};
}

Frame DemoSession::evaluate(const synvis::Observer& observer, synvis::Algorithm algorithm,
                            const synvis::Reduction& reduction) {
    Frame frame;
    synvis::QueryOptions options;
    options.reduction = reduction;
    options.pass_images = [&frame](const synvis::PassImage& image) { frame.passes[image.what] = image; };
    auto result = session_->evaluate(observer, algorithm, options);
    if (!result) {
        frame.error = result.error().message;
        return frame;
    }
    frame.result = std::move(*result);
    // False colour draws IDs only; the main view wants the shaded scene, so a colour query paints it.
    if (frame.passes.count("scene") == 0) {
        synvis::QueryOptions picture;
        PassImages extra;
        picture.pass_images = [&extra](const synvis::PassImage& image) {
            if (image.what == "scene") extra[image.what] = image;
        };
        if (session_->evaluate(observer, synvis::Algorithm::Color, picture) && extra.count("scene") != 0) {
            frame.passes["scene"] = std::move(extra["scene"]);
            frame.main_view_extra_pass = true;
        }
    }
    return frame;
}

}  // namespace synvis_demo
