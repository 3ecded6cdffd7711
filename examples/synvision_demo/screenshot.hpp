// The window as a PNG: the back buffer read right after the frame is drawn (before the swap, when
// its content is still defined), rows flipped to the file's top-down order.
#pragma once
#include <string>

namespace synvis_demo {

std::string saveScreenshot(const std::string& path, int width, int height);  // empty on success

}  // namespace synvis_demo
