// GPU culling (engine/render/GpuCull.cpp): the rock rows of a view sorted into the draw groups
// (asset x LOD slot, the impostors in slot 8) and written, as the CPU's selectInstances() writes
// them, into the Visible list, with one indirect draw command per group. Three passes, one
// program each (the define):
//   CLASSIFY  per row: frustum, LOD (rockLodOnScreen's rule, or the depth map's), the depth
//             pyramid; the row's code, and per workgroup of 64 rows its count in each group
//   SCAN      one workgroup: each group's workgroup offsets, totals, bases and draw commands
//   SCATTER   per row: its entry at base + its workgroup's offset + its rank among the
//             workgroup's rows of the group (rows ascend within a group, whatever the threads)
// The order is the CPU's, so the pictures do not depend on which path drew them.
layout(local_size_x = 64) in;

#define NONE 0xffffffffu
#define SLOTS 9u
#define IMPOSTOR_SLOT 8u
#define BOTH_LODS 9
#define MAX_GROUPS 1024u

layout(std430, binding = 5) readonly buffer CullSpheres { vec4 spheres[]; };   // per rock row: centre, radius
layout(std430, binding = 6) readonly buffer CullMeta { uint meta[]; };        // asset | hidden << 31
layout(std430, binding = 7) readonly buffer AssetLods { vec4 assetLods[]; };  // per asset: 8 relative errors, then (count, ...)
layout(std430, binding = 8) buffer Codes { uint codes[]; };                   // per row
layout(std430, binding = 9) buffer WgCounts { uint wgCounts[]; };             // per workgroup: G + 2 (then occluded, in two groups)
layout(std430, binding = 10) buffer GroupInfo { uint groupInfo[]; };          // [0, G + 2): totals (then occluded, in two), [G + 2, 2G + 2): bases
layout(std430, binding = 11) writeonly buffer Commands { uint commands[]; };  // 5 uints per group
layout(std430, binding = 12) readonly buffer GroupMesh { uvec4 groupMesh[]; };// per group: index count, first index, base vertex
layout(std430, binding = 2) writeonly buffer VisibleOut { uint visibleOut[]; };

uniform uint uRows;
uniform uint uGroups;      // assets x SLOTS
uniform uint uAssets;
uniform uint uWorkgroups;
uint stride() { return uGroups + 2u; }

#if defined(CLASSIFY)
uniform vec4 uPlanes[6];
uniform vec3 uEye;
uniform int uMode;          // 0: the screen (RenderOptions' budgets), 1: a depth map's texel
uniform int uCull;          // 0: every row at LOD 0
uniform int uHidden;        // leave out rows flagged hidden
uniform float uPixelsPerRadian, uErrorPixels, uMinPixels, uSwitchPerMetre, uFadeBand, uTexel;
uniform int uForceLod;
uniform int uOcclusion;     // test against the depth pyramid
uniform mat4 uViewProj;
uniform vec3 uForward;
uniform float uNear;
uniform vec2 uViewport;
uniform int uPyramidLevels;
uniform ivec2 uPyramidSize;  // level 0's (textureSize() of a level read 0 on llvmpipe)
uniform sampler2D uPyramid;  // level l: the farthest depth over 2^(l+1) pixels a side (hiz.comp)

shared uint sCount[MAX_GROUPS + 2u];

float lodError(uint a, int l) { return assetLods[a * 3u + uint(l >> 2)][l & 3]; }
int lodCount(uint a) { return int(assetLods[a * 3u + 2u].x); }

// RockLods::within
int within(uint a, float radius, float metres) {
    float budget = metres / max(radius, 1e-9);
    int n = lodCount(a), l = 0;
    while (l + 1 < n && lodError(a, l + 1) <= budget) ++l;
    return l;
}

