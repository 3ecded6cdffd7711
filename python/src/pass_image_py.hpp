// A pass picture as Python holds it: the library's PassImage with its pixels shared, so every
// numpy array of it is a view of the one buffer.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common.hpp"

namespace synvis_py {

struct PassImagePy {
    std::string what, observer, algorithm;
    int width = 0, height = 0;
    std::shared_ptr<std::vector<std::uint8_t>> rgba;  // rows bottom-up, as the library hands them

    py::array array() const;  // (height, width, 4) uint8, rows top-down, over rgba without a copy
};

}  // namespace synvis_py
