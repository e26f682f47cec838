// The id pass (picking): each fragment writes its instance index + 1 (0: nothing) into an
// R32UI target; the depth test keeps the nearest.
#include "common.glsl"
#include "varyings.glsl"

layout(location = 0) out uint outId;

void main() {
#ifdef IMPOSTOR
    ImpostorSample hit;
    if (!impostorTrace(hit)) discard;
    gl_FragDepth = impostorDepth(frame.viewProj, instanceModel(iv.instance), hit.position);
    outId = uint(iv.instance + 1);
#else
    if (meshFadesOut(v.fade)) discard;
    outId = uint(v.instance + 1);
#endif
}
