#include "examples/synvis/frames_stream.hpp"

#include <cerrno>
#include <fcntl.h>
#include <unistd.h>

namespace synvis::cli {

FramesStream::FramesStream(const std::string& path, std::size_t max_line_bytes)
    : name_(path == "-" ? "stdin" : path), max_line_bytes_(max_line_bytes) {
    if (path == "-") {
        fd_ = STDIN_FILENO;
    } else {
        fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        owns_fd_ = fd_ >= 0;
    }
}

FramesStream::~FramesStream() {
    if (owns_fd_) ::close(fd_);
}

bool FramesStream::fill() {
    // read() returns what a pipe holds now, so a step is handled as soon as its line is whole.
    char chunk[1 << 16];
    for (;;) {
        const ssize_t got = ::read(fd_, chunk, sizeof chunk);
        if (got > 0) {
            buffer_.append(chunk, static_cast<std::size_t>(got));
            return true;
        }
        if (got == 0) return false;
        if (errno == EINTR) continue;
        failed_ = true;
        return false;
    }
}

FramesStream::Next FramesStream::next(std::string& line) {
    std::size_t searched = begin_;
    for (;;) {
        const std::size_t newline = buffer_.find('\n', searched);
        if (newline != std::string::npos && newline - begin_ <= max_line_bytes_) {
            line.assign(buffer_, begin_, newline - begin_);
            begin_ = newline + 1;
            return Next::line;
        }
        if (buffer_.size() - begin_ > max_line_bytes_) return Next::too_long;
        searched = buffer_.size();
        // Drop what was handed out before reading more, so the buffer holds one line at most.
        if (begin_ > 0) {
            buffer_.erase(0, begin_);
            searched -= begin_;
            begin_ = 0;
        }
        if (!fill()) {
            if (failed_) return Next::read_failed;
            if (buffer_.size() == begin_) return Next::end;
            line.assign(buffer_, begin_, std::string::npos);
            begin_ = buffer_.size();
            return Next::line;
        }
    }
}

}  // namespace synvis::cli
