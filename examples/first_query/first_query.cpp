// The README's library example: CI builds it against an installed synvis and as a sub-directory.
#include <iostream>

#include <synvis/synvis.hpp>

int main() {
    synvis::SessionOptions options;  // context and back end "auto": the first that works here
    options.log = [](synvis::LogLevel level, const std::string& message) {
        if (level != synvis::LogLevel::Debug) std::cerr << "synvis: " << message << "\n";
    };
    auto session = synvis::Session::create(options);
    if (!session) { std::cerr << session.error().message << "\n"; return 3; }  // never aborts the host
    synvis::Scene scene = synvis::defaultScene(/*eye_x=*/5.0f);  // or synvis::loadSceneFile("scene.json")
    if (auto uploaded = (*session)->setScene(scene); !uploaded) { std::cerr << uploaded.error().message << "\n"; return 2; }
    auto result = (*session)->evaluate(scene.observers[0], synvis::Algorithm::FalseColor);
    if (!result) { std::cerr << result.error().message << "\n"; return 1; }
    for (const synvis::TargetResult& t : result->targets)
        std::cout << t.name << ": " << t.visible << " of " << t.total << " pixels visible ("
                  << synvis::to_string(t.status) << ")\n";
    return 0;
}