// rockLodOnScreen (engine/render/Culling.cpp): -1 not drawn, 8 the impostor, 9 + LOD both.
int lodOnScreen(vec4 s, uint a) {
    float d = max(length(s.xyz - uEye), 1e-3);
    if (uMinPixels > 0.0 && s.w / d * uPixelsPerRadian < uMinPixels) return -1;
    if (uForceLod >= 0) return uForceLod;
    int mesh = within(a, s.w, uErrorPixels * d / uPixelsPerRadian);
    if (uSwitchPerMetre <= 0.0) return mesh;
    float r = d / (uSwitchPerMetre * s.w);
    if (uFadeBand <= 0.0) return r >= 1.0 ? int(IMPOSTOR_SLOT) : mesh;
    float share = (r - (1.0 - 0.5 * uFadeBand)) / uFadeBand;
    if (share >= 1.02) return int(IMPOSTOR_SLOT);
    if (share <= -0.02) return mesh;
    return BOTH_LODS + mesh;
}

// renderDepthPass's lodInMap: by the map's texel.
int lodInMap(vec4 s, uint a) {
    if (2.0 * s.w / 64.0 <= 0.5 * uTexel) return int(IMPOSTOR_SLOT);
    return within(a, s.w, 0.5 * uTexel);
}

bool outside(vec4 s) {
    for (int k = 0; k < 6; ++k)
        if (dot(uPlanes[k].xyz, s.xyz) + uPlanes[k].w < -s.w) return true;
    return false;
}

// Behind what is already in the depth buffer: the sphere's nearest depth is farther than the
// farthest depth under its screen rectangle (a pyramid level where that rectangle spans at most
// 2 x 2 texels). Conservative: a sphere that reaches the near plane is never occluded.
bool occluded(vec4 s) {
    float zn = dot(s.xyz - uEye, uForward) - s.w;
    if (zn <= uNear) return false;
    vec2 lo = vec2(1e30), hi = vec2(-1e30);
    for (int k = 0; k < 8; ++k) {
        vec3 c = s.xyz + s.w * vec3((k & 1) != 0 ? 1.0 : -1.0, (k & 2) != 0 ? 1.0 : -1.0, (k & 4) != 0 ? 1.0 : -1.0);
        vec4 p = uViewProj * vec4(c, 1.0);
        if (p.w <= 1e-6) return false;
        lo = min(lo, p.xy / p.w);
        hi = max(hi, p.xy / p.w);
    }
    ivec2 size = ivec2(uViewport);
    ivec2 p0 = clamp(ivec2(floor((lo * 0.5 + 0.5) * uViewport)), ivec2(0), size - 1);
    ivec2 p1 = clamp(ivec2(floor((hi * 0.5 + 0.5) * uViewport)), ivec2(0), size - 1);
    int l = 0;
    while (l + 1 < uPyramidLevels && (((p1.x >> (l + 1)) - (p0.x >> (l + 1))) > 1 || ((p1.y >> (l + 1)) - (p0.y >> (l + 1))) > 1)) ++l;
    ivec2 top = max(uPyramidSize >> l, ivec2(1)) - 1;  // the last texel also covers the odd pixels left over
    ivec2 t0 = min(p0 >> (l + 1), top), t1 = min(min(p1 >> (l + 1), top), t0 + 1);
    float farthest = 0.0;
    for (int y = t0.y; y <= t1.y; ++y)
        for (int x = t0.x; x <= t1.x; ++x) farthest = max(farthest, texelFetch(uPyramid, ivec2(x, y), l).r);
    vec4 c = uViewProj * vec4(uEye + uForward * zn, 1.0);
    float depth = c.z / c.w * 0.5 + 0.5;
    return depth > farthest;
}

