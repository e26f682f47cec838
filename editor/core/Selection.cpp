#include "Selection.h"

#include <algorithm>

namespace scree::editor {

bool isRock(const Address& a) { return a.kind == ObjectKind::Instance || a.kind == ObjectKind::LayerInstance; }

bool Selection::contains(const Address& a) const { return std::find(mItems.begin(), mItems.end(), a.object()) != mItems.end(); }

void Selection::set(std::vector<Address> items) {
    mItems.clear();
    for (Address& a : items)
        if (!contains(a)) mItems.push_back(a.object());
}

void Selection::apply(const std::vector<Address>& hits, SelectMode mode) {
    if (mode == SelectMode::Replace) {
        set(hits);
        return;
    }
    // Adding rocks to a non-rock selection (a layer in the inspector) starts a rock selection.
    if (!hits.empty() && isRock(hits.front()))
        mItems.erase(std::remove_if(mItems.begin(), mItems.end(), [](const Address& a) { return !isRock(a); }), mItems.end());
    for (const Address& h : hits) {
        const Address a = h.object();
        auto it = std::find(mItems.begin(), mItems.end(), a);
        if (it == mItems.end()) mItems.push_back(a);
        else if (mode == SelectMode::Toggle) mItems.erase(it);
    }
}

std::vector<Address> Selection::rocks() const {
    std::vector<Address> r;
    for (const Address& a : mItems)
        if (isRock(a)) r.push_back(a);
    return r;
}

void Selection::prune(const World& w) {
    mItems.erase(std::remove_if(mItems.begin(), mItems.end(),
                                [&](const Address& a) {
                                    if (isRock(a)) return w.rowOf(a) < 0;
                                    return !checkAddress(a, w.scene(), &w.presets());
                                }),
                 mItems.end());
}

std::vector<Address> rocksOfLayer(const World& w, uint32_t layerId) {
    std::vector<Address> out;
    const int li = w.scene().layerIndex(layerId);
    if (li < 0) return out;
    const InstanceTable& t = w.table();
    for (size_t r = t.layerBegin[size_t(li)]; r < t.layerBegin[size_t(li) + 1]; ++r) out.push_back(w.addressOf(r));
    return out;
}

}  // namespace scree::editor
