// Texture coordinates pass through only when the scene has an albedo texture.
#ifdef HAS_ALBEDO
layout(location = 2) in vec2 a_uv;
out vec2 v_uv;
#define PASS_UV() v_uv = a_uv
#else
#define PASS_UV()
#endif
