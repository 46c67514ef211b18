#include "harness/core/json_text.h"

#include <algorithm>
#include <cstring>
#include <vector>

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
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError(source + ":" + std::to_string(line_at(text, i)) + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}
// Where in the document a parse stopped: the path of the field being read ("lights.list[2].position"),
// found by reading the text up to there with a SAX handler that keeps the path.
class PathTracker : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array)
        p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty())
        p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }
  bool null() override { return done(); }
  bool boolean(bool) override { return done(); }
  bool number_integer(number_integer_t) override { return done(); }
  bool number_unsigned(number_unsigned_t) override { return done(); }
  bool number_float(number_float_t, const string_t&) override { return done(); }
  bool string(string_t&) override { return done(); }
  bool binary(binary_t&) override { return done(); }
  bool start_object(std::size_t) override {
    frames_.push_back({false, "", 0});
    return true;
  }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return done();
  }
  bool start_array(std::size_t) override {
    frames_.push_back({true, "", 0});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return done();
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  struct Frame {
    bool array;
    std::string key;
    size_t index;
  };
  bool done() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  std::vector<Frame> frames_;
};

std::string field_at(const std::string& text, size_t byte) {
  PathTracker tracker;
  nlohmann::json::sax_parse(text.substr(0, std::min(text.size(), byte > 0 ? byte - 1 : 0)), &tracker);
  const std::string path = tracker.path();
  return path.empty() ? "" : "field '" + path + "': ";
}

// JSON has no NaN or infinity literals; say so rather than "syntax error".
std::string non_number_token(const std::string& text, size_t byte) {
  const size_t at = byte > 0 ? byte - 1 : 0;
  if (at >= text.size()) return "";
  for (const char* t : {"NaN", "nan", "-NaN", "Infinity", "-Infinity", "inf", "-inf"})
    if (text.compare(at, std::strlen(t), t) == 0 || (at > 0 && text.compare(at - 1, std::strlen(t), t) == 0))
      return std::string("'") + t + "' is not a number (JSON has no NaN or infinity)";
  return "";
}
}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  check_depth(text, source);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::string what = e.what();
    const auto at = what.find("parse error");
    const std::string token = non_number_token(text, e.byte);
    throw InputError(source + ":" + std::to_string(line_at(text, e.byte)) + ": " + field_at(text, e.byte) + "malformed JSON: " +
                     (!token.empty()            ? token
                      : at == std::string::npos ? what
                                                : what.substr(at)));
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
