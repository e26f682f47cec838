// The open document: the world (scene, presets, instance table), its undo history, its file, and
// whether it has changes that are not saved. Every change goes through apply() so that it can be
// undone; a slider or gizmo drag passes merge = true and seals at the end, so the drag is one
// step. Saving is atomic (core/FileIO.h); autosave writes a recovery file beside the scene
// ("<scene>.recovery"), which the next start offers to recover after a crash and which a save
// or a clean close removes.
//
// Terrain and erosion settings take seconds to rebuild, so their edits go through
// applyInBackground(): the terrain is built on a worker thread (progress, cancel), and the edit is
// applied when it is ready (the world finds the terrain in its cache). The editor stays usable.
#pragma once
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/Progress.h"
#include "core/Result.h"
#include "scene/Edit.h"
#include "world/World.h"

namespace scree::editor {

class Document {
public:
    static Result<std::unique_ptr<Document>> open(const std::string& path);
    // A document from a scene (File > New, tests); `path` may be empty (untitled).
    static Result<std::unique_ptr<Document>> create(Scene scene, const std::string& path = "");
    ~Document();

    World& world() { return *mWorld; }
    const World& world() const { return *mWorld; }
    const Scene& scene() const { return mWorld->scene(); }
    const std::string& path() const { return mPath; }
    std::string displayName() const;  // the file's name, or "untitled"

    // Applies an edit and records it for undo. The error leaves the document as it was.
    Status apply(const Edit& e, bool merge = false);
    // Applies an edit as part of a group that is one undo step (a brush stroke's dabs); seal()
    // ends the group.
    Status applyGrouped(const Edit& e, const std::string& label);
    // The end of a drag or a stroke. A step that changed nothing in the end (a drag back to
    // where it began) is no step: undone and forgotten, the document as clean as before.
    void seal();
    // The open step (a drag) undone and forgotten: the gizmo let go where it was grabbed.
    void discardOpen(bool sealed = false);
    Status undo();
    Status redo();
    // Undoes or redoes until `undoCount` steps are done (the history panel's click).
    Status jumpTo(size_t undoCount);
    const History& history() const { return mHistory; }

    bool dirty() const { return mState != mSavedState; }
    Status save();
    Status saveAs(const std::string& path);  // relative paths in the scene are rewritten for the new folder
    // The presets the scene's "presets" folder must hold for `scenePath`: user presets that are
    // new, changed or from another folder, and built-ins that were edited (saved as the user's,
    // which replace the built-ins). Files of deleted user presets are renamed <name>.json.deleted
    // (nothing is lost). save() and saveAs() call it; the preset panel's Save calls savePreset().
    Status saveUserPresets(const std::string& scenePath);
    Status savePreset(const std::string& name);  // into the scene's presets folder (the scene needs a file)
    bool presetUnsaved(const std::string& name) const;  // differs from its file, or has none in the scene's folder

    // Recovery: the file autosave writes, and whether one is waiting from a crashed session.
    std::string recoveryPath() const;
    // Writes the recovery file (atomic) when there are unsaved changes it does not hold yet.
    Status autosave(bool* wrote = nullptr);
    void removeRecovery() const;
    static std::string recoveryPathFor(const std::string& scenePath);
    static bool hasRecovery(const std::string& scenePath);  // a recovery file newer than the scene
    // Opens the recovery file as the document of `scenePath`: unsaved, so saving writes the scene.
    static Result<std::unique_ptr<Document>> recover(const std::string& scenePath);

    // Background terrain rebuilds.
    static bool needsBackground(const Edit& e);  // terrain noise, erosion or heightmap settings
    Status applyInBackground(const Edit& e);     // starts (or restarts) the rebuild
    // Call every frame: applies the edit of a finished rebuild. Returns true when it applied one.
    Result<bool> pollBackground();
    bool busy() const { return mJob != nullptr; }
    float progress() const;
    void cancelBackground();
    std::string busyLabel() const;
    void waitBackground();  // tests, scripts: until the job is done

private:
    Document() = default;
    // The document as a file holds it: with the playhead as the timeline's "time" (what a render
    // without --time shows, and where the editor opens), like a DCC's current frame. Moving the
    // playhead is not an edit (the document does not change with time).
    Scene forFile(const Scene& s) const;
    struct Job;
    std::unique_ptr<World> mWorld;
    History mHistory;
    std::string mPath;
    uint64_t mState = 0, mSavedState = 0, mNextState = 1, mAutosavedState = 0;
    std::vector<uint64_t> mUndoStates, mRedoStates;  // the state after each step
    std::unique_ptr<Job> mJob;
    void pushed(bool merged);
    void stopJob();
};

// Rewrites a scene's relative file paths so that they name the same files from `newPath`'s folder
// (empty `newPath`: absolute paths, for an untitled document).
void rebaseScenePaths(Scene& scene, const std::string& newPath);

}  // namespace scree::editor
