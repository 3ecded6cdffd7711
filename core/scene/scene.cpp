#include <synvis/scene.hpp>

#include <algorithm>

namespace synvis {

std::vector<std::uint8_t> Image::bottomUpRows() const {
    std::vector<std::uint8_t> out(rgba.size());
    const std::size_t row = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(rgba.begin() + std::ptrdiff_t(std::size_t(height - 1 - y) * row), row,
                    out.begin() + std::ptrdiff_t(std::size_t(y) * row));
    return out;
}

std::vector<int> Scene::targetIndices() const {
    std::vector<int> out;
    for (int i = 0; i < int(objects.size()); ++i)
        if (objects[i].target) out.push_back(i);
    return out;
}

const Observer* Scene::findObserver(const std::string& name) const {
    for (const Observer& o : observers)
        if (o.name == name) return &o;
    return nullptr;
}

}  // namespace synvis
