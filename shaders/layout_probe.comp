// The layout check's reader (engine/render/LayoutProbe.cpp): row 0's parameters through the
// generated loader, every field's components written out in the layout's order, then its model
// matrix (16 floats, by columns) and normal matrix (9) as the shaders rebuild them.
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
    mat4 m = instanceModel(0);
    mat3 n = instanceNormalMatrix(0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) outFloats[SCREE_INSTANCE_FLOATS + c * 4 + r] = m[c][r];
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) outFloats[SCREE_INSTANCE_FLOATS + 16 + c * 3 + r] = n[c][r];
}
