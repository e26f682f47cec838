// The undo history (scene/Edit.h's History): steps of applied edits and their inverses; a drag's
// frames merge into one step, a brush stroke's dabs group into one.
#include <algorithm>

#include "scene/Edit.h"

namespace scree {

// [SECTION] History
namespace {
// Edits of the timeline's keys, spreads and tracks (what a key drag is made of).
bool keyEdits(const Edit& e) {
    if (const auto* b = std::get_if<EditBatch>(&e.op)) return std::all_of(b->edits.begin(), b->edits.end(), keyEdits);
    return std::holds_alternative<InsertKey>(e.op) || std::holds_alternative<EraseKey>(e.op) || std::holds_alternative<SetKey>(e.op) ||
           std::holds_alternative<SetSpread>(e.op) || std::holds_alternative<InsertTrack>(e.op) || std::holds_alternative<EraseTrack>(e.op);
}
void flatten(Edit e, std::vector<Edit>& out) {
    if (auto* b = std::get_if<EditBatch>(&e.op)) {
        for (Edit& x : b->edits) flatten(std::move(x), out);
        return;
    }
    out.push_back(std::move(e));
}
bool sameKey(const Edit& a, const Edit& b) {
    const auto* x = std::get_if<SetKey>(&a.op);
    const auto* y = std::get_if<SetKey>(&b.op);
    return x && y && x->track == y->track && x->key == y->key;
}
}  // namespace

bool History::wouldMerge(const Edit& forward) const {
    if (mUndo.empty() || !mUndo.back().mergeable) return false;
    return sameTargets(mUndo.back().forward, forward) || (keyEdits(mUndo.back().forward) && keyEdits(forward));
}

bool changesNothing(const Edit& forward, const Edit& inverse) {
    std::vector<Edit> f, i;
    flatten(forward, f);
    flatten(inverse, i);
    if (f.empty() || f.size() != i.size()) return false;
    for (size_t k = 0; k < f.size(); ++k) {
        const auto* a = std::get_if<SetProperty>(&f[k].op);
        const auto* b = std::get_if<SetProperty>(&i[f.size() - 1 - k].op);  // a batch's inverse runs backwards
        if (!a || !b || !(a->address == b->address) || !(a->value == b->value)) return false;
    }
    return true;
}

void History::push(Edit forward, Edit inverse, bool merge) {
    mRedo.clear();
    if (merge && !mUndo.empty() && mUndo.back().mergeable) {
        Step& last = mUndo.back();
        if (sameTargets(last.forward, forward)) {
            last.forward = std::move(forward);  // the step keeps its first inverse
            return;
        }
        if (keyEdits(last.forward) && keyEdits(forward)) {
            // A key drag over another key erases it, then brings it back: the frames' edits are
            // relative, so the step is their sequence (its undo: their inverses the other way),
            // a key's set following a set of the same key replacing it.
            const std::string label = last.forward.label;
            std::vector<Edit> f, g;
            flatten(std::move(last.forward), f);
            flatten(std::move(forward), g);
            for (Edit& e : g) {
                if (!f.empty() && sameKey(f.back(), e)) f.back() = std::move(e);
                else f.push_back(std::move(e));
            }
            std::vector<Edit> i, j;
            flatten(std::move(inverse), i);
            flatten(std::move(last.inverse), j);
            for (Edit& e : j) {
                if (!i.empty() && sameKey(i.back(), e)) i.back() = std::move(e);
                else i.push_back(std::move(e));
            }
            last.forward = batch(std::move(f), label);
            last.inverse = batch(std::move(i), label);
            return;
        }
    }
    mUndo.push_back({std::move(forward), std::move(inverse), merge});
}

void History::pushGrouped(Edit forward, Edit inverse, const std::string& label) {
    mRedo.clear();
    if (!mUndo.empty() && mUndo.back().group) {
        Step& s = mUndo.back();
        std::get<EditBatch>(s.forward.op).edits.push_back(std::move(forward));
        auto& inv = std::get<EditBatch>(s.inverse.op).edits;
        inv.insert(inv.begin(), std::move(inverse));
        return;
    }
    Step s{batch({std::move(forward)}, label), batch({std::move(inverse)}, label), false, true};
    mUndo.push_back(std::move(s));
}

void History::seal() {
    if (!mUndo.empty()) mUndo.back().mergeable = false, mUndo.back().group = false;
}

Status History::undo(const Apply& apply) {
    if (mUndo.empty()) return makeError("nothing to undo");
    Step step = mUndo.back();
    Result<Edit> redo = apply(step.inverse);
    if (!redo) return redo.takeError();
    mUndo.pop_back();
    mRedo.push_back({std::move(*redo), std::move(step.inverse), false});
    return okStatus();
}

Status History::redo(const Apply& apply) {
    if (mRedo.empty()) return makeError("nothing to redo");
    Step step = mRedo.back();
    Result<Edit> inverse = apply(step.forward);
    if (!inverse) return inverse.takeError();
    mRedo.pop_back();
    mUndo.push_back({std::move(step.forward), std::move(*inverse), false});
    return okStatus();
}

void History::clear() {
    mUndo.clear();
    mRedo.clear();
}

}  // namespace scree
