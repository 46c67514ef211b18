#version 450 core
// For per-vertex variants: the fragment stage only writes the interpolated colour.
#include "output.glsl"
in vec3 v_color;
flat in uint v_object;
void main() { WRITE_OUTPUTS(v_color, v_object); }
