// Octahedral impostors (engine/render/Impostors.h): per asset, an atlas of G x G frames, each the
// rock seen along one direction of an octahedral map of the sphere (full, not hemi: a layer may
// tumble its rocks), orthographic over the asset's bounding sphere. Each texel keeps what the
// deposit shader needs of the surface it sees, in mesh space: position (/ radius, a: the
// tangent's handedness, 0 where nothing), normal and tangent (octahedral), UV. The shading is
// not baked: the deposit shader runs on every impostor pixel with the instance's own parameters.
//
// A pixel of an impostor traces its view ray through the frame nearest the view direction
// (parallax from the frame's depth: a linear march, then bisection), so the surface it finds is
// where the mesh's would be, and its depth (gl_FragDepth) is the surface's.
#pragma once

#include "fade.glsl"

uniform int uImpostorGrid;      // frames per side of the atlas
uniform vec4 uRaySource;        // w = 1: the eye (world); w = 0: the direction the rays travel (depth maps)
uniform mat4 uDepthViewProj;    // DEPTH_ONLY: the depth map's projection
uniform float uDepthBias;       // DEPTH_ONLY: metres the depth is pushed back along the ray
uniform float uPixelsPerMetre;  // at unit distance (perspective; 0: the finest trace), for the trace's step count

vec2 signNotZero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }
// A unit vector to [-1, 1]^2 (+Y the centre, -Y the corners) and back.
vec2 octEncode(vec3 d) {
    vec3 p = d / (abs(d.x) + abs(d.y) + abs(d.z));
    vec2 e = p.xz;
    if (p.y < 0.0) e = (1.0 - abs(p.zx)) * signNotZero(p.xz);
    return e;
}
vec3 octDecode(vec2 e) {
    vec3 v = vec3(e.x, 1.0 - abs(e.x) - abs(e.y), e.y);
    if (v.y < 0.0) v.xz = (1.0 - abs(v.zx)) * signNotZero(v.xz);
    return normalize(v);
}
// The frame that sees the rock from `dir` (mesh space, towards the viewer), and its direction.
ivec2 impostorFrameOf(vec3 dir) {
    ivec2 c = ivec2(floor((octEncode(normalize(dir)) * 0.5 + 0.5) * float(uImpostorGrid)));
    return clamp(c, ivec2(0), ivec2(uImpostorGrid - 1));
}
vec3 impostorFrameDir(ivec2 c) { return octDecode((vec2(c) + 0.5) / float(uImpostorGrid) * 2.0 - 1.0); }
// A frame's picture axes: right x up = dir (towards the viewer).
void impostorBasis(vec3 d, out vec3 right, out vec3 up) {
    right = normalize(cross(abs(d.y) > 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(0.0, 1.0, 0.0), d));
    up = cross(d, right);
}

#if !defined(SCREE_VERTEX) && !defined(IMPOSTOR_BAKE)
layout(binding = 13) uniform sampler2D ImpostorPos;    // xyz mesh position / radius, a handedness (0: empty)
layout(binding = 14) uniform sampler2D ImpostorFrame;  // xy octahedral normal, zw octahedral tangent
layout(binding = 15) uniform sampler2D ImpostorUv;     // the mesh UV

layout(depth_greater) out float gl_FragDepth;  // the quad is in front of the rock (impostor.vert)

in ImpostorVs {
    vec3 objPos;          // the billboard's point, mesh space
    flat vec3 objEye;     // the eye, mesh space (perspective)
    flat vec3 objDir;     // the rays' direction, mesh space (depth maps)
    flat int instance;
    flat ivec2 frameCell;
    flat ivec2 steps;     // linear steps, bisections (by the rock's size on screen)
    flat float fade;      // the impostor's share of the pixels (fade.glsl)
} iv;

