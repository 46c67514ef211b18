// The fragment's object index (see object_vert.glsl).
#if NUM_OBJECTS > 1
flat in uint v_object;
#define OBJECT_INDEX v_object
#else
#define OBJECT_INDEX 0u
#endif
