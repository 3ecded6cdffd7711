// Timer queries: a back end with GL_TIME_ELAPSED reports the GPU time of a query, one without
// says so with -1. (What the time is, is for benchmarks; here only that it is there.)
#include <doctest/doctest.h>

#include <synvis/default_scene.hpp>
#include <synvis/session.hpp>
#include "core/query/session_access.hpp"
#include "tests/support/every_combination.hpp"

using namespace synvis;

TEST_SUITE("backends") {
    TEST_CASE("queries carry a GPU time where the back end has timer queries") {
        SKIP_WITHOUT_GL();
        const Scene scene = defaultScene(5.0f);
        for (const char* backend : {"fbo-mrt", "rtt-copy", "cpu-readback"}) {
            CAPTURE(backend);
            const std::unique_ptr<Session> session = synvis::testing::requireSession("osmesa", backend);
            REQUIRE(session->setScene(scene));
            // The first query may have no trustworthy GPU time (llvmpipe's first timer query of a
            // context reads a timestamp); it must then say -1, never an impossible figure.
            auto first = session->evaluate(scene.observers[0], Algorithm::FalseColor);
            REQUIRE(first);
            CHECK(first->timing_ms.gpu <= first->timing_ms.total + 1.0);
            const bool timed = synvis::SessionAccess::device(*session).caps().timer_query;
            for (Algorithm algorithm : {Algorithm::Hazy, Algorithm::Color}) {
                // Later queries find the timer free again (timers do not nest) and report a time
                // inside the query's own wall-clock time.
                auto again = session->evaluate(scene.observers[0], algorithm);
                REQUIRE(again);
                if (timed) {
                    CHECK(again->timing_ms.gpu >= 0.0);
                    CHECK(again->timing_ms.gpu <= again->timing_ms.total + 1.0);
                } else {
                    CHECK(again->timing_ms.gpu == -1.0);
                }
            }
        }
    }
}
