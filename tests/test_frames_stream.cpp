// The frames stream of `synvis batch`: lines handed over as they arrive (a pipe another program
// writes step by step, `--frames -`), a bound on one line that input without newlines cannot pass,
// and the command's answer to both: every step before an over-long line kept, exit 2 naming the bound.
#include <doctest/doctest.h>

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "examples/synvis/frames_stream.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"

using synvis::cli::FramesStream;
using synvis::cli::kMaxFrameLineBytes;
using synvis::testing::CliRun;
using synvis::testing::runCli;
using synvis::testing::shellQuoted;

namespace {

const std::string kPatrol = SYNVIS_SOURCE_DIR "/docs/scenes/patrol.json";
const std::string kPatrolFrames = SYNVIS_SOURCE_DIR "/docs/scenes/patrol-frames.jsonl";

std::string writeScratch(const std::string& name, const std::string& text) {
    const std::filesystem::path path = synvis::testing::scratchDir() / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

std::vector<std::string> nonBlankLines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.find_first_not_of(" \t\r") != std::string::npos) out.push_back(line);
    return out;
}

// A child process with pipes to its stdin and from its stdout.
struct Child {
    pid_t pid = -1;
    int to_child = -1, from_child = -1;
};

Child spawnShell(const std::string& command) {
    int in[2], out[2];
    REQUIRE(::pipe(in) == 0);
    REQUIRE(::pipe(out) == 0);
    Child child;
    child.pid = ::fork();
    REQUIRE(child.pid >= 0);
    if (child.pid == 0) {
        ::dup2(in[0], STDIN_FILENO);
        ::dup2(out[1], STDOUT_FILENO);
        ::close(in[0]), ::close(in[1]), ::close(out[0]), ::close(out[1]);
        ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    child.to_child = in[1];
    child.from_child = out[0];
    return child;
}

// Reads from `fd` until `count` newlines have arrived, or `timeout_ms` passes with nothing new
// (a stream that waited for the end of its input would never answer a line before it).
std::string readLines(int fd, int count, int timeout_ms) {
    std::string text;
    for (int seen = 0; seen < count;) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, timeout_ms) <= 0) break;
        char c;
        if (::read(fd, &c, 1) != 1) break;
        text += c;
        if (c == '\n') ++seen;
    }
    return text;
}

struct Waited {
    int exit_code = -1;
    long peak_rss_kib = 0;  // the child's and its descendants' largest resident set
};

Waited waitFor(pid_t pid) {
    int status = 0;
    rusage usage{};
    REQUIRE(::wait4(pid, &status, 0, &usage) == pid);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), usage.ru_maxrss};
}

}  // namespace

TEST_SUITE("batch") {
    TEST_CASE("a frames stream hands over each line, a last line without newline, and refuses one past its bound") {
        const std::string path = writeScratch("stream.jsonl", "{\"step\": 1}\n\n{\"step\": 2}\r\n{\"step\": 3}");
        FramesStream stream(path);
        REQUIRE(stream.isOpen());
        std::string line;
        REQUIRE(stream.next(line) == FramesStream::Next::line);
        CHECK(line == "{\"step\": 1}");
        REQUIRE(stream.next(line) == FramesStream::Next::line);
        CHECK(line.empty());
        REQUIRE(stream.next(line) == FramesStream::Next::line);
        CHECK(line == "{\"step\": 2}\r");  // the parser treats \r as white space
        REQUIRE(stream.next(line) == FramesStream::Next::line);
        CHECK(line == "{\"step\": 3}");
        CHECK(stream.next(line) == FramesStream::Next::end);

        // A bound of 8 bytes: a line of 8 passes, one of 9 does not, nor 9 bytes with no newline.
        const std::string bounded = writeScratch("bounded.jsonl", "12345678\n123456789\n");
        FramesStream small(bounded, 8);
        REQUIRE(small.next(line) == FramesStream::Next::line);
        CHECK(line == "12345678");
        CHECK(small.next(line) == FramesStream::Next::too_long);
        FramesStream no_newline(writeScratch("no-newline.jsonl", "123456789"), 8);
        CHECK(no_newline.next(line) == FramesStream::Next::too_long);

        CHECK_FALSE(FramesStream("/nonexistent/frames.jsonl").isOpen());
        CHECK(FramesStream("-").name() == "stdin");
    }

    TEST_CASE("a frames stream answers a line as soon as it arrives on a pipe, before the writer is done") {
        int fds[2];
        REQUIRE(::pipe(fds) == 0);
        REQUIRE(::dup2(fds[0], 100) == 100);  // read it as a path, the way the command opens files
        FramesStream stream("/proc/self/fd/100");
        ::close(100);
        ::close(fds[0]);
        REQUIRE(stream.isOpen());
        REQUIRE(::write(fds[1], "{\"step\": 0}\n{\"st", 16) == 16);
        std::string line;
        REQUIRE(stream.next(line) == FramesStream::Next::line);  // would block here if it read to the end
        CHECK(line == "{\"step\": 0}");
        REQUIRE(::write(fds[1], "ep\": 1}\n", 8) == 8);
        REQUIRE(stream.next(line) == FramesStream::Next::line);
        CHECK(line == "{\"step\": 1}");
        ::close(fds[1]);
        CHECK(stream.next(line) == FramesStream::Next::end);
    }

    TEST_CASE("input with no newline is refused once it passes the bound, holding about the bound in memory") {
        FramesStream zeros("/dev/zero");
        REQUIRE(zeros.isOpen());
        std::string line;
        CHECK(zeros.next(line) == FramesStream::Next::too_long);
        CHECK(line.empty());
        CHECK(zeros.maxLineBytes() == kMaxFrameLineBytes);
    }
}

