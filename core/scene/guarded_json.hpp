// JSON text a user wrote (a scene file, a frames line) parsed with the guards every reader needs:
// a nesting bound before anything recurses (a line of 100,000 '[' would overflow the stack of any
// recursive reader or printer), the JSON path of a syntax error or a number past double, and
// repeated keys refused (nlohmann would keep the last silently).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include <synvis/status.hpp>

namespace synvis {

// `source` starts every message ("scene.json", "frames.jsonl:3"); `whole` names the top level in
// them ("(document)", "(line)"); `what` is what the text should be ("a scene", "a frames line").
Result<nlohmann::json> parseGuardedJson(const std::string& text, const std::string& source, const std::string& whole,
                                        const std::string& what);

}  // namespace synvis
