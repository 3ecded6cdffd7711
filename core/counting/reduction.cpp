#include <synvis/reduction.hpp>

#include <cstdlib>
#include <utility>

namespace synvis {

std::string Reduction::name() const {
    switch (kind) {
        case Kind::Auto: return "auto";
        case Kind::Cpu: return "cpu";
        case Kind::Occlusion: return "occlusion";
        case Kind::Compute: return "compute";
        case Kind::Mipmap: return "mipmap";
        case Kind::PingPong: return "pingpong:" + std::to_string(stop_size);
        case Kind::CopyReduce: return "copy-reduce:" + std::to_string(stop_size);
    }
    return "?";
}

std::optional<Reduction> parseReduction(const std::string& text) {
    Reduction r;
    if (text == "auto") return r;
    if (text == "cpu") {
        r.kind = Reduction::Kind::Cpu;
        return r;
    }
    for (const auto& [name, kind] : {std::pair<std::string, Reduction::Kind>{"occlusion", Reduction::Kind::Occlusion},
                                     {"compute", Reduction::Kind::Compute},
                                     {"mipmap", Reduction::Kind::Mipmap}})
        if (text == name) {
            r.kind = kind;
            return r;
        }
    std::string prefix;
    for (const auto& [name, kind] : {std::pair<std::string, Reduction::Kind>{"pingpong", Reduction::Kind::PingPong},
                                     {"copy-reduce", Reduction::Kind::CopyReduce}})
        if (text.rfind(name, 0) == 0) prefix = name, r.kind = kind;
    if (prefix.empty()) return std::nullopt;
    if (text.size() == prefix.size()) return r;
    if (text[prefix.size()] != ':' || text.size() == prefix.size() + 1) return std::nullopt;
    const std::string digits = text.substr(prefix.size() + 1);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 6) return std::nullopt;
    r.stop_size = std::atoi(digits.c_str());
    if (r.stop_size < 1) return std::nullopt;
    return r;
}

}  // namespace synvis
