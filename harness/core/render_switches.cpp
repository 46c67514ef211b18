#include "harness/core/render_switches.h"

#include "harness/core/input_error.h"

namespace shadebench {

nlohmann::json RenderSwitchInfo::json_value(bool on) const {
  if (flag()) return on;
  return on ? on_value : off_value;
}

const std::vector<RenderSwitchInfo>& render_switch_table() {
#define SHADEBENCH_SWITCH_ROW(member, on, option, off_value, on_value, key, identity, help) \
  RenderSwitchInfo{&RenderSwitches::member, on, option, off_value, on_value, key, identity, help},
  static const std::vector<RenderSwitchInfo> table = {SHADEBENCH_RENDER_SWITCHES(SHADEBENCH_SWITCH_ROW)};
#undef SHADEBENCH_SWITCH_ROW
  return table;
}

nlohmann::json to_json(const RenderSwitches& switches) {
  nlohmann::json out = nlohmann::json::object();
  for (const RenderSwitchInfo& s : render_switch_table()) out[s.json_key] = s.json_value(switches.*s.member);
  return out;
}

std::string switch_usage(const RenderSwitchInfo& s) {
  if (!s.flag()) return std::string("--") + s.option + " " + s.off_value + "|" + s.on_value;
  return std::string(s.on_by_default ? "--no-" : "--") + s.option;
}

std::vector<std::string> render_switch_identity_keys() {
  std::vector<std::string> keys;
  for (const RenderSwitchInfo& s : render_switch_table())
    if (s.identity) keys.push_back(s.json_key);
  return keys;
}

bool parse_render_switch(const std::vector<std::string>& args, size_t& i, RenderSwitches& switches) {
  const std::string& a = args[i];
  for (const RenderSwitchInfo& s : render_switch_table()) {
    const std::string option = std::string("--") + s.option;
    if (s.flag() && (a == option || a == "--no-" + std::string(s.option))) {
      switches.*s.member = a == option;
      return true;
    }
    if (s.flag() || a != option) continue;
    if (i + 1 >= args.size()) throw InputError(option + ": missing value (" + s.off_value + " or " + s.on_value + ")");
    const std::string& v = args[++i];
    if (v != s.off_value && v != s.on_value)
      throw InputError(option + ": unknown value '" + v + "' (known: " + s.off_value + ", " + s.on_value + ")");
    switches.*s.member = v == s.on_value;
    return true;
  }
  return false;
}

}  // namespace shadebench
