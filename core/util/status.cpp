#include <synvis/status.hpp>

namespace synvis {

int exitCodeFor(ErrorKind kind) {
    switch (kind) {
        case ErrorKind::BadInput: return 2;
        case ErrorKind::Unavailable: return 3;
        default: return 1;
    }
}

}  // namespace synvis
