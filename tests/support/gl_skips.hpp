// The GL tier's guard: a test case that needs a GL context starts with SKIP_WITHOUT_GL(), or with
// SKIP_WITHOUT_CONTEXT("glx") where it needs one provider in particular. Where no such context can be
// made (the provider says Unavailable: no display, no driver, not built in) the case is skipped,
// naming what is missing (tests/support/skips.hpp); any other error is a failure, not a skip.
// Each provider is probed once per process, in process, and the probe's context closed again.
#pragma once
#include <doctest/doctest.h>

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/rhi/context.hpp"
#include "tests/support/skips.hpp"

namespace synvis::testing {

struct ContextProbe {
    bool works = false;
    ErrorKind kind = ErrorKind::Unavailable;
    std::string message;  // what the provider said, on one line
};

inline std::string oneLine(std::string text) {
    for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at))
        text.replace(at, 1, "; ");
    return text;
}

// Whether `provider` ("auto" for any) gives a context here, and if not what it said.
inline const ContextProbe& probeContext(const std::string& provider) {
    static std::map<std::string, ContextProbe> probed;
    auto found = probed.find(provider);
    if (found != probed.end()) return found->second;
    ContextProbe probe;
    {
        Result<std::unique_ptr<Context>> made = createContext(provider, ContextOptions{});
        probe.works = made.ok();
        if (!made) {
            probe.kind = made.error().kind;
            probe.message = oneLine(made.error().message);
        }
    }
    return probed.emplace(provider, probe).first->second;
}

// The skip's reason: the provider the case needs and what it said ("auto": what each provider said).
inline std::string whatIsMissing(const std::string& provider, const ContextProbe& probe) {
    if (provider == "auto") return "no GL context can be made here: " + probe.message;
    return "needs a GL context from " + provider + ": " + probe.message;
}

}  // namespace synvis::testing

// Skips the test case where `provider` gives no context here; fails it where the provider fails in
// any other way than Unavailable (a broken provider must not pass as a missing one).
#define SKIP_WITHOUT_CONTEXT(provider)                                                                    \
    do {                                                                                                  \
        const synvis::testing::ContextProbe& synvis_probe_ = synvis::testing::probeContext(provider);    \
        if (!synvis_probe_.works) {                                                                       \
            if (synvis_probe_.kind != synvis::ErrorKind::Unavailable)                                     \
                FAIL("createContext(\"", std::string(provider),                                           \
                     "\") failed with an error other than Unavailable: ", synvis_probe_.message);        \
            SYNVIS_SKIP(synvis::testing::whatIsMissing(provider, synvis_probe_));                          \
        }                                                                                                 \
    } while (0)

// Skips the test case where no context provider works here (`auto` says what each one said).
#define SKIP_WITHOUT_GL() SKIP_WITHOUT_CONTEXT("auto")
