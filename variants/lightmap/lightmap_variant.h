#pragma once
// The lightmap variants (lightmap_variant.cpp), for the registry: the bake alone, and the bake with
// per-pixel specular.
#include <memory>

#include "variants/variant.h"

namespace shadebench {
std::unique_ptr<Variant> make_lightmap_variant();
std::unique_ptr<Variant> make_lightmap_spec_variant();
}  // namespace shadebench
