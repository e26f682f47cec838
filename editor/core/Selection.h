// What the designer has selected, by address (so a selection survives regeneration and undo):
// rocks (instances/<id>, layers/<id>/instances/<k>) or one other object (a layer, the terrain,
// the sun, the sky, a camera, the render settings) that the inspector shows.
#pragma once
#include <vector>

#include "scene/Address.h"
#include "world/World.h"

namespace scree::editor {

enum class SelectMode { Replace, Add, Toggle };  // click; Shift+click; Ctrl+click

class Selection {
public:
    const std::vector<Address>& items() const { return mItems; }
    bool empty() const { return mItems.empty(); }
    size_t size() const { return mItems.size(); }
    bool contains(const Address& a) const;
    void clear() { mItems.clear(); }
    void set(std::vector<Address> items);
    // A pick or a box: replace, add to, or toggle in the selection. An empty hit list with
    // Replace clears it.
    void apply(const std::vector<Address>& hits, SelectMode mode);
    // Rocks only (the gizmo's and the transform commands' subjects).
    std::vector<Address> rocks() const;
    // Drops what the world no longer has (deleted, or undone into non-existence).
    void prune(const World& w);

private:
    std::vector<Address> mItems;
};

bool isRock(const Address& a);  // a hand-placed or scattered instance
// Every drawn rock of a layer, by address.
std::vector<Address> rocksOfLayer(const World& w, uint32_t layerId);

}  // namespace scree::editor
