// Timer queries: a back end with GL_TIME_ELAPSED reports the GPU time of a query, one without
// says so with -1. (What the time is, is for benchmarks; here only that it is there.)
#include <doctest/doctest.h>

#include "core/default_scene.hpp"
#include "core/session.hpp"

using namespace synvis;

TEST_SUITE("backends") {
    TEST_CASE("queries carry a GPU time where the back end has timer queries") {
        const Scene scene = defaultScene(5.0f);
        for (const char* backend : {"fbo-mrt", "rtt-copy", "cpu-readback"}) {
            CAPTURE(backend);
            SessionOptions options;
            options.context = "osmesa";
            options.backend = backend;
            auto session = Session::create(options);
            REQUIRE_MESSAGE(session, (session ? "" : session.error().message));
            REQUIRE((*session)->setScene(scene));
            auto result = (*session)->evaluate(scene.observers[0], Algorithm::FalseColor);
            REQUIRE(result);
            const bool timed = (*session)->device().caps().timer_query;
            if (timed) {
                CHECK(result->timing_ms.gpu >= 0.0);
            } else {
                CHECK(result->timing_ms.gpu == -1.0);
            }
            // A second query must find the timer free again (timers do not nest).
            auto again = (*session)->evaluate(scene.observers[0], Algorithm::Hazy);
            REQUIRE(again);
            CHECK((again->timing_ms.gpu >= 0.0) == timed);
        }
    }
}
