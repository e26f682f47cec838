// Edits as data: every change to the document is an Edit, and applying one returns its inverse,
// so undo is applying the inverse (docs/ARCHITECTURE.md, "Edits"). The kinds are few on purpose: a property set
// (any address: moving, rotating, scaling an instance, renaming a layer, assigning a preset,
// overriding a scattered instance's position), and inserting or erasing an instance, a layer or a
// layer's override record, moving a layer, and batches of those.
//
//   Result<Edit> undo = applyEdit(scene, &presets, setProperty(*resolveAddress("sun/intensity", scene, &presets), 2.5f));
//   applyEdit(scene, &presets, *undo);   // back as it was, bit for bit
//
// History keeps the applied edits and their inverses; consecutive sets of one property merge
// into one step when asked to (a slider drag is one undo step).
#pragma once
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "core/Property.h"
#include "core/Result.h"
#include "scene/Address.h"
#include "scene/Scene.h"

namespace scree {

struct Edit;

// Sets the property an address names; monostate unsets it (an override inherits again). Setting a
// property of a scattered instance that has no override record creates the record; the inverse
// erases it again.
struct SetProperty {
    Address address;
    PropValue value;
};
struct InsertInstance {
    Instance instance;
    size_t index = 0;  // position in the scene's instance list
};
struct EraseInstance {
    uint32_t id = 0;
};
struct InsertLayer {
    ScatterLayer layer;
    size_t index = 0;
};
struct EraseLayer {
    uint32_t id = 0;
};
struct MoveLayer {  // reorders: the layer goes to `index`
    uint32_t id = 0;
    size_t index = 0;
};
struct InsertOverride {  // a whole override record of a scattered instance
    uint32_t layer = 0;
    InstanceOverride record;
    size_t index = 0;  // position in the layer's override list
};
struct EraseOverride {  // releases a scattered instance: its overrides go, the rules place it again
    uint32_t layer = 0;
    uint32_t candidate = 0;
};
struct InsertCamera {  // a camera (a bookmark of the editor's view)
    Camera camera;
    size_t index = 0;
};
struct EraseCamera {
    std::string name;
};
struct SetTimeline {  // the whole timeline (keys, tracks, settings): scripts and tests; the editor edits keys
    Timeline timeline;
};
// The timeline, a key at a time (anim/Timeline.h): a track is named by its target address, a key
// by its id in the track (Key::id, stable while the document is open; not an index). The keys of
// a track stay sorted by time; a track's rules (strictly increasing times, values of the target's
// type and range, spreads on layers only) are checked once the whole edit (a batch) is applied,
// so a batch may move keys past each other.
struct InsertKey {  // into the track, made (appended, without a spread) when there is none
    std::string track;
    Key key;        // id 0: the track's next free id
};
struct EraseKey {   // a track left without keys goes (the inverse brings it back whole)
    std::string track;
    uint32_t key = 0;
};
struct SetKey {     // a key's time, value, interpolation and tangents; its id stays
    std::string track;
    uint32_t key = 0;
    Key value;
};
struct SetSpread {
    std::string track;
    Spread spread;
};
struct InsertTrack {
    Track track;
    size_t index = 0;  // position in the timeline's tracks
};
struct EraseTrack {
    std::string track;
};
struct InsertPreset {  // a user preset into the library (duplicate, rename)
    DepositPreset preset;
    size_t index = 0;  // position in the library
};
struct ErasePreset {  // refused while a deposit block or a timeline key names it
    std::string name;
};
struct InsertAsset {  // a mesh with its maps (the editor's import)
    AssetDesc asset;
    size_t index = 0;  // position in the scene's assets
};
struct EraseAsset {  // refused while a layer or an instance draws it, and for the last asset
    std::string name;
};
struct EditBatch {
    std::vector<Edit> edits;  // applied in order; the inverse is the inverses in reverse order
};

struct Edit {
    std::variant<SetProperty, InsertInstance, EraseInstance, InsertLayer, EraseLayer, MoveLayer, InsertOverride, EraseOverride, InsertCamera,
                 EraseCamera, SetTimeline, InsertKey, EraseKey, SetKey, SetSpread, InsertTrack, EraseTrack, InsertPreset, ErasePreset, InsertAsset, EraseAsset, EditBatch>
        op;
    std::string label;  // for the history panel: "coverage", "Move 3 rocks", ...
};

// Applies `e` to the document; returns the edit that undoes it. On error nothing changed.
Result<Edit> applyEdit(Scene& scene, PresetLibrary* presets, const Edit& e);

// Convenience constructors.
Edit setProperty(const Address& a, PropValue v, std::string label = "");
Edit addInstance(const Scene& scene, Instance inst);           // appended, with the next free id when inst.id is 0
Edit duplicateInstance(const Scene& scene, uint32_t id);       // a copy with a new id, after the original
Edit addLayer(const Scene& scene, ScatterLayer layer);         // appended, next free id and a unique name
Edit batch(std::vector<Edit> edits, std::string label);
Edit addAsset(const Scene& scene, AssetDesc asset);           // appended; a unique name ("boulder 2") when taken or empty
Edit addCamera(const Scene& scene, Camera camera);             // appended; a unique name ("view 1", ...) when taken or empty

// Whether an edit (or one inside a batch) replaces the whole timeline.
bool touchesTimeline(const Edit& e);
// The tracks (their target addresses) an edit's key, spread and track operations touch, and
// whether it adds or removes a track.
void editTracks(const Edit& e, std::vector<std::string>& tracks, bool* trackSetChanged = nullptr);
// Gives every key without an id (0) the next free id of its track (code that builds timelines
// by hand; the reader numbers the keys of a file 1, 2, 3, ...).
void assignKeyIds(Timeline& t);
void assignKeyIds(Track& t);
uint32_t nextKeyId(const Track& t);
// The key of `track` with id `key`; null when there is none.
const Key* findKey(const Timeline& t, const std::string& track, uint32_t key);
const Track* findTrack(const Timeline& t, const std::string& target);
// Who names preset `name` ("layers/1/deposit/preset"); empty when nobody does.
std::string presetUser(const Scene& scene, const std::string& name);

// Whether an edit changed nothing: a set to the value the property had (its inverse sets the
// same value), or a batch of such sets.
bool changesNothing(const Edit& forward, const Edit& inverse);

// Whether two edits set the same properties (a SetProperty of one address, or batches of such sets
// over the same addresses in the same order): what may merge into one undo step.
bool sameTargets(const Edit& a, const Edit& b);

// The addresses an edit touches (what the world must update): for SetProperty its address, for
// the structural edits the object's address.
void editTargets(const Edit& e, std::vector<Address>& out);

// Undo and redo stacks of applied edits.
class History {
public:
    using Apply = std::function<Result<Edit>(const Edit&)>;
    struct Step {
        Edit forward, inverse;
        bool mergeable = false;
        bool group = false;  // an open group (a brush stroke): later grouped pushes join it
    };
    // Records an edit that was applied (and its inverse). With `merge`, it joins the last step
    // when that one was a mergeable set of the same address, or a batch of sets of the same
    // addresses (a gizmo drag of several rocks); the step keeps the oldest inverse.
    void push(Edit forward, Edit inverse, bool merge = false);
    // Records an edit as part of an open group (a brush stroke: many dabs, one undo step): it joins
    // the last step when that is an open group, else it opens one labelled `label`. seal() closes it.
    void pushGrouped(Edit forward, Edit inverse, const std::string& label);
    bool canUndo() const { return !mUndo.empty(); }
    bool canRedo() const { return !mRedo.empty(); }
    Status undo(const Apply& apply);
    Status redo(const Apply& apply);
    // Whether push(forward, inverse, true) would join the last step (a drag's next frame).
    bool wouldMerge(const Edit& forward) const;
    bool open() const { return !mUndo.empty() && (mUndo.back().mergeable || mUndo.back().group); }
    // Closes the open merge: the next push starts a new step (the end of a drag).
    void seal();
    // Forgets the last redo step (an undone step that changed nothing, dropped).
    void dropRedo() {
        if (!mRedo.empty()) mRedo.pop_back();
    }
    const std::vector<Step>& undoSteps() const { return mUndo; }  // oldest first
    const std::vector<Step>& redoSteps() const { return mRedo; }  // the next redo last
    void clear();

private:
    std::vector<Step> mUndo, mRedo;
};

}  // namespace scree
