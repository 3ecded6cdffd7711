#include "core/scene/guarded_json.hpp"

#include <functional>
#include <set>
#include <vector>

#include "core/scene/input_limits.hpp"
#include "core/util/json_reader.hpp"

namespace synvis {
namespace {

using json = nlohmann::json;

// nlohmann keeps the last of two equal keys silently and reports no JSON path on number overflow;
// this parse callback tracks the path of the value being read and notes the first repeated key.
class PathTracker {
public:
    bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
        switch (event) {
            case json::parse_event_t::object_start:
            case json::parse_event_t::array_start:
                frames_.push_back({event == json::parse_event_t::array_start, currentPath(), "", 0, {}});
                break;
            case json::parse_event_t::key: {
                Frame& top = frames_.back();
                top.key = parsed.get<std::string>();
                if (!top.keys.insert(top.key).second && duplicate_.empty())
                    duplicate_ = jsonMember(top.path, top.key);
                break;
            }
            case json::parse_event_t::object_end:
            case json::parse_event_t::array_end:
                frames_.pop_back();
                elementDone();
                break;
            case json::parse_event_t::value: elementDone(); break;
        }
        return true;
    }

    // The path of the value being read now ("" for the document itself).
    std::string currentPath() const {
        if (frames_.empty()) return "";
        const Frame& top = frames_.back();
        return top.is_array ? jsonElement(top.path, top.index) : jsonMember(top.path, top.key);
    }
    const std::string& duplicateKeyPath() const { return duplicate_; }

private:
    struct Frame {
        bool is_array;
        std::string path;
        std::string key;
        std::size_t index;
        std::set<std::string> keys;
    };
    void elementDone() {
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    }
    std::vector<Frame> frames_;
    std::string duplicate_;
};

// The message after nlohmann's "[json.exception.parse_error.101] parse error at " prefix.
std::string jsonErrorText(const json::exception& e) {
    std::string text = e.what();
    const std::size_t bracket = text.find("] ");
    if (text.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos)
        text = text.substr(bracket + 2);
    const std::string at = "parse error at ";
    if (text.rfind(at, 0) == 0) text = text.substr(at.size());
    return text;
}

}  // namespace

Result<json> parseGuardedJson(const std::string& text, const std::string& source, const std::string& whole,
                              const std::string& what) {
    if (const int depth = jsonNestingDepth(text); depth > kMaxJsonNesting)
        return badInput(source + ": " + whole + ": arrays and objects nest " + std::to_string(depth) + " deep; " + what +
                        " nests at most " + std::to_string(kMaxJsonNesting) + " deep");
    PathTracker tracker;
    json root;
    try {
        root = json::parse(text, std::ref(tracker));
    } catch (const json::parse_error& e) {
        const std::string path = tracker.currentPath();
        return badInput(source + ": " + (path.empty() ? whole : path) + ": expected valid JSON: " + jsonErrorText(e));
    } catch (const json::exception& e) {  // e.g. out_of_range 406: "number overflow parsing '1e999'"
        const std::string path = tracker.currentPath();
        return badInput(source + ": " + (path.empty() ? whole : path) + ": expected a finite number: " + jsonErrorText(e));
    }
    if (!tracker.duplicateKeyPath().empty())
        return badInput(source + ": " + tracker.duplicateKeyPath() +
                        ": duplicate key (expected each key at most once in an object)");
    return root;
}

}  // namespace synvis