void main() {
    uint lid = gl_LocalInvocationID.x, wg = gl_WorkGroupID.x, row = gl_GlobalInvocationID.x;
    for (uint g = lid; g < stride(); g += 64u) sCount[g] = 0u;
    barrier();
    uint code = NONE;
    if (row < uRows) {
        vec4 s = spheres[row];
        uint m = meta[row];
        uint a = m & 0xffffu;
        if (a >= uAssets) a = 0u;
        bool hidden = uHidden != 0 && (m & 0x80000000u) != 0u;
        int lod = 0;
        if (hidden) lod = -1;
        else if (uCull != 0 && outside(s)) lod = -1;
        else if (uCull != 0) lod = uMode == 0 ? lodOnScreen(s, a) : lodInMap(s, a);
        if (lod >= 0 && uCull != 0 && uOcclusion != 0 && occluded(s)) {
            atomicAdd(sCount[uGroups], 1u);
            lod = -1;
        }
        if (lod >= 0) {
            int n = lodCount(a);
            uint slotA, slotB = 0xffu;
            if (lod >= BOTH_LODS) {
                slotA = uint(min(lod - BOTH_LODS, n - 1));
                slotB = IMPOSTOR_SLOT;
            } else if (lod == int(IMPOSTOR_SLOT)) {
                slotA = IMPOSTOR_SLOT;
            } else {
                slotA = uint(max(min(lod, n - 1), 0));
            }
            code = (a << 16) | (slotB << 8) | slotA;
            atomicAdd(sCount[a * SLOTS + slotA], 1u);
            if (slotB != 0xffu) {
                atomicAdd(sCount[a * SLOTS + slotB], 1u);
                atomicAdd(sCount[uGroups + 1u], 1u);
            }
        }
        codes[row] = code;
    }
    barrier();
    for (uint g = lid; g < stride(); g += 64u) wgCounts[wg * stride() + g] = sCount[g];
}
#endif

#if defined(SCAN)
void main() {
    uint lid = gl_LocalInvocationID.x;
    uint st = stride();
    for (uint g = lid; g < st; g += 64u) {
        uint running = 0u;
        for (uint w = 0u; w < uWorkgroups; ++w) {
            uint c = wgCounts[w * st + g];
            wgCounts[w * st + g] = running;
            running += c;
        }
        groupInfo[g] = running;
    }
    memoryBarrierBuffer();
    barrier();
    if (lid == 0u) {
        uint base = 0u;
        for (uint g = 0u; g < uGroups; ++g) {
            uint n = groupInfo[g];
            groupInfo[st + g] = base;
            uvec4 mesh = groupMesh[g];
            if (g % SLOTS == IMPOSTOR_SLOT) {  // DrawArraysIndirectCommand: count, instances, first, base instance
                commands[g * 5u] = 4u;
                commands[g * 5u + 1u] = n;
                commands[g * 5u + 2u] = 0u;
                commands[g * 5u + 3u] = base;
                commands[g * 5u + 4u] = 0u;
            } else {  // DrawElementsIndirectCommand: count, instances, first index, base vertex, base instance
                commands[g * 5u] = mesh.x;
                commands[g * 5u + 1u] = mesh.x > 0u ? n : 0u;
                commands[g * 5u + 2u] = mesh.y;
                commands[g * 5u + 3u] = mesh.z;
                commands[g * 5u + 4u] = base;
            }
            base += n;
        }
    }
}
#endif

#if defined(SCATTER)
shared uint sCode[64];

bool inGroup(uint c, uint a, uint slot) {
    return c != NONE && (c >> 16) == a && ((c & 0xffu) == slot || ((c >> 8) & 0xffu) == slot);
}

void main() {
    uint lid = gl_LocalInvocationID.x, wg = gl_WorkGroupID.x, row = gl_GlobalInvocationID.x;
    uint code = row < uRows ? codes[row] : NONE;
    sCode[lid] = code;
    barrier();
    if (code == NONE) return;
    uint a = code >> 16, st = stride();
    uint fade = ((code >> 8) & 0xffu) != 0xffu ? 0x80000000u : 0u;
    for (int k = 0; k < 2; ++k) {
        uint slot = k == 0 ? (code & 0xffu) : ((code >> 8) & 0xffu);
        if (slot == 0xffu) continue;
        uint g = a * SLOTS + slot, rank = 0u;
        for (uint j = 0u; j < lid; ++j) rank += inGroup(sCode[j], a, slot) ? 1u : 0u;
        visibleOut[groupInfo[st + g] + wgCounts[wg * st + g] + rank] = row | fade;
    }
}
#endif
