// The object index of a vertex: an attribute (and a flat varying) only when the scene has several
// objects; a single-object scene compiles it away (a feature the case does not need costs nothing).
#if NUM_OBJECTS > 1
layout(location = 4) in uint a_object;
flat out uint v_object;
#define OBJECT_INDEX a_object
#define PASS_OBJECT_INDEX() v_object = a_object
#else
#define OBJECT_INDEX 0u
#define PASS_OBJECT_INDEX()
#endif
