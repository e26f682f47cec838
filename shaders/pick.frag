// The id pass (picking): each fragment writes its instance index + 1 (0: nothing) into an
// R32UI target; the depth test keeps the nearest.
#include "common.glsl"
#include "varyings.glsl"

layout(location = 0) out uint outId;

void main() { outId = uint(v.instance + 1); }
