// The preset library panel: every preset (built-in and the user's) as a thumbnail the engine
// renders — the scene's rock on a patch of ground, with that preset — cached by the preset's
// content, so a thumbnail is rendered again only when its preset changes. Selecting one puts its
// parameters in the inspector, over a large live preview that turns with the mouse and has a
// coverage slider (and a sweep) over the whole range. Duplicate, rename, delete, save and give a
// preset are commands (preset.*). The preview is a second, tiny world (its own renderer) that
// takes the document's presets, edits included, whenever they change.
#pragma once
#include <map>
#include <memory>
#include <string>

#include "Ui.h"
#include "render/RenderTarget.h"
#include "render/UiImage.h"

namespace scree::editor {

class PresetPanel {
public:
    explicit PresetPanel(Ui& ui) : mUi(ui) {}
    void draw();
    void reset();  // a new document: its rock, its presets
    // The inspector's large preview of a selected preset, and a texture slot's thumbnail.
    void preview(const std::string& name);
    void textureThumbnail(const std::string& path);
    bool unsaved(const std::string& name);  // the document's answer, cached per revision and save (it reads the file)

private:
    Status ensurePreview();
    void refreshThumbnails();  // renders stale thumbnails (a few per frame)
    Status renderInto(const std::string& preset, float coverage, float yaw, float pitch, RenderTarget& target);
    void operations(const std::string& selected);

    Ui& mUi;
    std::unique_ptr<World> mWorld;
    std::unique_ptr<Renderer> mRenderer;
    bool mFailed = false;
    struct Thumb {
        std::string key;
        std::unique_ptr<RenderTarget> target;
    };
    std::map<std::string, Thumb> mThumbs;
    std::unique_ptr<RenderTarget> mPreviewTarget;
    std::string mPreviewKey;
    float mYaw = 0.7f, mPitch = 0.32f, mCoverage = -1.f;  // -1: the preset's own
    bool mSweep = false;
    double mSweepStart = 0.0;
    enum class Naming { None, Rename, Duplicate } mNaming = Naming::None;  // the name field is open
    std::string mName;
    bool mNameFocus = false;
    std::map<std::string, std::unique_ptr<UiImage>> mTexThumbs;  // by path (null: failed)
    struct Unsaved {
        uint64_t revision = 0, saves = 0;
        bool unsaved = false;
    };
    std::map<std::string, Unsaved> mUnsaved;
};

}  // namespace scree::editor
