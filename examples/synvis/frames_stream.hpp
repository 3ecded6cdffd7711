// The lines of a `synvis batch` frames stream, read as they arrive and each within a bound.
//
// A frames source is a file or `-` (standard input, which may be a pipe another program writes
// step by step). Each line is handed over as soon as its newline has arrived, so a simulation can
// feed steps live; a line longer than kMaxFrameLineBytes, or input with no newline within that
// many bytes (`/dev/zero`), is refused after reading at most that many bytes, so the memory a
// batch holds for its input stays bounded whatever it is given (docs/design.md, "Frames lines").
#pragma once
#include <cstddef>
#include <string>

namespace synvis::cli {

// 16 MiB: a frames line moves entities and observers, and even ten thousand entities with full
// transforms fit in a small fraction of it.
inline constexpr std::size_t kMaxFrameLineBytes = std::size_t{16} << 20;

class FramesStream {
public:
    enum class Next { line, end, too_long, read_failed };

    // "-" is standard input. `max_line_bytes` is for tests; the command uses the default.
    explicit FramesStream(const std::string& path, std::size_t max_line_bytes = kMaxFrameLineBytes);
    ~FramesStream();
    FramesStream(const FramesStream&) = delete;
    FramesStream& operator=(const FramesStream&) = delete;

    bool isOpen() const { return fd_ >= 0; }
    // What messages call the source: the path, or "stdin".
    const std::string& name() const { return name_; }
    std::size_t maxLineBytes() const { return max_line_bytes_; }
    // The next line, without its newline; a last line without one counts as a line.
    Next next(std::string& line);

private:
    bool fill();  // reads what is available into buffer_; false at end of input or on error

    int fd_ = -1;
    bool owns_fd_ = false;
    bool failed_ = false;
    std::string name_;
    std::size_t max_line_bytes_;
    std::string buffer_;     // bytes read and not yet handed out
    std::size_t begin_ = 0;  // where the unhanded bytes start in buffer_
};

}  // namespace synvis::cli
