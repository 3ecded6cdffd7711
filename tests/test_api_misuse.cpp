// A host program's mistakes are returned errors that say what to do, never undefined behaviour:
// evaluating before a scene, a null scene, an object naming a mesh that is not there, an observer
// of zero size or larger than the context allows, unknown names for a context or back end, calls
// from a thread other than the session's own.
#include <doctest/doctest.h>

#include <future>
#include <memory>
#include <string>
#include <vector>

#include <synvis/synvis.hpp>

#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"

namespace {

using namespace synvis;

bool says(const Error& error, const std::string& part) { return error.message.find(part) != std::string::npos; }

}  // namespace

TEST_SUITE("library") {
    TEST_CASE("unknown context and back end names are bad input naming the valid ones") {
        SessionOptions options;
        options.context = "vulkan";
        const auto no_context = Session::create(options);
        REQUIRE_FALSE(no_context.ok());
        CHECK(no_context.error().kind == ErrorKind::BadInput);
        CHECK(says(no_context.error(), "vulkan"));
        CHECK(says(no_context.error(), "egl"));
    }
}

TEST_SUITE("library-gl") {
    TEST_CASE("misuse of a session is a returned error with what to do") {
        SKIP_WITHOUT_GL();
        std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
        const Scene scene = defaultScene(5.0f);
        const Observer eye = scene.observers[0];

        const auto before = session->evaluate(eye, Algorithm::FalseColor);
        REQUIRE_FALSE(before.ok());
        CHECK(before.error().kind == ErrorKind::BadInput);
        CHECK(says(before.error(), "setScene"));
        CHECK(session->explain(eye, Algorithm::FalseColor).find("setScene") != std::string::npos);

        const Status null_scene = session->setScene(std::shared_ptr<const Scene>());
        REQUIRE_FALSE(null_scene.ok());
        CHECK(null_scene.error().kind == ErrorKind::BadInput);

        Scene broken = scene;
        broken.objects[0].mesh = int(broken.meshes.size());  // one past the last mesh
        const Status dangling = session->setScene(broken);
        REQUIRE_FALSE(dangling.ok());
        CHECK(dangling.error().kind == ErrorKind::BadInput);
        CHECK(says(dangling.error(), broken.objects[0].name));

        REQUIRE(session->setScene(scene).ok());
        for (const auto& [width, height] : {std::pair{0, 512}, std::pair{512, 0}, std::pair{-3, 7},
                                            std::pair{session->maxViewWidth() + 1, 16}}) {
            Observer odd = eye;
            odd.width = width;
            odd.height = height;
            const int w = width, h = height;  // clang 14 cannot capture structured bindings (INFO's lambda)
            INFO(w, "x", h);
            const auto result = session->evaluate(odd, Algorithm::FalseColor);
            REQUIRE_FALSE(result.ok());
            CHECK(result.error().kind == ErrorKind::BadInput);
            CHECK(says(result.error(), std::to_string(width) + "x" + std::to_string(height)));
        }
        // After each refusal the session still answers: the same query as the first counts as ever.
        const auto after = session->evaluate(eye, Algorithm::FalseColor);
        REQUIRE_MESSAGE(after.ok(), after.error().message);
        REQUIRE(after->targets.size() == 1);
        CHECK(after->targets[0].total == 1322);  // the default scene at eye_x 5 (Embree truth, README)
        CHECK(after->targets[0].visible == 661);
    }

    TEST_CASE("a session called from another thread refuses with a hint, and still answers on its own") {
        SKIP_WITHOUT_GL();
        std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
        const Scene scene = defaultScene(5.0f);
        const Observer eye = scene.observers[0];
        REQUIRE(session->setScene(scene).ok());

        // Every call that reaches the context, each from a thread of its own.
        const auto elsewhere = [&](auto call) { return std::async(std::launch::async, call).get(); };
        const auto evaluated = elsewhere([&] { return session->evaluate(eye, Algorithm::FalseColor); });
        REQUIRE_FALSE(evaluated.ok());
        CHECK(evaluated.error().kind == ErrorKind::BadInput);
        CHECK(says(evaluated.error(), "Session::evaluate"));
        CHECK(says(evaluated.error(), "thread"));
        const auto framed = elsewhere([&] { return session->evaluateFrame({eye}, Algorithm::FalseColor); });
        REQUIRE_FALSE(framed.ok());
        CHECK(says(framed.error(), "Session::evaluateFrame"));
        const Status set = elsewhere([&] { return session->setScene(scene); });
        REQUIRE_FALSE(set.ok());
        CHECK(set.error().kind == ErrorKind::BadInput);
        CHECK(says(set.error(), "Session::setScene"));
        CHECK(elsewhere([&] { return session->explain(eye, Algorithm::FalseColor); }).find("thread") !=
              std::string::npos);

        // The refusals changed nothing: the creating thread counts as before (README's figures).
        const auto here = session->evaluate(eye, Algorithm::FalseColor);
        REQUIRE_MESSAGE(here.ok(), here.error().message);
        REQUIRE(here->targets.size() == 1);
        CHECK(here->targets[0].total == 1322);
        CHECK(here->targets[0].visible == 661);
    }
}
