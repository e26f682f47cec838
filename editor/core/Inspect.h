// The inspector's model, generated from the property tables: which sections a selection shows,
// each property's value over the selection (or "mixed"), whether a deposit parameter is set here
// or inherited (and then what it inherits), and the edits that set or reset a property on every
// selected object at once (one undo step).
#pragma once
#include <string>
#include <vector>

#include "core/Property.h"
#include "scene/Edit.h"
#include "world/World.h"

namespace scree::editor {

struct Section {
    std::string title;                  // "Transform", "Deposit", "Layer rules", ...
    const PropertyTable* table = nullptr;
    Block block = Block::None;          // the address block (scene/Kinds.h)
    std::vector<Address> objects;       // what it edits
    bool deposit = false;               // an override block: values are set here or inherited
    bool background = false;            // terrain settings: rebuilt on a worker thread
};

// The sections of a selection; objects of different kinds share only what they have in common
// (rocks of both kinds: their deposit).
std::vector<Section> sectionsFor(const World& w, const std::vector<Address>& selection);

struct FieldState {
    PropValue value;        // the first object's value (inherited value when not set)
    bool mixed = false;     // the objects disagree
    bool anySet = true;     // deposit blocks: some object sets it (else every one inherits)
    bool allSet = true;
};
FieldState readField(const World& w, const Section& s, const Property& p);
// The deposit block's preset name ("" inherits) over the section's objects.
FieldState readPreset(const World& w, const Section& s);

Address fieldAddress(const Address& object, const Section& s, const char* property);
Edit setField(const Section& s, const Property& p, const PropValue& v);
Edit setPresetField(const Section& s, const std::string& preset);  // "" inherits again
Edit resetField(const Section& s, const Property& p);  // unset the override: inherit again

// Whether a property is shown (ids and internal fields are not).
bool shownInInspector(const Section& s, const Property& p);

}  // namespace scree::editor
