#include "core/util/json_reader.hpp"

namespace synvis {

std::string jsonMember(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
}

std::string jsonElement(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

}  // namespace synvis
