// [SECTION] index: Opening · Edits, undo, redo · Saving · User presets · Autosave and recovery · Background rebuilds
#include "Document.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sys/stat.h>

#include "core/FileIO.h"
#include "core/Log.h"
#include "Prefs.h"
#include "world/AssetCache.h"

namespace scree::editor {

namespace fs = std::filesystem;

// A terrain rebuild on a worker thread: the edit, the scene it gives, and the terrain built for it.
struct Document::Job {
    Edit edit;
    Scene scene;  // the document with the edit applied (what the terrain is built for)
    Progress progress;
    std::atomic<bool> done{false};
    Result<Heightfield> result = makeError("not built");
    std::thread thread;
};

// [SECTION] Opening
Result<std::unique_ptr<Document>> Document::open(const std::string& path) {
    Result<std::unique_ptr<World>> w = World::load(path);
    if (!w) return w.takeError();
    std::unique_ptr<Document> d(new Document());
    d->mWorld = std::move(*w);
    d->mPath = path;
    return d;
}

Result<std::unique_ptr<Document>> Document::create(Scene scene, const std::string& path) {
    if (!path.empty()) scene.path = path;
    Result<std::unique_ptr<World>> w = World::create(std::move(scene));
    if (!w) return w.takeError();
    std::unique_ptr<Document> d(new Document());
    d->mWorld = std::move(*w);
    d->mPath = path;
    return d;
}

Document::~Document() { stopJob(); }

std::string Document::displayName() const { return mPath.empty() ? std::string("untitled") : fs::path(mPath).filename().string(); }

// [SECTION] Edits, undo, redo
void Document::pushed(bool merged) {
    mRedoStates.clear();
    const uint64_t s = mNextState++;
    if (merged && !mUndoStates.empty() && mUndoStates.size() == mHistory.undoSteps().size()) mUndoStates.back() = s;
    else mUndoStates.push_back(s);
    mState = s;
}

Status Document::apply(const Edit& e, bool merge) {
    Result<Edit> inverse = mWorld->apply(e);
    if (!inverse) return inverse.takeError();
    if (!merge && changesNothing(e, *inverse)) return okStatus();  // the value it had: no step
    const size_t before = mHistory.undoSteps().size();
    mHistory.push(e, std::move(*inverse), merge);
    pushed(mHistory.undoSteps().size() == before);
    return okStatus();
}

void Document::seal() {
    const bool open = mHistory.open();
    mHistory.seal();
    if (!open) return;
    // The document before the step (its inverse applied to a copy) and after, as their files.
    const History::Step& step = mHistory.undoSteps().back();
    Scene before = mWorld->scene();
    PresetLibrary presets = mWorld->presets();
    if (!applyEdit(before, &presets, step.inverse)) return;
    if (serializeScene(before) != serializeScene(mWorld->scene())) return;
    for (size_t i = 0; i < presets.size(); ++i)
        if (presets.presets()[i].origin != PresetOrigin::Builtin &&
            (!mWorld->presets().find(presets.presets()[i].name) || serializePreset(presets.presets()[i]) != serializePreset(*mWorld->presets().find(presets.presets()[i].name))))
            return;
    if (presets.size() != mWorld->presets().size()) return;
    discardOpen(true);
}

void Document::discardOpen(bool sealed) {
    if (!sealed && !mHistory.open()) return;
    mHistory.seal();
    if (!mHistory.canUndo() || !undo()) return;
    mHistory.dropRedo();
    mRedoStates.pop_back();
}

Status Document::applyGrouped(const Edit& e, const std::string& label) {
    Result<Edit> inverse = mWorld->apply(e);
    if (!inverse) return inverse.takeError();
    const size_t before = mHistory.undoSteps().size();
    mHistory.pushGrouped(e, std::move(*inverse), label);
    pushed(mHistory.undoSteps().size() == before);
    return okStatus();
}

Status Document::undo() {
    if (!mHistory.canUndo()) return makeError("nothing to undo");
    if (Status s = mHistory.undo([&](const Edit& e) { return mWorld->apply(e); }); !s) return s;
    mRedoStates.push_back(mUndoStates.back());
    mUndoStates.pop_back();
    mState = mUndoStates.empty() ? 0 : mUndoStates.back();
    return okStatus();
}

Status Document::redo() {
    if (!mHistory.canRedo()) return makeError("nothing to redo");
    if (Status s = mHistory.redo([&](const Edit& e) { return mWorld->apply(e); }); !s) return s;
    mUndoStates.push_back(mRedoStates.back());
    mRedoStates.pop_back();
    mState = mUndoStates.back();
    return okStatus();
}

Status Document::jumpTo(size_t undoCount) {
    while (mHistory.undoSteps().size() > undoCount)
        if (Status s = undo(); !s) return s;
    while (mHistory.undoSteps().size() < undoCount && mHistory.canRedo())
        if (Status s = redo(); !s) return s;
    return okStatus();
}

// [SECTION] Saving
Scene Document::forFile(const Scene& s) const {
    Scene copy = s;
    copy.timeline.time = std::clamp(mWorld->time(), 0.f, std::max(copy.timeline.duration, 0.f));
    return copy;
}

Status Document::save() {
    if (mPath.empty()) return makeError("the document has no file yet: use Save As");
    if (Status s = saveScene(forFile(mWorld->scene()), mPath); !s) return s;
    if (Status s = saveUserPresets(mPath); !s) return s;
    mSavedState = mState;
    removeRecovery();
    return okStatus();
}

void rebaseScenePaths(Scene& s, const std::string& newPath) {
    const fs::path newDir = newPath.empty() ? fs::current_path() : fs::absolute(fs::path(newPath)).parent_path();
    auto rebase = [&](std::string& p) {
        if (p.empty() || fs::path(p).is_absolute()) return;
        const fs::path abs = fs::absolute(fs::path(s.resolve(p))).lexically_normal();
        p = newPath.empty() ? abs.string() : abs.lexically_relative(newDir).string();
        if (p.empty()) p = abs.string();
    };
    auto textures = [&](SurfaceTextures& t) {
        for (std::string* p : {&t.diffuse, &t.specular, &t.normal, &t.cavity, &t.detailDiffuse, &t.detailNormal, &t.diffuseSpecular, &t.normalCavity, &t.detailPacked})
            rebase(*p);
    };
    for (AssetDesc& a : s.assets) {
        rebase(a.mesh);
        textures(a.textures);
    }
    textures(s.terrainTextures);
    rebase(s.terrainHeightmap);
    for (std::string* p : {&s.depositTextures.diffuse, &s.depositTextures.normal, &s.depositTextures.specular}) rebase(*p);
    for (ScatterLayer& L : s.layers) rebase(L.densityMask);
    for (Track& t : s.timeline.tracks) rebase(t.spread.image);
    s.path = newPath;
}

Status Document::saveAs(const std::string& path) {
    if (path.empty()) return makeError("Save As: no file name");
    Scene copy = forFile(mWorld->scene());
    const std::string oldRecovery = mPath.empty() ? std::string() : recoveryPath();
    rebaseScenePaths(copy, path);
    if (Status s = saveScene(copy, path); !s) return s;
    if (Status s = saveUserPresets(path); !s) return s;
    // The world follows the file (its paths now relative to the new folder); the history keeps
    // its steps, which name addresses, not paths.
    if (Status s = mWorld->reset(std::move(copy)); !s) return s;
    if (!oldRecovery.empty()) std::remove(oldRecovery.c_str());
    mPath = path;
    mSavedState = mState;
    removeRecovery();
    return okStatus();
}

// [SECTION] User presets
bool Document::presetUnsaved(const std::string& name) const {
    const DepositPreset* p = mWorld->presets().find(name);
    if (!p) return false;
    const std::string folder = mPath.empty() ? std::string() : userPresetDirectory(mPath);
    if (p->origin != PresetOrigin::Builtin && (folder.empty() || p->path.empty() ||
                                               fs::absolute(fs::path(p->path)).parent_path().lexically_normal() != fs::absolute(fs::path(folder)).lexically_normal()))
        return true;
    if (p->path.empty()) return true;
    Result<DepositPreset> disk = loadPreset(p->path);
    return !disk || serializePreset(*disk) != serializePreset(*p);
}

Status Document::saveUserPresets(const std::string& scenePath) {
    const std::string folder = userPresetDirectory(scenePath);
    const fs::path dir = fs::absolute(fs::path(folder)).lexically_normal();
    std::vector<std::string> names;
    for (const DepositPreset& p : mWorld->presets().presets()) {
        names.push_back(p.name);
        bool need = false;
        if (p.origin == PresetOrigin::Builtin) {
            Result<DepositPreset> disk = p.path.empty() ? Result<DepositPreset>(makeError("")) : loadPreset(p.path);
            need = !disk || serializePreset(*disk) != serializePreset(p);
        } else {
            const bool here = !p.path.empty() && fs::absolute(fs::path(p.path)).parent_path().lexically_normal() == dir;
            if (!here) need = true;
            else {
                Result<DepositPreset> disk = loadPreset(p.path);
                need = !disk || serializePreset(*disk) != serializePreset(p);
            }
        }
        if (need)
            if (Status s = mWorld->savePreset(p.name, folder); !s) return s;
    }
    // Deleted user presets: their files step aside (renamed, not removed).
    std::error_code ec;
    if (fs::is_directory(dir, ec))
        for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
            if (!e.is_regular_file() || e.path().extension() != ".json") continue;
            const std::string stem = e.path().stem().string();
            if (std::find(names.begin(), names.end(), stem) != names.end()) continue;
            std::error_code rc;
            fs::rename(e.path(), fs::path(e.path().string() + ".deleted"), rc);
            if (rc) return makeError(e.path().string() + ": cannot set the deleted preset's file aside (" + rc.message() + ")");
        }
    return okStatus();
}

