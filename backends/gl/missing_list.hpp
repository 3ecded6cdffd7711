// What a back end's probe finds missing on a context, collected one need at a time for the
// message that says why the back end cannot run ("rtt-copy needs GLSL 1.10, ARB_depth_texture; ...").
#pragma once
#include <string>

namespace synvis::gl {

class MissingList {
public:
    void need(bool have, const std::string& what) {
        if (!have) text_ += (text_.empty() ? "" : ", ") + what;
    }
    bool empty() const { return text_.empty(); }
    const std::string& text() const { return text_; }  // comma-separated

private:
    std::string text_;
};

}  // namespace synvis::gl
