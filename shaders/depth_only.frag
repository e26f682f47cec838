// The depth passes (sun shadow, shelter) write depth only; an impostor traces its pixel first
// (impostor.glsl) and writes the surface's depth.
#ifdef IMPOSTOR
#include "common.glsl"
#include "impostor.glsl"
void main() {
    ImpostorSample hit;
    if (!impostorTrace(hit)) discard;
    // Pushed back along the ray by uDepthBias (metres: a map texel and a half, the meshes'
    // polygon offset, which gl_FragDepth skips), so that no rock shadows or shelters itself
    // through its impostor's coarser depth.
    mat4 model = instanceModel(iv.instance);
    vec4 world = model * vec4(hit.position, 1.0);
    world.xyz += normalize(mat3(model) * hit.ray) * uDepthBias;
    vec4 clip = uDepthViewProj * world;
    gl_FragDepth = clip.z / clip.w * 0.5 + 0.5;
}
#else
void main() {}
#endif
