#pragma once
// JSON from a file, parsed with a nesting limit (a scene nested 100,000 deep would exhaust the stack of
// any recursive walk) and errors that name the source and line.
#include <string>

#include <nlohmann/json.hpp>

namespace shadebench {

constexpr int kMaxJsonDepth = 64;  // a scene file needs 5 levels, meta.json 4

// Throws InputError "SOURCE:LINE: ..." for malformed JSON, numbers beyond double range, or nesting
// deeper than kMaxJsonDepth.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

}  // namespace shadebench
