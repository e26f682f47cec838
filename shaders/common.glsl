// Shared declarations: the per-frame uniform block and the per-instance data.
// The Frame block mirrors gpu::Frame (engine/render/GpuLayout.h); the instance rows' groups are
// declared once in engine/render/InstanceLayout.cpp, which generates instance_layout.glsl.
#pragma once

layout(std140, binding = 0) uniform Frame {
    mat4 view;
    mat4 proj;
    mat4 viewProj;
    vec4 cameraPos;     // xyz
    vec4 sunDirection;  // xyz, towards the sun, normalised
    vec4 sunColor;      // rgb * intensity
    vec4 skyColor;      // rgb * intensity
    vec4 groundColor;   // rgb * intensity
    ivec4 options;      // x: debug view (0 shaded, 1 masks, 2 base normal, 3 geometric normal, 4 instance id, 5 triplanar weights), y: sun shadows on (programs built with SUN_SHADOWS), z: rows the Instances buffer holds
    mat4 shadowViewProj;// world -> sun shadow map clip space
    vec4 shadowParams;  // x: texel size (uv), y: normal offset (m), z: depth bias, w: PCF radius (texels)
    mat4 shelterViewProj[4]; // world -> shelter map clip space, one per deposit direction in use
    vec4 shelterParams[4];   // x: texel size (uv), y: normal offset (m), z: depth bias (depth units), w: unused
} frame;

// The instances: one row per drawn instance (the world's instance table), stored by columns so
// that an edit uploads only the columns it changed (a coverage edit: one vec4 per row). The
// buffer holds `capacity` rows (frame.options.z): rows[i*4 .. i*4+3] the model matrix's
// columns, then 3 vec4 per row of the normal matrix (the inverse-transpose of the model's 3x3),
// then one vec4 per row for each group of the instance layout (instanceGroup; what each group
// holds: instance_layout.glsl, generated).
layout(std430, binding = 1) readonly buffer Instances {
    vec4 rows[];
};

mat4 instanceModel(int i) { return mat4(rows[i * 4], rows[i * 4 + 1], rows[i * 4 + 2], rows[i * 4 + 3]); }
mat3 instanceNormalMatrix(int i) {
    int b = 4 * frame.options.z + 3 * i;
    return mat3(rows[b].xyz, rows[b + 1].xyz, rows[b + 2].xyz);
}
vec4 instanceGroup(int group, int i) { return rows[(7 + group) * frame.options.z + i]; }

// The instances that survived culling this frame, grouped by LOD: each draw reads its range.
layout(std430, binding = 2) readonly buffer Visible {
    uint visible[];
};

float sat(float x) { return clamp(x, 0.0, 1.0); }

// The id view: instance index + 1 in base 256 over r, g, b (each digit / 255, exact in RGBA16F).
vec3 instanceColor(int index) {
    int k = index + 1;
    return vec3(float(k & 255), float((k >> 8) & 255), float((k >> 16) & 255)) / 255.0;
}