struct ImpostorSample {
    vec3 position;  // mesh space, on the view ray
    ivec2 texel;    // the nearest texel
    vec2 coord;     // in texels, continuous
    vec3 ray;       // the ray's direction, mesh space
    float texelSize;  // a frame texel, mesh units
};

// Is mesh-space point q (/ radius) behind the surface the frame sees? texel: where it projects.
bool impostorBehind(vec3 q, vec3 d, vec3 right, vec3 up, int res, out ivec2 texel) {
    vec2 xy = vec2(dot(q, right), dot(q, up)) * 0.5 + 0.5;
    texel = iv.frameCell * res + clamp(ivec2(floor(xy * float(res))), ivec2(0), ivec2(res - 1));
    vec4 s = texelFetch(ImpostorPos, texel, 0);
    return s.w != 0.0 && dot(q, d) <= dot(s.xyz, d);
}

// The same against the frame's depth interpolated over the four nearest texels where they are
// one piece of surface (the bisection: a texel's flat depth would put the hit a texel's slope
// off on surfaces the frame sees at a grazing angle).
bool impostorBehindSmooth(vec3 q, vec3 d, vec3 right, vec3 up, int res) {
    vec2 xy = vec2(dot(q, right), dot(q, up)) * 0.5 + 0.5;
    vec2 f = xy * float(res) - 0.5;
    ivec2 b = ivec2(floor(f)), lo = iv.frameCell * res, hi = lo + ivec2(res - 1);
    vec2 w = f - vec2(b);
    ivec2 nearest = lo + clamp(ivec2(floor(xy * float(res))), ivec2(0), ivec2(res - 1));
    vec4 s0 = texelFetch(ImpostorPos, nearest, 0);
    if (s0.w == 0.0) return false;
    float z0 = dot(s0.xyz, d), depth = 0.0;
    for (int k = 0; k < 4; ++k) {
        vec4 s = texelFetch(ImpostorPos, clamp(lo + b + ivec2(k & 1, k >> 1), lo, hi), 0);
        float z = dot(s.xyz, d);
        if (s.w == 0.0 || abs(z - z0) > 4.0 / float(res)) return dot(q, d) <= z0;
        depth += ((k & 1) != 0 ? w.x : 1.0 - w.x) * ((k >> 1) != 0 ? w.y : 1.0 - w.y) * z;
    }
    return dot(q, d) <= depth;
}

// The view ray through billboard point `objPoint` in mesh space / radius: from the eye, or (depth
// maps) along the rays' direction from outside the sphere.
void impostorRay(vec3 objPoint, out vec3 ro, out vec3 rd) {
    if (uRaySource.w > 0.5) {
        ro = iv.objEye / uImpostorRadius;
        rd = normalize(objPoint - iv.objEye);
    } else {
        rd = normalize(iv.objDir);
        ro = objPoint / uImpostorRadius - 2.0 * rd;
    }
}

// The ray through billboard point `objPoint` against the nearest frame; false where it misses
// the rock. Without `refine`, the march alone (coverage).
bool impostorTraceAt(vec3 objPoint, bool refine, out ImpostorSample hit) {
    const float R = uImpostorRadius;
    vec3 ro, rd;
    impostorRay(objPoint, ro, rd);
    float b = dot(ro, rd), c = dot(ro, ro) - 1.0, h = b * b - c;
    if (h < 0.0) return false;
    h = sqrt(h);
    float t0 = max(-b - h, 0.0), t1 = -b + h;
    vec3 d = impostorFrameDir(iv.frameCell), right, up;
    impostorBasis(d, right, up);
    int res = textureSize(ImpostorPos, 0).x / uImpostorGrid;
    const int steps = iv.steps.x;
    float outside = t0, inside = -1.0;
    ivec2 texel;
    for (int k = 0; k <= steps; ++k) {
        float t = mix(t0, t1, float(k) / float(steps));
        if (impostorBehind(ro + rd * t, d, right, up, res, texel)) {
            inside = t;
            break;
        }
        outside = t;
    }
    if (inside < 0.0) return false;
    if (!refine) return true;
    for (int k = 0; k < iv.steps.y; ++k) {
        float m = 0.5 * (outside + inside);
        if (impostorBehindSmooth(ro + rd * m, d, right, up, res)) inside = m;
        else outside = m;
    }
    vec3 q = ro + rd * inside;
    impostorBehind(q, d, right, up, res, texel);
    hit.position = q * R;
    hit.texel = texel;
    hit.ray = rd;
    hit.texelSize = 2.0 * R / float(res);
    hit.coord = (vec2(dot(q, right), dot(q, up)) * 0.5 + 0.5) * float(res) + vec2(iv.frameCell * res);
    return true;
}

