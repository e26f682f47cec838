// The dithered cross-fade between a rock's mesh and its impostor (RenderOptions::impostorFade):
// in a band of distances around the switch both are drawn, the impostor taking a share of the
// pixels that grows from 0 to 1 across the band, by an ordered 4x4 dither on the pixel's
// position; the mesh takes the other pixels, so the rock is always opaque and needs no sort.
// Both draws compute the share from the same instance row, so their pixels never overlap or
// leave a hole.
#pragma once

uniform float uImpostorRadius;  // the asset's bounding radius (mesh units)
uniform vec2 uImpostorFade;     // x: switch distance per metre of bounding radius (0: no impostors this pass), y: the band's width (relative)

#ifndef IMPOSTOR_BAKE
// The impostor's share of the pixels of the instance with `model`: 0 nearer than the band, 1
// beyond it (and 1 whenever there is no fade: an impostor draw then owns all its pixels).
float impostorShare(mat4 model) {
    if (uImpostorFade.x <= 0.0 || uImpostorFade.y <= 0.0) return 1.0;
    float s = max(length(model[0].xyz), max(length(model[1].xyz), length(model[2].xyz)));
    float r = length(frame.cameraPos.xyz - model[3].xyz) / (uImpostorFade.x * uImpostorRadius * s);
    return clamp((r - (1.0 - 0.5 * uImpostorFade.y)) / uImpostorFade.y, 0.0, 1.0);
}
// A visible-list entry: the row, and whether it is in the cross-fade's band (marked by the CPU,
// render/Culling.h's kFadeBit). Outside the band a mesh owns all its pixels, and so does an impostor.
int visibleRow(uint entry) { return int(entry & 0x7fffffffu); }
bool inFadeBand(uint entry) { return (entry & 0x80000000u) != 0u; }
float meshShare(uint entry, mat4 model) { return inFadeBand(entry) && uImpostorFade.x > 0.0 && uImpostorFade.y > 0.0 ? impostorShare(model) : 0.0; }
float impostorShareOf(uint entry, mat4 model) { return inFadeBand(entry) ? impostorShare(model) : 1.0; }
#endif

#if !defined(SCREE_VERTEX) && !defined(IMPOSTOR_BAKE)
// The pixel's threshold in (0, 1): a 4x4 Bayer matrix.
float fadeThreshold() {
    ivec2 p = ivec2(gl_FragCoord.xy) & 3;
    const int bayer[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);
    return (float(bayer[p.y * 4 + p.x]) + 0.5) / 16.0;
}
// Meshes keep the pixels under the threshold's complement, impostors the others.
bool meshFadesOut(float share) { return share > 0.0 && fadeThreshold() < share; }
bool impostorFadesOut(float share) { return fadeThreshold() >= share; }
#endif
