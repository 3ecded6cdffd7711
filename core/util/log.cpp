#include <synvis/log.hpp>

namespace synvis {

const char* to_string(LogLevel level) {
    switch (level) {
        case LogLevel::Debug: return "debug";
        case LogLevel::Info: return "info";
        case LogLevel::Warning: return "warning";
    }
    return "?";
}

}  // namespace synvis
