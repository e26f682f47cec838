// The Assets panel: the level's assets, each with a thumbnail the engine renders (the asset alone
// on a patch of ground, with the level's default preset; cached by the asset's settings), its
// file, its counts and the problems its mesh has (asset/MeshInfo.h, cached by file), and what
// draws it. Import a mesh (the file browser; the bake runs on a worker with a progress bar and
// Cancel), give an asset to the selected layers and hand-placed rocks or to the current layer,
// remove one nothing draws: each a command (asset.*), undoable. Selecting an asset puts its
// mesh, level and maps in the inspector.
#pragma once
#include <map>
#include <memory>
#include <string>

#include "Ui.h"
#include "asset/MeshInfo.h"
#include "render/RenderTarget.h"

namespace scree::editor {

class AssetPanel {
public:
    explicit AssetPanel(Ui& ui) : mUi(ui) {}
    void draw();
    void reset();

private:
    Status renderThumb(const AssetDesc& asset, RenderTarget& target);
    const MeshStats* infoOf(const std::string& path);

    Ui& mUi;
    std::unique_ptr<Renderer> mRenderer;
    bool mFailed = false;
    struct Thumb {
        std::string key;
        std::unique_ptr<RenderTarget> target;
    };
    std::map<std::string, Thumb> mThumbs;  // by asset name
    struct Info {
        bool ok = false;
        std::string error;
        MeshStats stats;
    };
    std::map<std::string, Info> mInfo;  // by resolved mesh path and object
};

}  // namespace scree::editor
