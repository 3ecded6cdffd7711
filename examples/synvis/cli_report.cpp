#include "examples/synvis/cli_report.hpp"

#include <iostream>
#include <sstream>

namespace synvis::cli {

void printMessage(const std::string& message) {
    // Multi-line messages (one line per context provider, say) keep the prefix on every line,
    // so a log filtered on "synvis: " still shows all of them.
    std::istringstream lines(message.empty() ? std::string("(no message)") : message);
    std::string line;
    while (std::getline(lines, line)) std::cerr << "synvis: " << line << "\n";
    std::cerr.flush();
}

int reportError(const Error& error) {
    printMessage(error.message);
    // The library speaks of its own options; here they have names a user can type.
    if (error.kind == ErrorKind::Unavailable)
        printMessage("hint: `synvis info` shows what works here; --context, --backend and --reduction choose "
                     "another, and -v says why each was taken");
    return exitCodeFor(error.kind);
}

LogCallback logToStderr(bool verbose) {
    return [verbose](LogLevel level, const std::string& message) {
        if (level == LogLevel::Debug && !verbose) return;
        printMessage(level == LogLevel::Warning ? "warning: " + message : message);
    };
}

}  // namespace synvis::cli
