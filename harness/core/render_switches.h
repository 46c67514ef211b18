#pragma once
// The render switches: run-wide choices of how every case is drawn that leave the set of cases alone
// (docs/design.md, Render switches). Each is declared once, as a row of SHADEBENCH_RENDER_SWITCHES; the
// struct below, `run`'s options and their help, meta.json's config and compare's identity keys are all
// generated from that row, so that a new switch is one row plus the code that obeys it.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

// X(member, on by default, option, off value, on value, meta.json key, identity, help)
//   A flag (no values): `--no-OPTION` turns it off, `--OPTION` on; meta.json holds true or false.
//   A choice: `--OPTION OFF|ON`; meta.json holds the value's name.
//   identity: whether it changes what a case computes or draws, so that compare refuses runs that differ
//   in it (a switch that only changes what set-up costs is not).
//   help: for a flag, what its other spelling does (`--no-OPTION` for one on by default, `--OPTION` for
//   one off by default); for a choice, what it chooses.
#define SHADEBENCH_RENDER_SWITCHES(X)                                                                                                  \
  X(camera_relative, true, "camera-relative", "", "", "camera_relative", true,                                                         \
    "world positions on the GPU (the old path; a scene far from the origin breaks)")                                                   \
  X(all_guards, false, "guards", "auto", "all", "guards", true,                                                                        \
    "trap guards: those the scene can reach (auto), or all of them (results.csv guards)")                                              \
  X(lightmap_float32, false, "lightmap-format", "rgba16f", "rgba32f", "lightmap_format", true, "how the lightmap is stored")           \
  X(program_cache, true, "program-cache", "", "", "program_cache", false,                                                              \
    "every case compiles its own programs (default: one per distinct source)")                                                         \
  X(cull_lights, true, "cull", "", "", "light_culling", true,                                                                          \
    "every light evaluated for every object (default: only the lights that reach it, under uniform; lights_shaded_avg says how many)") \
  X(frustum_cull, true, "frustum-cull", "", "", "frustum_culling", true, "every object drawn (default: those whose bounds meet the view)")

namespace shadebench {

struct RenderSwitches {
#define SHADEBENCH_SWITCH_MEMBER(member, on, ...) bool member = on;
  SHADEBENCH_RENDER_SWITCHES(SHADEBENCH_SWITCH_MEMBER)
#undef SHADEBENCH_SWITCH_MEMBER
};

// One row of the table, as data.
struct RenderSwitchInfo {
  bool RenderSwitches::*member;
  bool on_by_default;
  const char* option;     // without the leading "--"
  const char* off_value;  // a choice's two values; both empty for a flag
  const char* on_value;
  const char* json_key;
  bool identity;
  const char* help;
  bool flag() const { return *off_value == '\0'; }
  nlohmann::json json_value(bool on) const;  // true/false for a flag, the value's name for a choice
};
const std::vector<RenderSwitchInfo>& render_switch_table();

// {json_key: value} for every switch: meta.json's config holds them beside the sweep's other settings.
nlohmann::json to_json(const RenderSwitches& switches);
// How `run --help` names it: `--no-OPTION` (a flag on by default), `--OPTION` (a flag off by default) or
// `--OPTION OFF|ON` (a choice).
std::string switch_usage(const RenderSwitchInfo& s);
// The meta.json keys of the switches that change what a case computes: compare's identity keys.
std::vector<std::string> render_switch_identity_keys();
// When args[i] is a switch's option (--no-OPTION, --OPTION, or --OPTION VALUE for a choice), sets it,
// advances i past its value and returns true; false when it is no switch's. Throws InputError naming the
// option and the value.
bool parse_render_switch(const std::vector<std::string>& args, size_t& i, RenderSwitches& switches);

}  // namespace shadebench