TEST_SUITE("batch-cli") {
    TEST_CASE("--frames - reads standard input step by step and writes what --frames FILE writes") {
        SKIP_WITHOUT_CONTEXT("egl");
        const std::string command = shellQuoted(SYNVIS_CLI_PATH) + " batch " + shellQuoted(kPatrol) +
                                    " --frames - --context egl --no-timing --seed 3";
        const CliRun from_file = runCli("batch " + shellQuoted(kPatrol) + " --frames " + shellQuoted(kPatrolFrames) +
                                        " --context egl --no-timing --seed 3");
        REQUIRE(from_file.exit_code == 0);
        const std::vector<std::string> frames = nonBlankLines(synvis::testing::readFile(kPatrolFrames));
        const std::vector<std::string> expected = nonBlankLines(from_file.out);
        REQUIRE(frames.size() >= 2);
        REQUIRE(expected.size() % frames.size() == 0);
        const int per_step = static_cast<int>(expected.size() / frames.size());

        // One line in, that step's results out, while stdin stays open: then the next line.
        Child child = spawnShell(command);
        std::string streamed;
        for (const std::string& frame : frames) {
            const std::string with_newline = frame + "\n";
            REQUIRE(::write(child.to_child, with_newline.data(), with_newline.size()) ==
                    static_cast<ssize_t>(with_newline.size()));
            const std::string step = readLines(child.from_child, per_step, 60000);
            INFO("step written: ", frame);
            REQUIRE_MESSAGE(nonBlankLines(step).size() == static_cast<std::size_t>(per_step),
                            "the step's results did not come while standard input stayed open");
            streamed += step;
        }
        ::close(child.to_child);
        streamed += readLines(child.from_child, 1 << 20, 60000);
        ::close(child.from_child);
        CHECK(waitFor(child.pid).exit_code == 0);
        CHECK(nonBlankLines(streamed) == expected);
    }

    TEST_CASE("a frames line past 16 MiB, or no newline at all, is exit 2 naming the bound, the steps before it kept") {
        SKIP_WITHOUT_CONTEXT("egl");
        const std::vector<std::string> frames = nonBlankLines(synvis::testing::readFile(kPatrolFrames));
        REQUIRE(frames.size() >= 2);
        // Two good steps, then one line of 17 MiB (a JSON string, so only its length is wrong).
        const std::string long_line = "{\"step\": 9, \"pad\": \"" + std::string(17u << 20, 'x') + "\"}";
        const std::string path = writeScratch("long-line.jsonl", frames[0] + "\n" + frames[1] + "\n" + long_line + "\n");
        const std::string output = (synvis::testing::scratchDir() / "long-line-out.jsonl").string();
        const CliRun run = runCli("batch " + shellQuoted(kPatrol) + " --frames " + shellQuoted(path) +
                                  " --context egl --no-timing --output " + shellQuoted(output));
        CHECK(run.exit_code == 2);
        CHECK(run.err.find(":3: a frames line is longer than 16 MiB (16777216 bytes)") != std::string::npos);
        const std::vector<std::string> kept = nonBlankLines(synvis::testing::readFile(output));
        REQUIRE_FALSE(kept.empty());
        CHECK(nlohmann::json::parse(kept.back()).at("step") == 1);  // both steps before it are on disk

        // /dev/zero never ends a line: refused after the bound, with memory near the bound, not growing.
        Child zeros = spawnShell(shellQuoted(SYNVIS_CLI_PATH) + " batch " + shellQuoted(kPatrol) +
                                 " --frames /dev/zero --context egl 2>" +
                                 shellQuoted((synvis::testing::scratchDir() / "zeros-err.txt").string()));
        ::close(zeros.to_child);
        readLines(zeros.from_child, 1 << 20, 120000);
        ::close(zeros.from_child);
        const Waited waited = waitFor(zeros.pid);
        CHECK(waited.exit_code == 2);
        const std::string err = synvis::testing::readFile(synvis::testing::scratchDir() / "zeros-err.txt");
        CHECK(err.find("/dev/zero:1: a frames line is longer than 16 MiB") != std::string::npos);
        INFO("peak resident set: ", waited.peak_rss_kib, " KiB");
        CHECK(waited.peak_rss_kib < 400 * 1024);
    }
}
