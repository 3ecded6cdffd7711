// How the library tells its host what it chose and why: a callback with a level. The library itself
// writes nothing to stdout or stderr; a host that installs no callback hears nothing.
#pragma once
#include <functional>
#include <string>

namespace synvis {

enum class LogLevel {
    Debug,    // every choice and its reason (which context providers were tried, what each said)
    Info,     // what was chosen, in one line ("fbo-mrt on egl: llvmpipe, GL 4.5")
    Warning,  // something the scene asked for and did not get ("only the first shadowing light casts")
};

const char* to_string(LogLevel level);  // "debug", "info", "warning"

using LogCallback = std::function<void(LogLevel level, const std::string& message)>;

}  // namespace synvis
