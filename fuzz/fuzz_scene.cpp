// Scene-file text (JSON) into a Scene: whatever the bytes, a Scene or a BadInput error, never a crash,
// hang or leak. Relative mesh and texture paths resolve in the scene corpus's folder, so a seed can
// name the OBJ and image seeds beside it and the whole load (file checks, OBJ, texture) is reached.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <synvis/scene_file.hpp>

#include "fuzz/fuzz_limits.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const synvis::SceneLimits limits = synvis::fuzzing::smallLimits();
    const std::string text(reinterpret_cast<const char*>(data), size);
    synvis::Result<synvis::Scene> scene = synvis::parseSceneJson(text, SYNVIS_FUZZ_FILES_DIR, "fuzz.json", limits);
    // Anything that is not a scene must be bad input with a message, never another kind of failure.
    if (!scene && (scene.error().kind != synvis::ErrorKind::BadInput || scene.error().message.empty())) std::abort();
    return 0;
}