Status Document::savePreset(const std::string& name) {
    if (mPath.empty()) return makeError("save the scene first: presets go into the \"presets\" folder beside it");
    return mWorld->savePreset(name, userPresetDirectory(mPath));
}

// [SECTION] Autosave and recovery
std::string Document::recoveryPathFor(const std::string& scenePath) {
    if (scenePath.empty()) return (fs::path(stateDir()) / "untitled.recovery").string();
    return scenePath + ".recovery";
}

std::string Document::recoveryPath() const { return recoveryPathFor(mPath); }

Status Document::autosave(bool* wrote) {
    if (wrote) *wrote = false;
    // Nothing unsaved, or nothing new since the last autosave: no write.
    if (!dirty() || mState == mAutosavedState) return okStatus();
    const std::string p = recoveryPath();
    std::error_code ec;
    fs::create_directories(fs::path(p).parent_path(), ec);
    if (Status s = writeFileAtomic(p, serializeScene(forFile(mWorld->scene()))); !s) return s;
    mAutosavedState = mState;
    if (wrote) *wrote = true;
    return okStatus();
}

void Document::removeRecovery() const {
    const std::string p = recoveryPath();
    std::remove(p.c_str());
    std::remove((p + ".bak").c_str());
}

bool Document::hasRecovery(const std::string& scenePath) {
    struct stat r{}, s{};
    if (::stat(recoveryPathFor(scenePath).c_str(), &r) != 0) return false;
    if (scenePath.empty() || ::stat(scenePath.c_str(), &s) != 0) return true;
    return r.st_mtim.tv_sec > s.st_mtim.tv_sec || (r.st_mtim.tv_sec == s.st_mtim.tv_sec && r.st_mtim.tv_nsec >= s.st_mtim.tv_nsec);
}

