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
// buffer holds `capacity` rows (frame.options.z); column c of row i is rows[c * capacity + i].
// Columns 0 and 1 are the transform (engine/render/InstanceLayout.cpp, packTransform): the
// translation and scale.x, then the rotation as 64 bits ("smallest three": the largest
// component's index, the other three at 20 bits), scale.y and scale.z; then the instance
// layout's groups (what each holds: instance_layout.glsl, generated).
layout(std430, binding = 1) readonly buffer Instances {
    vec4 rows[];
};

vec4 instanceColumn(int c, int i) { return rows[c * frame.options.z + i]; }
// The rotation (a unit quaternion's matrix) and scale of row i.
void instanceTransform(int i, out mat3 rotation, out vec3 scale, out vec3 translation) {
    vec4 c0 = instanceColumn(0, i), c1 = instanceColumn(1, i);
    uvec2 b = floatBitsToUint(c1.xy);
    uint k = b.x & 3u;
    vec3 s3 = (vec3(uvec3((b.x >> 2) & 0xFFFFFu, (b.x >> 22) | ((b.y & 0x3FFu) << 10), (b.y >> 10) & 0xFFFFFu)) / 1048574.0 * 2.0 - 1.0) * 0.70710678;
    float l = sqrt(max(0.0, 1.0 - dot(s3, s3)));
    vec4 q = k == 0u ? vec4(l, s3) : k == 1u ? vec4(s3.x, l, s3.yz) : k == 2u ? vec4(s3.xy, l, s3.z) : vec4(s3, l);  // x, y, z, w
    q = normalize(q);
    vec3 q2 = q.xyz * 2.0;
    float xx = q.x * q2.x, yy = q.y * q2.y, zz = q.z * q2.z;
    float xy = q.x * q2.y, xz = q.x * q2.z, yz = q.y * q2.z;
    float wx = q.w * q2.x, wy = q.w * q2.y, wz = q.w * q2.z;
    rotation = mat3(1.0 - (yy + zz), xy + wz, xz - wy,
                    xy - wz, 1.0 - (xx + zz), yz + wx,
                    xz + wy, yz - wx, 1.0 - (xx + yy));
    scale = vec3(c0.w, c1.zw);
    translation = c0.xyz;
}
mat4 instanceModel(int i) {
    mat3 r;
    vec3 s, t;
    instanceTransform(i, r, s, t);
    return mat4(vec4(r[0] * s.x, 0.0), vec4(r[1] * s.y, 0.0), vec4(r[2] * s.z, 0.0), vec4(t, 1.0));
}
// The inverse-transpose of the model's 3x3: rotation * scale^-1.
mat3 instanceNormalMatrix(int i) {
    mat3 r;
    vec3 s, t;
    instanceTransform(i, r, s, t);
    return mat3(r[0] / s.x, r[1] / s.y, r[2] / s.z);
}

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
