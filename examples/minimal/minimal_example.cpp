// The README's library example, compiled so that it stays true.
#include <iostream>

#include "core/default_scene.hpp"
#include "core/session.hpp"

int main() {
    auto session = synvis::Session::create({/*context*/ "auto", /*backend*/ "auto"});
    if (!session) { std::cerr << session.error().message << "\n"; return 3; }  // never aborts the host
    const synvis::Scene scene = synvis::defaultScene(/*eye_x=*/5.0f);  // or loadSceneFile("scene.json")
    if (auto s = (*session)->setScene(scene); !s) return 2;
    auto result = (*session)->evaluate(scene.observers[0], synvis::Algorithm::FalseColor);
    if (!result) { std::cerr << result.error().message << "\n"; return 1; }
    for (const synvis::TargetResult& t : result->targets)
        std::cout << t.name << ": " << t.visible << " of " << t.total << " pixels visible\n";
    return 0;
}