Result<std::unique_ptr<Document>> Document::recover(const std::string& scenePath) {
    const std::string rp = recoveryPathFor(scenePath);
    Result<std::string> text = readTextFile(rp, kMaxSceneFileBytes);
    if (!text) return text.takeError();
    // Parsed as if it were the scene (its relative paths are the scene's: it sits beside it).
    Result<Scene> s = parseScene(*text, scenePath.empty() ? rp : scenePath);
    if (!s) return makeError(rp + ": " + s.error());
    Result<std::unique_ptr<Document>> d = create(std::move(*s), scenePath);
    if (!d) return d.takeError();
    (*d)->mState = (*d)->mNextState++;  // unsaved: the recovered changes are not in the scene file
    return d;
}

// [SECTION] Background rebuilds
bool Document::needsBackground(const Edit& e) {
    std::vector<Address> targets;
    editTargets(e, targets);
    for (const Address& a : targets)
        if (const BlockDesc* b = a.desc().block(a.block, a.property); b && b->background && a.isProperty())
            if (a.property != "texture_tiling") return true;
    return false;
}

Status Document::applyInBackground(const Edit& e) {
    stopJob();
    auto job = std::make_unique<Job>();
    job->edit = e;
    job->scene = mWorld->scene();
    PresetLibrary presets = mWorld->presets();
    Result<Edit> inv = applyEdit(job->scene, &presets, e);
    if (!inv) return inv.takeError();
    Job* j = job.get();
    j->thread = std::thread([j] {
        ProgressScope scope(&j->progress);
        j->result = buildTerrain(j->scene);
        j->done = true;
    });
    mJob = std::move(job);
    return okStatus();
}

void Document::stopJob() {
    if (!mJob) return;
    mJob->progress.cancel = true;
    if (mJob->thread.joinable()) mJob->thread.join();
    mJob.reset();
}

void Document::cancelBackground() { stopJob(); }

float Document::progress() const { return mJob ? mJob->progress.fraction.load() : 0.f; }

std::string Document::busyLabel() const { return mJob ? "Rebuilding the terrain (" + mJob->edit.label + ")" : std::string(); }

void Document::waitBackground() {
    if (mJob && mJob->thread.joinable()) mJob->thread.join();
}

Result<bool> Document::pollBackground() {
    if (!mJob || !mJob->done) return false;
    if (mJob->thread.joinable()) mJob->thread.join();
    std::unique_ptr<Job> job = std::move(mJob);
    if (!job->result) return makeError(job->result.error());
    mWorld->adoptTerrain(job->scene, std::make_shared<const Heightfield>(std::move(*job->result)));
    if (Status s = apply(job->edit); !s) return s.takeError();
    return true;
}

}  // namespace scree::editor
