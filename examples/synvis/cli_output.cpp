#include "examples/synvis/cli_output.hpp"

#include <iostream>
#include <memory>
#include <streambuf>

#include <unistd.h>

namespace synvis::cli {
namespace {

// An unbuffered-enough stream buffer over a file descriptor: results are written as they come.
class FdBuffer : public std::streambuf {
public:
    explicit FdBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
    ~FdBuffer() override { sync(); }

protected:
    int_type overflow(int_type c) override {
        if (sync() != 0) return traits_type::eof();
        if (c != traits_type::eof()) {
            *pptr() = char(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override {
        const char* p = pbase();
        while (p < pptr()) {
            const ssize_t n = ::write(fd_, p, std::size_t(pptr() - p));
            if (n <= 0) return -1;
            p += n;
        }
        setp(buffer_, buffer_ + sizeof buffer_);
        return 0;
    }

private:
    int fd_;
    char buffer_[4096];
};

std::unique_ptr<FdBuffer> g_buffer;
std::unique_ptr<std::ostream> g_stream;

}  // namespace

void keepStdoutForResults() {
    if (g_stream) return;
    std::cout.flush();
    const int results_fd = ::dup(STDOUT_FILENO);
    if (results_fd < 0) return;  // stdout closed: nothing to protect
    if (::dup2(STDERR_FILENO, STDOUT_FILENO) < 0) {
        ::close(results_fd);
        return;
    }
    g_buffer = std::make_unique<FdBuffer>(results_fd);
    g_stream = std::make_unique<std::ostream>(g_buffer.get());
}

std::ostream& resultOutput() { return g_stream ? *g_stream : std::cout; }

}  // namespace synvis::cli
