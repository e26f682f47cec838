// The outliner: the scene's objects (the kinds' "Scene" group, scene/Kinds.h), cameras, layers
// with their counts, visibility and lock, hand-placed rocks and the scattered rocks that have
// overrides; a search field filters by name. Its context menus are the commands of editor/core/
// Menus.cpp; renaming a layer happens in place. Its own state: the filter and the rename field.
#pragma once
#include <string>

#include "Ui.h"

namespace scree::editor {

class OutlinerPanel {
public:
    explicit OutlinerPanel(Ui& ui) : mUi(ui) {}
    void draw();
    void reset() { mRenaming = 0; }

private:
    void sceneObjects();
    void cameras();
    void layers();
    void rocks();
    void layerRow(size_t index, int& moveFrom, int& moveTo);

    Ui& mUi;
    std::string mFilter;
    uint32_t mRenaming = 0;  // the layer being renamed
    std::string mRenameText;
    bool mRenameFocus = false;
};

}  // namespace scree::editor
