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
    return exitCodeFor(error.kind);
}

}  // namespace synvis::cli
