// [SECTION] index: Messages · Files · Edits · View · Tools · Timeline
#include "Session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "Commands.h"
#include "anim/Curve.h"

namespace scree::editor {

namespace fs = std::filesystem;

const char* toolName(Tool t) {
    static const char* names[] = {"Select", "Paint rocks", "Erase rocks", "Paint deposit"};
    return names[int(t)];
}

Session::Session() = default;
Session::~Session() {
    mImport.reset();
    if (mDoc) mDoc->cancelBackground();
}

// [SECTION] Messages
void Session::pushMessage(const std::string& text, bool error) {
    // The same message again (a refused value while a slider drags) shows once, with a count.
    if (!mMessages.empty() && mMessages.back().text == text && mMessages.back().error == error) {
        mMessages.back().count++;
        mMessages.back().time = clock;
    } else {
        mMessages.push_back({text, error, 1, clock});
        if (mMessages.size() > 500) mMessages.erase(mMessages.begin());
    }
}

void Session::message(const std::string& text, bool error) {
    const bool repeat = !mMessages.empty() && mMessages.back().text == text && mMessages.back().error == error;
    pushMessage(text, error);
    mStatus = text;
    mStatusUntil = clock + 6.0;
    // Scripts: errors on stderr (one line each), the rest on stdout; a repeat is not printed again.
    if (repeat) return;
    if (error) std::fprintf(stderr, "error: %s\n", text.c_str());
    else if (scripted) std::printf("%s\n", text.c_str());
}

void Session::status(const std::string& text, double seconds) {
    mStatus = text;
    mStatusUntil = clock + seconds;
}

// [SECTION] Files
void Session::adopt(std::unique_ptr<Document> d) {
    if (mImport) {
        message("Import of " + mImport->mesh() + " cancelled: another level was opened");
        mImport.reset();
    }
    if (mDoc) mDoc->cancelBackground();
    mDoc = std::move(d);
    selection.clear();
    view.hiddenLayers.clear();
    view.lockedLayers.clear();
    view.hiddenRevision++;
    view.dirty = true;
    view.interacting = false;
    mAutosaveClock = 0.0;
    timeline.keys.clear();
    timeline.play.playing = false;
    timeline.exact = mDoc->world().time();
    timeline.curveTrack.clear();
    timeline.ruler = {};
    ui.renameLayer = 0;
    if (host) host->documentAdopted();
}

Status Session::openDocument(const std::string& path, bool offerRecovery, bool report) {
    Result<std::unique_ptr<Document>> d = Document::open(path);
    if (!d) {
        if (mDoc && report) message(d.error(), true);  // at start (and in scripts) the caller reports it: one line
        return d.takeError();
    }
    adopt(std::move(*d));
    const Scene& s = scene();
    camera = s.cameras.empty() ? ViewCamera{} : ViewCamera::fromCamera(s.cameras.front());
    if (s.cameras.empty()) {
        const Bounds b = worldBounds(world());
        camera.frame(b.center, b.radius);
    }
    prefs.addRecent(path);
    savePreferences();
    message("Opened " + path);
    if (s.version < kSceneVersion)
        message(path + ": a version " + std::to_string(s.version) + " level; saving it writes version " + std::to_string(kSceneVersion) + " (older Scree versions cannot read that)");
    ui.recoveryOffered = offerRecovery && Document::hasRecovery(path);
    if (ui.recoveryOffered) {
        ui.offerRecovery = true;
        ui.pendingPath = path;
    }
    return okStatus();
}

void Session::newDocument() {
    Result<Scene> s = loadScene(SCREE_DEFAULT_SCENE);
    if (!s) {
        message(s.error(), true);
        return;
    }
    // The default level's terrain, sun, sky and rock; no layers, rocks or animation.
    rebaseScenePaths(*s, "");
    s->layers.clear();
    s->instances.clear();
    s->timeline = Timeline{};
    ScatterLayer L;
    L.name = "boulders";
    L.density = 1.f;
    L.spacing = 3.f;
    L.scale = {0.6f, 1.4f};
    L.slope = {0.f, 40.f};
    L.id = 1;
    s->layers.push_back(L);
    s->path.clear();
    Result<std::unique_ptr<Document>> d = Document::create(std::move(*s), "");
    if (!d) {
        message(d.error(), true);
        return;
    }
    adopt(std::move(*d));
    message("New level");
}

bool Session::save() {
    if (mDoc->path().empty()) {
        ui.dialog = Dialog::SaveAs;
        ui.dialogPath = fs::current_path().string() + "/level.json";
        return false;
    }
    if (Status s = mDoc->save(); !s) {
        message(s.error(), true);
        return false;
    }
    ++mSaves;
    message("Saved " + mDoc->path());
    return true;
}

bool Session::saveAs(const std::string& path) {
    if (Status s = mDoc->saveAs(path); !s) {
        message(s.error(), true);
        return false;
    }
    ++mSaves;
    prefs.addRecent(path);
    savePreferences();
    message("Saved " + path);
    if (!mDoc->dirty() && ui.pending != CloseAction::None) doPending();
    return true;
}

void Session::requestClose(CloseAction action, const std::string& path) {
    ui.pending = action;
    ui.pendingPath = path;
    if (mDoc && mDoc->dirty()) ui.askUnsaved = true;
    else doPending();
}

void Session::doPending() {
    const CloseAction a = ui.pending;
    ui.pending = CloseAction::None;
    if (a == CloseAction::None) return;
    if (mDoc) mDoc->removeRecovery();
    if (a == CloseAction::Quit) quit = true;
    else if (a == CloseAction::Open) (void)openDocument(ui.pendingPath);  // a refusal is in the messages already
    else newDocument();
}

void Session::answerUnsaved(Answer a) {
    ui.askUnsaved = false;
    if (a == Answer::Save) {
        if (save()) doPending();
    } else if (a == Answer::Discard) {
        doPending();
    } else {
        ui.pending = CloseAction::None;
    }
}

void Session::recoverNow() {
    ui.recoveryOffered = false;
    Result<std::unique_ptr<Document>> d = Document::recover(ui.pendingPath);
    if (!d) {
        message(d.error(), true);
        return;
    }
    adopt(std::move(*d));
    message("Recovered the autosave of " + ui.pendingPath + " (not saved yet)");
}

void Session::discardRecovery() {
    ui.recoveryOffered = false;
    std::remove(Document::recoveryPathFor(ui.pendingPath).c_str());
    message("Discarded the autosave of " + ui.pendingPath);
}

void Session::autosaveTick(double dt) {
    mAutosaveClock += dt;
    if (prefs.autosaveSeconds <= 0.f || mAutosaveClock < prefs.autosaveSeconds) return;
    mAutosaveClock = 0.0;
    bool wrote = false;
    if (Status s = mDoc->autosave(&wrote); !s) message("autosave: " + s.error(), true);
    else if (wrote) message("Autosaved to " + mDoc->recoveryPath());
}

Status Session::autosaveNow() {
    mAutosaveClock = 0.0;
    bool wrote = false;
    Status s = mDoc->autosave(&wrote);
    if (!s) message("autosave: " + s.error(), true);
    else if (wrote) message("Autosaved to " + mDoc->recoveryPath());
    else status(mDoc->dirty() ? "The autosave is up to date" : "Nothing unsaved to autosave");
    return s;
}

void Session::applyPreferences(const Prefs& p) {
    const bool navigation = p.navigation != prefs.navigation || p.keys != prefs.keys;
    prefs = p;
    if (commands && (navigation || keymap.bindings().empty())) {
        keymap = Keymap::defaults(*commands, prefs.navigation);
        for (const std::string& problem : keymap.applyOverrides(prefs.keys, *commands, prefsPath())) message(problem, true);
    }
    view.dirty = true;
}

void Session::savePreferences() {
    if (!scripted) (void)savePrefs(prefs, prefsPath());
}

// [SECTION] Edits
Status Session::tryEdit(const Edit& e, bool merge) {
    // The rocks of each layer before: an edit of one layer (a rock moved, a rule) can make room
    // for rocks of later layers, or take it; said in the status, never silently.
    auto counts = [&] {
        std::vector<std::pair<uint32_t, size_t>> c;
        const InstanceTable& t = world().table();
        for (size_t i = 0; i < scene().layers.size() && i + 1 < t.layerBegin.size(); ++i) c.push_back({scene().layers[i].id, t.layerBegin[i + 1] - t.layerBegin[i]});
        return c;
    };
    const bool background = Document::needsBackground(e);
    // A drag's frames count from where the drag began.
    if (!background && !(merge && mDoc->history().wouldMerge(e))) mLayerCounts = counts();
    const std::vector<std::pair<uint32_t, size_t>>& before = mLayerCounts;
    Status s = background ? mDoc->applyInBackground(e) : mDoc->apply(e, merge);
    if (!s) {
        const bool again = mRefusal.text == s.error() && frames - mRefusal.frame <= 2;
        mRefusal = {s.error(), frames};
        if (again) status(s.error());
        else message(s.error(), true);
        return s;
    }
    mRefusal = {};
    if (background) return s;
    std::vector<Address> targets;
    editTargets(e, targets);
    std::string said;
    for (const auto& [id, n] : counts()) {
        const bool edited = std::any_of(targets.begin(), targets.end(), [&](const Address& a) {
            return (a.kind == ObjectKind::Layer || a.kind == ObjectKind::LayerInstance) && a.id == id;
        });
        const auto was = std::find_if(before.begin(), before.end(), [&](const auto& b) { return b.first == id; });
        if (edited || was == before.end() || was->second == n) continue;
        const int li = scene().layerIndex(id);
        const std::string name = li >= 0 ? scene().layers[size_t(li)].name : std::string("rocks");
        if (n > was->second) said += (said.empty() ? "" : "; ") + std::to_string(n - was->second) + " " + name + " placed where it was";
        else said += (said.empty() ? "" : "; ") + std::to_string(was->second - n) + " " + name + " removed (no room now)";
    }
    if (!said.empty()) status(said);
    return s;
}

void Session::deferEdit(Edit e, bool merge, std::string what) {
    if (mDeferred && !(merge && sameTargets(mDeferred->edit, e))) (void)applyDeferred();  // another edit: the waiting one first
    mDeferred = Deferred{std::move(e), merge};
    mBusy = std::move(what);
}

bool Session::applyDeferred() {
    if (!mDeferred) {
        mBusy.clear();
        return false;
    }
    Deferred d = std::move(*mDeferred);
    mDeferred.reset();
    (void)tryEdit(d.edit, d.merge);
    mBusy.clear();
    return true;
}

void Session::undo() {
    if (mDeferred) applyDeferred(), mDoc->seal();
    if (view.interacting || !mDoc->history().canUndo()) return;
    const std::string label = mDoc->history().undoSteps().back().forward.label;
    if (Status s = mDoc->undo(); !s) message(s.error(), true);
    else message("Undo " + label);
    selection.prune(world());
    pruneKeys();
}

void Session::redo() {
    if (view.interacting || !mDoc->history().canRedo()) return;
    const std::string label = mDoc->history().redoSteps().back().forward.label;
    if (Status s = mDoc->redo(); !s) message(s.error(), true);
    else message("Redo " + label);
    selection.prune(world());
    pruneKeys();
}

Status Session::jumpTo(size_t undoCount) {
    Status s = mDoc->jumpTo(undoCount);
    if (!s) message(s.error(), true);
    selection.prune(world());
    pruneKeys();
    return s;
}

// [SECTION] View
void Session::frameSelection() {
    const Bounds b = boundsOf(world(), selection.items());
    if (!b.valid) return frameAll();  // nothing to frame: as Home frames the level, exactly
    camera.frame(b.center, b.radius);
}

void Session::frameAll() {
    const Bounds b = worldBounds(world());
    camera.frame(b.center, b.radius * 0.8f);
}

void Session::bookmarkView() {
    Edit e = addCamera(scene(), camera.toCamera(""));
    if (tryEdit(e)) message(e.label + " (saved with the scene as a camera)");
}

Status Session::lookThrough(const std::string& name) {
    const Camera* c = scene().findCamera(name);
    if (!c || name.empty()) return makeError("no camera named \"" + name + "\"");
    camera = ViewCamera::fromCamera(*c);
    moved();
    return okStatus();
}

void Session::setHidden(uint32_t layer, bool hidden) {
    if (hidden) view.hiddenLayers.insert(layer);
    else view.hiddenLayers.erase(layer);
    view.hiddenRevision++;
    view.dirty = true;
}

void Session::setLocked(uint32_t layer, bool locked) {
    if (locked) view.lockedLayers.insert(layer);
    else view.lockedLayers.erase(layer);
}

// [SECTION] Tools
void Session::setTool(Tool t) {
    view.tool = t;
    view.dirty = true;
}

void Session::setGizmo(GizmoMode m) {
    view.gizmo = m;
    setTool(Tool::Select);
}

uint32_t Session::currentLayer() const {
    const Scene& s = scene();
    for (const Address& a : selection.items())
        if ((a.kind == ObjectKind::Layer || a.kind == ObjectKind::LayerInstance) && s.layerIndex(a.id) >= 0) return a.id;
    if (s.layerIndex(brush.layerChoice) >= 0) return brush.layerChoice;
    return s.layers.empty() ? 0 : s.layers.front().id;
}

Status Session::addRock() {
    // Where the view's centre meets the ground (else 10 m ahead), resting on it: one step.
    glm::vec3 o, d;
    const glm::vec2 size = glm::max(view.size, glm::vec2(16.f));
    viewRay(viewProjection(camera, size), size, size * 0.5f, o, d);
    const World& w = world();
    std::optional<glm::vec3> hit = w.terrain() ? raycastTerrain(*w.terrain(), o, d) : std::nullopt;
    Instance inst;
    inst.position = hit ? *hit + glm::vec3(0.f, restHeight(w, glm::quat(1.f, 0.f, 0.f, 0.f), glm::vec3(1.f)), 0.f) : o + d * 10.f;
    Edit e = addInstance(scene(), inst);
    e.label = "Add rock";
    const uint32_t id = std::get<InsertInstance>(e.op).instance.id;
    if (Status s = tryEdit(e); !s) return s;
    selection.set({Address::instance(id)});
    message("Added rock " + std::to_string(id));
    return okStatus();
}

// [SECTION] Timeline
void Session::setPlayhead(float t) {
    const Timeline& tl = scene().timeline;
    t = std::clamp(t, 0.f, std::max(tl.duration, 0.f));
    if (t != world().time()) world().evaluate(t);
    timeline.exact = t;
}

void Session::togglePlay() {
    Playback& p = timeline.play;
    p.playing = !p.playing;
    if (!p.playing) return;
    const Timeline& tl = scene().timeline;
    const float hi = tl.loop.y > tl.loop.x ? tl.loop.y : tl.duration;
    if (world().time() >= hi - 1e-4f && p.speed > 0.f) setPlayhead(tl.loop.y > tl.loop.x ? tl.loop.x : 0.f);
    timeline.exact = world().time();
    timeline.playFrames = 0;
    timeline.playClock = 0.0;
}

void Session::stepFrames(int frames) {
    timeline.play.playing = false;
    const Timeline& tl = scene().timeline;
    setPlayhead(snapToFrame(tl, world().time()) + float(frames) / std::max(tl.fps, 1.f));
}

void Session::playbackTick(double dt) {
    if (!timeline.play.playing) return;
    const Timeline& tl = scene().timeline;
    double exact = timeline.exact;
    const float t = advancePlayhead(timeline.play, tl, timeline.exact, dt, &exact);
    timeline.exact = exact;
    if (t != world().time()) {
        world().evaluate(t);
        ++timeline.playFrames;
    }
    timeline.playClock += dt;
}

Status Session::applyTimeline(const Timeline& after, const std::string& label, bool merge) {
    const Edit e = timelineEdit(scene().timeline, after, label);
    if (const auto* b = std::get_if<EditBatch>(&e.op); b && b->edits.empty()) return okStatus();  // nothing changes: no step
    return tryEdit(e, merge);
}

PropValue valueAtPlayhead(const World& w, const Address& a) {
    // A track's own value at the playhead (a spread track's too, which its rocks play with
    // their offsets), else what the evaluated document holds.
    if (const Track* t = findTrack(w.scene().timeline, a.str()))
        if (Result<TrackTarget> tt = trackTarget(t->target, w.scene()))
            if (Result<Curve> c = tt->property ? Curve::compile(t->keys, *tt->property) : Curve::compileStepped(t->keys)) return c->sample(w.time());
    Result<PropValue> v = readAddress(a, w.evaluated(), &w.presets());
    return v ? *v : PropValue{};
}

Status Session::keyProperty(const Address& a) {
    const World& w = world();
    PropValue v = valueAtPlayhead(w, a);
    // Not set here: the value it is drawn with (inherited) at the playhead.
    if (std::holds_alternative<std::monostate>(v) && a.desc().block(a.block, a.property) && a.desc().block(a.block, a.property)->deposit) {
        if (Result<DepositParams> p = w.depositOf(a.object()); p && a.property != "preset")
            if (const Property* prop = depositProperties().find(a.property)) v = getValue(*prop, &*p);
    }
    if (std::holds_alternative<std::monostate>(v)) return makeError(a.str() + ": no value to key at the playhead");
    const Timeline& tl = scene().timeline;
    const float t = snapToFrame(tl, w.time());
    // An animated property keys the curve's own value, its shape kept; another starts its track.
    const bool animated = trackIndex(tl, a.str()) >= 0;
    const Timeline after = animated ? withKeyOnCurve(tl, scene(), a.str(), t) : withKey(tl, scene(), a.str(), t, v);
    Status s = applyTimeline(after, "Key " + a.property);
    if (s) message("Keyed " + a.str() + " at " + std::to_string(t).substr(0, 5) + " s");
    return s;
}

Status Session::deleteKeyAt(const Address& a) {
    const Timeline& tl = scene().timeline;
    const int ti = trackIndex(tl, a.str());
    const int k = ti < 0 ? -1 : keyNear(tl, size_t(ti), snapToFrame(tl, world().time()));
    if (k < 0) return makeError(a.str() + ": no key at the playhead");
    return applyTimeline(withoutKeys(tl, {{size_t(ti), size_t(k)}}), "Delete key");
}

Status Session::keySelection() {
    if (selection.empty()) return makeError("nothing selected to key");
    const Timeline& tl = scene().timeline;
    const float t = snapToFrame(tl, world().time());
    Timeline out = tl;
    int keyed = 0;
    for (size_t i : tracksOf(tl, selection.items(), false)) {
        Result<Address> a = parseAddress(tl.tracks[i].target);
        if (!a) continue;
        const PropValue v = valueAtPlayhead(world(), *a);
        if (std::holds_alternative<std::monostate>(v)) continue;
        out = withKey(out, scene(), tl.tracks[i].target, t, v);
        ++keyed;
    }
    if (!keyed) {
        // Nothing animated yet: the deposit coverage of what is selected, as it is drawn now.
        for (const Address& obj : selection.items()) {
            const std::optional<Block> b = obj.desc().ownDeposit;
            if (!b || obj.kind == ObjectKind::SceneDeposit) continue;
            const Address a = obj.object().with(*b, "coverage");
            float value = 0.5f;
            if (Result<DepositParams> p = world().depositOf(obj)) value = p->coverage;
            if (const PropValue v = valueAtPlayhead(world(), a); std::holds_alternative<float>(v)) value = std::get<float>(v);
            out = withKey(out, scene(), a.str(), t, value);
            ++keyed;
        }
    }
    if (!keyed) return makeError("nothing of the selection can be keyed");
    Status s = applyTimeline(out, "Key " + std::to_string(keyed) + (keyed == 1 ? " property" : " properties"));
    if (s) message("Keyed " + std::to_string(keyed) + " at " + std::to_string(t).substr(0, 5) + " s");
    return s;
}

std::vector<KeyRef> Session::selectedKeyRefs() const {
    std::vector<KeyRef> out;
    const Timeline& tl = scene().timeline;
    for (const KeyId& k : timeline.keys) {
        const int ti = trackIndex(tl, k.track);
        if (ti < 0) continue;
        const auto& keys = tl.tracks[size_t(ti)].keys;
        for (size_t i = 0; i < keys.size(); ++i)
            if (keys[i].id == k.key) out.push_back({size_t(ti), i});
    }
    return out;
}

void Session::pruneKeys() {
    for (auto it = timeline.keys.begin(); it != timeline.keys.end();)
        if (!findKey(scene().timeline, it->track, it->key)) it = timeline.keys.erase(it);
        else ++it;
}

}  // namespace scree::editor