// Is the ray through billboard point `objPoint` on the rock, judged at one depth only: where it
// crosses the plane (perpendicular to the frame's direction) at `planeDepth` (mesh units / radius),
// the frame texel under that point is on the surface. One texel fetch instead of a march: what a
// sample's coverage costs (impostorTrace). `at`: that texel and the surface it saw.
bool impostorCoversAt(vec3 objPoint, float planeDepth, vec3 d, vec3 right, vec3 up, int res, out ImpostorSample at) {
    const float R = uImpostorRadius;
    vec3 ro, rd;
    impostorRay(objPoint, ro, rd);
    float along = dot(rd, d);
    if (abs(along) < 1e-4) return false;
    vec3 q = ro + rd * ((planeDepth - dot(ro, d)) / along);
    if (dot(q, q) > 1.0) return false;
    vec2 xy = vec2(dot(q, right), dot(q, up)) * 0.5 + 0.5;
    at.texel = iv.frameCell * res + clamp(ivec2(floor(xy * float(res))), ivec2(0), ivec2(res - 1));
    vec4 s = texelFetch(ImpostorPos, at.texel, 0);
    // (What a pixel whose centre misses shades: the surface the frame sees at that texel.)
    at.position = s.xyz * R;
    at.coord = xy * float(res) + vec2(iv.frameCell * res);
    at.ray = rd;
    at.texelSize = 2.0 * R / float(res);
    return s.w != 0.0;
}

// This pixel: traced at its centre (what it shades), and in a multisampled target its coverage
// at each sample (gl_SampleMask), so an impostor's edge is antialiased like a mesh's; where only
// some samples cover, the first of them is shaded. False where nothing is hit.
//
// A sample's coverage is one texel fetch (impostorCoversAt), at the depth of the surface the
// centre found or, where the centre misses, at the frame's middle plane (a silhouette's depth):
// a march per sample cost as much as the rest of the shader together on llvmpipe, whose SIMD
// lanes run the loop wherever one lane of eight needs it (at 100 000 rocks, 1 280x720, 4 samples:
// 2.17 s of impostor fragments with the march, 1.0 s without the per-sample work). Against the
// mesh at the switch distance it agrees better than the march did, which covered too much: the
// silhouette's area within 1.2 % of the mesh's, against up to 5.0 % (LodGLTest).
bool impostorTrace(out ImpostorSample hit) {
    if (impostorFadesOut(iv.fade)) return false;
    bool found = impostorTraceAt(iv.objPos, true, hit);
    // (A shader that writes gl_SampleMask anywhere must write it on every path: unwritten, the
    // mask is undefined.)
    gl_SampleMask[0] = -1;
    if (gl_NumSamples <= 1) return found;
    int res = textureSize(ImpostorPos, 0).x / uImpostorGrid;
    if (found) {
        // Inside the rock's picture (the hit texel's eight neighbours in the frame all on the
        // surface; an impostor's pixel is at most a texel wide): every sample is covered.
        ivec2 lo = iv.frameCell * res, hi = lo + ivec2(res - 1);
        bool interior = true;
        for (int k = 0; k < 9 && interior; ++k)
            interior = texelFetch(ImpostorPos, clamp(hit.texel + ivec2(k % 3 - 1, k / 3 - 1), lo, hi), 0).w != 0.0;
        if (interior) return true;
    } else if (iv.steps.x >= 8) {
        return false;  // a rock of 16 px radius or more: a pixel whose centre misses is left out
    }
    vec3 d = impostorFrameDir(iv.frameCell), right, up;
    impostorBasis(d, right, up);
    float planeDepth = found ? dot(hit.position / uImpostorRadius, d) : 0.0;
    int mask = 0, first = -1;
    for (int i = 0; i < gl_NumSamples && i < 16; ++i) {
        ImpostorSample s;
        if (!impostorCoversAt(interpolateAtSample(iv.objPos, i), planeDepth, d, right, up, res, s)) continue;
        mask |= 1 << i;
        if (first < 0) first = i;
    }
    if (mask == 0) return false;
    // A pixel whose centre misses is shaded where its first covered sample's ray meets the rock.
    if (!found && !impostorTraceAt(interpolateAtSample(iv.objPos, first), true, hit)) return false;
    gl_SampleMask[0] = mask;
    return true;
}

