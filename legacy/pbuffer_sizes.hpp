// The pbuffer size checks of the egl-pbuffer and glx providers, with the same messages for both.
// `api` is "EGL" or "GLX": it names the limit (EGL_MAX_PBUFFER_WIDTH/HEIGHT, GLX_...).
#pragma once
#include <string>

#include <synvis/status.hpp>

namespace synvis::context_detail {

inline std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

// The size asked for at creation, before any display is opened.
inline Status checkRequestedPbufferSize(const char* provider, int width, int height) {
    if (width > 0 && height > 0) return {};
    return badInput(std::string(provider) + ": pbuffer size " + sizeText(width, height) +
                    " is invalid; width and height must be positive");
}

// The size asked for at creation, against the chosen config's maximum.
inline Status checkPbufferMaximum(const char* provider, const char* api, int width, int height, int max_width,
                                  int max_height) {
    if (width <= max_width && height <= max_height) return {};
    return badInput(std::string(provider) + ": a " + sizeText(width, height) + " pbuffer is larger than this " +
                    api + " allows (" + sizeText(max_width, max_height) + ", " + api +
                    "_MAX_PBUFFER_WIDTH/HEIGHT)");
}

// A resize: positive and within the config's maximum.
inline Status checkPbufferResize(const char* provider, const char* api, int width, int height, int max_width,
                                 int max_height) {
    if (width > 0 && height > 0 && width <= max_width && height <= max_height) return {};
    return badInput(std::string(provider) + ": cannot resize the pbuffer to " + sizeText(width, height) +
                    "; each side must be positive and at most " + sizeText(max_width, max_height) + " (" + api +
                    "_MAX_PBUFFER_WIDTH/HEIGHT)");
}

}  // namespace synvis::context_detail
