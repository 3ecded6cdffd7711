#include "gl_api.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace synvis_demo::gl {

#define SYNVIS_DEMO_DEFINE(type, name) type name = nullptr;
SYNVIS_DEMO_GL_FUNCTIONS(SYNVIS_DEMO_DEFINE)
#undef SYNVIS_DEMO_DEFINE

PFNGLGENVERTEXARRAYSPROC GenVertexArrays = nullptr;
PFNGLBINDVERTEXARRAYPROC BindVertexArray = nullptr;
PFNGLDELETEVERTEXARRAYSPROC DeleteVertexArrays = nullptr;

std::string load() {
#define SYNVIS_DEMO_LOAD(type, name)                                                   \
    name = reinterpret_cast<type>(glfwGetProcAddress("gl" #name));                     \
    if (name == nullptr) return "gl" #name;
    SYNVIS_DEMO_GL_FUNCTIONS(SYNVIS_DEMO_LOAD)
#undef SYNVIS_DEMO_LOAD
    GenVertexArrays = reinterpret_cast<PFNGLGENVERTEXARRAYSPROC>(glfwGetProcAddress("glGenVertexArrays"));
    BindVertexArray = reinterpret_cast<PFNGLBINDVERTEXARRAYPROC>(glfwGetProcAddress("glBindVertexArray"));
    DeleteVertexArrays = reinterpret_cast<PFNGLDELETEVERTEXARRAYSPROC>(glfwGetProcAddress("glDeleteVertexArrays"));
    return {};
}

}  // namespace synvis_demo::gl
