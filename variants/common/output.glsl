// Fragment outputs: colour always; the object id (1-based, 0 = background) only in the scored pass.
layout(location = 0) out vec4 o_color;
#ifdef WRITE_OBJECT_ID
layout(location = 1) out int o_object_id;
#define WRITE_OUTPUTS(color, object) o_color = vec4(color, 1.0); o_object_id = int(object) + 1
#else
#define WRITE_OUTPUTS(color, object) o_color = vec4(color, 1.0)
#endif
