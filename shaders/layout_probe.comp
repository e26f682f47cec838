// The layout check's reader (engine/render/LayoutProbe.cpp): row 0's parameters through the
// generated loader, every field's components written out in the layout's order.
#include "common.glsl"
#include "instance_layout.glsl"

layout(local_size_x = 1) in;
layout(std430, binding = 6) writeonly buffer Out {
    float outFloats[];
};

void main() {
    float f[SCREE_INSTANCE_FLOATS];
    instanceParamFloats(readInstanceParams(0), f);
    for (int k = 0; k < SCREE_INSTANCE_FLOATS; ++k) outFloats[k] = f[k];
}
