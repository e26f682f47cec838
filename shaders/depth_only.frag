// The depth passes (sun shadow, shelter) write depth only; an impostor traces its pixel first
// (impostor.glsl) and writes the surface's depth.
#ifdef IMPOSTOR
#include "common.glsl"
#include "impostor.glsl"
void main() {
    ImpostorSample hit;
    if (!impostorTrace(hit)) discard;
    gl_FragDepth = impostorDepth(uDepthViewProj, instanceModel(iv.instance), hit.position);
}
#else
void main() {}
#endif
