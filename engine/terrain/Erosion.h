// Erosion of a square grid of heights (row-major, res × res posts, `spacing` metres apart, heights
// in metres): hydraulic erosion by simulated rain droplets, then thermal slumping of slopes steeper
// than the talus angle. Both are deterministic (same input and desc → bit-identical output; one
// thread, fixed order, the project's Rng) and scale-aware: scaling spacing and heights together
// by k scales the result by k (exactly, for powers of two). Heightfield::generate runs them when
// TerrainDesc::erosion asks.
//
//   ErosionDesc e{.droplets = 100000, .thermalIterations = 20, .seed = 7};
//   erodeHydraulic(heights, res, spacing, e);   // gullies on slopes, fans of sediment below
//   erodeThermal(heights, res, spacing, e);     // scree slopes settle at talusDegrees
#pragma once
#include <cstdint>
#include <vector>

#include "core/Property.h"

namespace scree {

struct ErosionDesc {
    // Hydraulic (H. T. Beyer, "Implementation of a method for hydraulic erosion", 2015, as
    // popularised by Sebastian Lague). A droplet moves one post per step down the bilinear
    // gradient; it carries up to max(slope, minSlope) * speed * water * capacity * spacing metres
    // of sediment, erodes with a round brush where it can carry more and deposits where it
    // carries too much or climbs. Dimensionless factors, in post units, as in the paper.
    int droplets = 0;           // number of simulated rain droplets; 0 = no hydraulic erosion
    int maxSteps = 64;          // lifetime of a droplet, in steps of one post
    float inertia = 0.05f;      // 0: follows the gradient exactly, 1: keeps its direction
    float capacity = 4.f;       // sediment capacity factor
    float minSlope = 0.01f;     // lower bound of the slope in the capacity (flat water still carries)
    float erodeRate = 0.3f;     // fraction of the free capacity taken per step
    float depositRate = 0.3f;   // fraction of the surplus sediment dropped per step
    float evaporation = 0.02f;  // fraction of water lost per step
    float gravity = 4.f;        // speed² += gravity * drop / spacing on each step (less when climbing)
    int radius = 2;             // erosion brush radius in posts (weights 1 - d/radius), >= 1
    // Thermal: material above the talus angle slumps to lower neighbours (8-neighbourhood).
    int thermalIterations = 0;  // 0 = no thermal erosion
    float talusDegrees = 35.f;  // angle of repose
    float thermalRate = 0.5f;   // (0..1]: a post gives rate × half its largest excess per iteration
    uint32_t seed = 1;          // droplet positions; generate() mixes in TerrainDesc::seed
    bool operator==(const ErosionDesc&) const = default;
};

// Addresses terrain/erosion/<name>.
const PropertyTable& erosionProperties();

// Heights stay within the original [min, max] (to rounding); no NaN/Inf from finite input.
// 100k droplets on 513² (defaults) take about 0.35 s on one core at -O2 (see Erosion.cpp).
void erodeHydraulic(std::vector<float>& heights, int res, float spacing, const ErosionDesc& desc);

// Conserves the total height (mass) up to float rounding and keeps heights within the original
// range; no material leaves the grid. Slopes relax diffusively, so steep ground needs many
// iterations: 400 at rate 0.5 (200 at rate 1) took 64² posts of 80° slopes to 35.5° at 35°.
void erodeThermal(std::vector<float>& heights, int res, float spacing, const ErosionDesc& desc);

// The seed Heightfield::generate erodes with: ErosionDesc::seed mixed with the terrain's seed
// (splitmix64), so a new terrain seed rains elsewhere too. For eroding imported heightmaps alike.
uint32_t mixedErosionSeed(uint32_t terrainSeed, uint32_t erosionSeed);

}  // namespace scree