// The surface at the hit, its attributes filtered over the four nearest texels where they lie on
// one piece of surface and one UV chart (else the nearest texel's): the frames are coarse, and
// a texel's worth of stair-step in UV and normal would show. Returns position (mesh space),
// normal, tangent (xyz, w handedness) and UV.
struct ImpostorTexel {
    vec3 normal;
    vec4 tangent;
    vec2 uv;
};
ImpostorTexel impostorFetch(ImpostorSample hit) {
    int res = textureSize(ImpostorPos, 0).x / uImpostorGrid;
    ivec2 lo = iv.frameCell * res, hi = lo + ivec2(res - 1);
    vec4 s0 = texelFetch(ImpostorPos, hit.texel, 0);
    vec2 uv0 = texelFetch(ImpostorUv, hit.texel, 0).xy;
    vec2 f = hit.coord - 0.5;
    ivec2 b = ivec2(floor(f));
    vec2 w = f - vec2(b);
    vec4 nt = vec4(0.0);
    vec3 tg = vec3(0.0);
    vec2 uv = vec2(0.0);
    float total = 0.0;
    bool whole = true;
    for (int k = 0; k < 4; ++k) {
        ivec2 t = clamp(b + ivec2(k & 1, k >> 1), lo, hi);
        vec4 s = texelFetch(ImpostorPos, t, 0);
        vec2 u = texelFetch(ImpostorUv, t, 0).xy;
        float wk = ((k & 1) != 0 ? w.x : 1.0 - w.x) * ((k >> 1) != 0 ? w.y : 1.0 - w.y);
        if (s.w != s0.w || distance(s.xyz, s0.xyz) > 4.0 / float(res) || distance(u, uv0) > 0.02) whole = false;
        vec4 e = texelFetch(ImpostorFrame, t, 0);
        nt += wk * vec4(octDecode(e.xy), 0.0);
        tg += wk * octDecode(e.zw);
        uv += wk * u;
        total += wk;
    }
    ImpostorTexel o;
    vec4 n0 = texelFetch(ImpostorFrame, hit.texel, 0);
    o.tangent = vec4(octDecode(n0.zw), s0.w);
    if (whole) {
        o.normal = normalize(nt.xyz);
        o.tangent.xyz = normalize(tg);
        o.uv = uv / total;
    } else {
        o.normal = octDecode(n0.xy);
        o.uv = uv0;
    }
    return o;
}

// The depth of a mesh-space point through `viewProj`, for gl_FragDepth.
float impostorDepth(mat4 viewProj, mat4 model, vec3 objPos) {
    vec4 clip = viewProj * (model * vec4(objPos, 1.0));
    return clip.z / clip.w * 0.5 + 0.5;
}
#endif
