#include "harness/core/json_text.h"

#include <algorithm>

#include "harness/core/input_error.h"

namespace shadebench {
namespace {
size_t line_at(const std::string& text, size_t offset) {
  return 1 + static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<long>(std::min(offset, text.size())), '\n'));
}

// Before parsing: the nesting depth outside strings, so that nothing deeper is ever built.
void check_depth(const std::string& text, const std::string& source) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError(source + ":" + std::to_string(line_at(text, i)) + ": JSON nested deeper than " +
                         std::to_string(kMaxJsonDepth) + " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}
}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  check_depth(text, source);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::string what = e.what();
    const auto at = what.find("parse error");
    throw InputError(source + ":" + std::to_string(line_at(text, e.byte)) + ": malformed JSON: " +
                     (at == std::string::npos ? what : what.substr(at)));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond double range (1e999): nlohmann names the token, not the position; find it.
    const std::string what = e.what();
    const auto q1 = what.find('\''), q2 = what.rfind('\'');
    const std::string token = q1 != std::string::npos && q2 > q1 ? what.substr(q1 + 1, q2 - q1 - 1) : "";
    const size_t at = token.empty() ? std::string::npos : text.find(token);
    throw InputError(source + ":" + std::to_string(at == std::string::npos ? 1 : line_at(text, at)) + ": number '" + token +
                     "' is not finite (beyond double range)");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": malformed JSON (" + std::string(e.what()) + ")");
  }
}

}  // namespace shadebench
