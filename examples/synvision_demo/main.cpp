// synvision-demo: the SynVision window (docs/guide/demo.md).
#include "demo_app.hpp"
#include "demo_options.hpp"

int main(int argc, char** argv) {
    int exit_code = 0;
    const auto options = synvis_demo::parseDemoOptions(argc, argv, exit_code);
    if (!options) return exit_code;
    return synvis_demo::runDemo(*options);
}
