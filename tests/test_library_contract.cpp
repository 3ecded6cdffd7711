// What the public surface promises a host: target statuses spelled as docs/design.md spells them, the
// README's example is the file CI builds, the library never writes to stdout or stderr itself, and
// setScene keeps the scene so that nothing the caller frees can dangle.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <synvis/synvis.hpp>
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"

namespace {

namespace fs = std::filesystem;
using namespace synvis;

// docs/design.md's statuses, written out here rather than taken from the library.
const std::vector<std::pair<TargetStatus, std::string>> kStatuses = {
    {TargetStatus::Ok, "ok"},
    {TargetStatus::NotInView, "not_in_view"},
    {TargetStatus::OutOfRange, "out_of_range"},
    {TargetStatus::DepthAmbiguous, "depth_ambiguous"},
};

// The bodies of the README's ```cpp blocks, each exactly as written between its fences.
std::vector<std::string> cppBlocks(const std::string& markdown) {
    std::vector<std::string> blocks;
    const std::string open = "```cpp\n", close = "\n```";
    for (std::size_t at = markdown.find(open); at != std::string::npos; at = markdown.find(open, at)) {
        const std::size_t begin = at + open.size();
        const std::size_t end = markdown.find(close, begin);
        if (end == std::string::npos) break;
        blocks.push_back(markdown.substr(begin, end + 1 - begin));  // with the last line's newline
        at = end + close.size();
    }
    return blocks;
}

// What a piece of code wrote to file descriptors 1 and 2 (std::cout, std::cerr, printf, a driver's
// write(1, ...)), each redirected into a file for the while.
struct Captured {
    std::string out, err;
};

class FdCapture {
public:
    FdCapture(int fd, const fs::path& path) : fd_(fd), path_(path) {
        std::fflush(nullptr);
        std::cout.flush();
        std::cerr.flush();
        saved_ = ::dup(fd_);
        const int file = ::open(path_.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
        REQUIRE_MESSAGE((saved_ >= 0 && file >= 0), "cannot redirect file descriptor ", fd_);
        ::dup2(file, fd_);
        ::close(file);
    }
    FdCapture(const FdCapture&) = delete;
    FdCapture& operator=(const FdCapture&) = delete;
    ~FdCapture() { restore(); }

    std::string finish() {
        restore();
        return synvis::testing::readFile(path_);
    }

private:
    void restore() {
        if (saved_ < 0) return;
        std::fflush(nullptr);
        std::cout.flush();
        std::cerr.flush();
        ::dup2(saved_, fd_);
        ::close(saved_);
        saved_ = -1;
    }

    int fd_;
    fs::path path_;
    int saved_ = -1;
};

Captured captureOutput(const std::string& name, const std::function<void()>& work) {
    const fs::path dir = synvis::testing::scratchDir();
    Captured captured;
    {
        FdCapture out(STDOUT_FILENO, dir / (name + "-stdout.txt"));
        FdCapture err(STDERR_FILENO, dir / (name + "-stderr.txt"));
        work();
        captured.err = err.finish();
        captured.out = out.finish();
    }
    return captured;
}

// Sets an environment variable for the life of the scope, then puts back what was there.
class EnvironmentScope {
public:
    EnvironmentScope(const char* name, const std::string& value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old, had_ = true;
        ::setenv(name, value.c_str(), 1);
    }
    ~EnvironmentScope() {
        if (had_)
            ::setenv(name_, old_.c_str(), 1);
        else
            ::unsetenv(name_);
    }

private:
    const char* name_;
    std::string old_;
    bool had_ = false;
};

struct Heard {
    LogLevel level;
    std::string message;
};

// What a host does: a session (auto context, auto back end), the default scene, every algorithm with
// the reduction auto picks. A malformed calibration file makes auto warn, so every level is said.
void aHostsQueries(const LogCallback& log) {
    const fs::path calibration = synvis::testing::scratchDir() / "library-malformed-calibration.json";
    std::ofstream(calibration, std::ios::binary | std::ios::trunc) << "{ not a calibration";
    const EnvironmentScope scope("SYNVIS_CALIBRATION", calibration.string());
    SessionOptions options;
    options.log = log;
    Result<std::unique_ptr<Session>> session = Session::create(options);
    REQUIRE_MESSAGE(session.ok(), (session.ok() ? std::string() : session.error().message));
    const Scene scene = defaultScene(5.0f);
    REQUIRE((*session)->setScene(scene).ok());
    QueryOptions query;
    query.reduction = *parseReduction("auto");
    for (Algorithm algorithm : allAlgorithms()) {
        Result<QueryResult> result = (*session)->evaluate(scene.observers.front(), algorithm, query);
        REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
    }
}

// The figure's counts at eye_x 5 through `session`, whose scene is set already.
TargetResult figureCounts(Session& session, const Observer& eye) {
    Result<QueryResult> result = session.evaluate(eye, Algorithm::FalseColor);
    REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
    const TargetResult* figure = synvis::testing::findTarget(*result, "figure");
    REQUIRE(figure != nullptr);
    return *figure;
}

void checkSameCounts(const TargetResult& got, const TargetResult& kept) {
    INFO("figure: ", got.total, "/", got.visible, "/", got.hidden, " vs the kept scene's ", kept.total, "/",
         kept.visible, "/", kept.hidden, " (total/visible/hidden)");
    CHECK(got.total == kept.total);
    CHECK(got.visible == kept.visible);
    CHECK(got.hidden == kept.hidden);
    CHECK(got.status == kept.status);
}

}  // namespace

TEST_SUITE("library") {
    TEST_CASE("every target status: to_string and parseTargetStatus round-trip, and the JSON keeps the strings") {
        QueryResult result;
        result.observer = "eye";
        result.algorithm = "false-color";
        for (const auto& [status, text] : kStatuses) {
            const auto& status_text = text;  // clang 14 cannot capture structured bindings (CAPTURE's lambda)
            CAPTURE(status_text);
            CHECK(std::string(to_string(status)) == text);
            const std::optional<TargetStatus> parsed = parseTargetStatus(text);
            REQUIRE(parsed.has_value());
            CHECK(*parsed == status);
            TargetResult target;
            target.name = "target " + text;
            target.status = status;
            result.targets.push_back(target);
        }
        for (const char* unknown : {"", "OK", "visible", "not in view", "ok "}) {
            CAPTURE(unknown);
            CHECK_FALSE(parseTargetStatus(unknown).has_value());
        }
        const nlohmann::json j = nlohmann::json::parse(toJson(result));
        REQUIRE(j["targets"].size() == kStatuses.size());
        for (std::size_t i = 0; i < kStatuses.size(); ++i) {
            CHECK(j["targets"][i]["status"] == kStatuses[i].second);
            CHECK(synvis::testing::targetFromJson(j["targets"][i]).status == kStatuses[i].first);
        }
    }

    TEST_CASE("the README's library example is examples/first_query/first_query.cpp, verbatim") {
        const fs::path source = SYNVIS_SOURCE_DIR;
        const std::string readme = synvis::testing::readFile(source / "README.md");
        const std::string example = synvis::testing::readFile(source / "examples" / "first_query" / "first_query.cpp");
        REQUIRE_FALSE(readme.empty());
        REQUIRE_FALSE(example.empty());
        const std::vector<std::string> blocks = cppBlocks(readme);
        bool found = false;
        for (const std::string& block : blocks) found = found || block == example;
        INFO("README.md has ", blocks.size(), " ```cpp block(s); examples/first_query/first_query.cpp is:\n", example);
        CHECK(found);
    }
}

TEST_SUITE("library-gl") {
    TEST_CASE("a session without a log callback writes nothing to stdout or stderr; with one, the callback hears it all") {
        SKIP_WITHOUT_GL();  // also makes this process's first context, and whatever the driver says once
        std::vector<Heard> heard;
        const Captured with_callback = captureOutput("with-callback", [&] {
            aHostsQueries([&](LogLevel level, const std::string& message) { heard.push_back({level, message}); });
        });
        const Captured silent = captureOutput("without-callback", [&] { aHostsQueries(LogCallback()); });

        auto count = [&](LogLevel level) {
            int n = 0;
            for (const Heard& h : heard) n += h.level == level;
            return n;
        };
        CHECK(count(LogLevel::Info) >= 1);     // what was chosen
        CHECK(count(LogLevel::Debug) >= 3);    // the context, the back end and its choices
        CHECK(count(LogLevel::Warning) >= 1);  // the malformed calibration
        // Whatever appears on the descriptors is the driver's, and the driver says the same either way:
        // the run without a callback wrote no more than the run whose messages went to the callback...
        INFO("without a callback, stdout:\n", silent.out, "\nstderr:\n", silent.err);
        INFO("with one, stdout:\n", with_callback.out, "\nstderr:\n", with_callback.err);
        CHECK(silent.out == with_callback.out);
        CHECK(silent.err == with_callback.err);
        // ...and none of the library's messages is among it.
        for (const Heard& h : heard) {
            CAPTURE(h.message);
            CHECK(silent.out.find(h.message) == std::string::npos);
            CHECK(silent.err.find(h.message) == std::string::npos);
        }
        CHECK(silent.err.find("synvis") == std::string::npos);
        CHECK(silent.out.find("synvis") == std::string::npos);
    }

    TEST_CASE("setScene keeps the scene: one set from a temporary or a released pointer counts as one kept alive") {
        SKIP_WITHOUT_GL();
        const Scene kept = defaultScene(5.0f);
        const Observer eye = kept.observers.front();
        std::unique_ptr<Session> reference = synvis::testing::requireSession("egl", "auto");
        REQUIRE(reference->setScene(kept).ok());
        const TargetResult expected = figureCounts(*reference, eye);
        // The default scene at eye_x 5 hides part of the figure: counts that say something.
        CHECK(expected.total > 0);
        CHECK(expected.visible > 0);
        CHECK(expected.visible < expected.total);

        SUBCASE("a temporary") {
            std::unique_ptr<Session> session = synvis::testing::requireSession("egl", "auto");
            REQUIRE(session->setScene(defaultScene(5.0f)).ok());
            checkSameCounts(figureCounts(*session, eye), expected);
        }
        SUBCASE("a scene emptied and gone out of scope") {
            std::unique_ptr<Session> session = synvis::testing::requireSession("egl", "auto");
            {
                Scene scene = defaultScene(5.0f);
                REQUIRE(session->setScene(scene).ok());
                CHECK(session->scene() != &scene);  // a copy
                scene.objects.clear();
                scene.meshes.clear();
                scene.materials.clear();
            }
            REQUIRE(session->scene() != nullptr);
            CHECK(session->scene()->objects.size() == kept.objects.size());
            checkSameCounts(figureCounts(*session, eye), expected);
        }
        SUBCASE("a shared scene the caller lets go of") {
            std::unique_ptr<Session> session = synvis::testing::requireSession("egl", "auto");
            auto shared = std::make_shared<const Scene>(defaultScene(5.0f));
            const Scene* address = shared.get();
            REQUIRE(session->setScene(shared).ok());
            CHECK(session->scene() == address);  // shared, not copied
            CHECK(shared.use_count() >= 2);      // and held by the session
            shared.reset();
            checkSameCounts(figureCounts(*session, eye), expected);
        }
    }
}
