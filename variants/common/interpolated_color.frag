#version 450 core
// For per-vertex variants: the fragment stage only writes the interpolated colour.
#include "output.glsl"
#include "object_frag.glsl"
in vec3 v_color;
void main() { WRITE_OUTPUTS(v_color, OBJECT_INDEX); }
