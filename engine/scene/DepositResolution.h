// The one path by which an instance's deposit parameters are found (DESIGN.md §4):
//
//   preset parameters (+ the preset's terrain block, for the terrain)
//     <- the scene's "deposit"  <- the terrain's or the layer's "deposit"
//     <- the layer's variation (scattered instances)  <- the instance's own "deposit"
//
// The last preset named along the chain wins. It comes in two steps so that the world can keep
// the first per layer (every instance of a layer shares its base) and apply the second per row:
//
//   std::string name = presetFor(scene, &layer.deposit, own);
//   ResolvedDeposit r = resolveBase(scene, lib, name, &layer.deposit, false);
//   finishResolve(r, &draw, own);          // variation, then the instance's own override
#pragma once
#include <string>

#include "scene/Scene.h"

namespace scree {

std::string presetFor(const Scene& scene, const DepositOverride* block, const DepositOverride* own);
ResolvedDeposit resolveBase(const Scene& scene, const PresetLibrary& lib, const std::string& presetName,
                            const DepositOverride* block, bool terrain);
void finishResolve(ResolvedDeposit& r, const VariationDraw* draw, const DepositOverride* own);

}  // namespace scree
