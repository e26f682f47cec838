// The inspector: the selection's properties, generated from the property tables through
// editor/core/Inspect.h (the sections are the kinds' blocks, scene/Kinds.h): a widget per
// property by its type, inherited deposit values as they are drawn at the playhead, a key button
// beside every animatable property (the commands timeline.key and timeline.delete_key_at), a
// layer's counts and repetition section, a preset's live preview. Its own state: the values of a
// background section while they are dragged, the text being typed.
#pragma once
#include <map>
#include <string>

#include "../core/Inspect.h"
#include "Ui.h"

namespace scree::editor {

class Dialogs;
class PresetPanel;
class RepetitionCache;
class ViewportPanel;

class InspectorPanel {
public:
    InspectorPanel(Ui& ui, Dialogs& dialogs, PresetPanel& presets, RepetitionCache& repetition, ViewportPanel& viewport)
        : mUi(ui), mDialogs(dialogs), mPresets(presets), mRepetition(repetition), mViewport(viewport) {}
    void draw();
    void reset() { mPending.clear(), mText.clear(); }

private:
    void heading();
    void section(const Section& sec);
    bool property(const Section& s, const Property& p);
    PropValue onValue(const Section& s, const Property& p) const;
    void keyButton(const Address& a);
    void repetitionSection(uint32_t layer);

    Ui& mUi;
    Dialogs& mDialogs;
    PresetPanel& mPresets;
    RepetitionCache& mRepetition;
    ViewportPanel& mViewport;
    std::map<std::string, PropValue> mPending;  // a background section's value while it is dragged
    std::map<std::string, std::string> mText;   // a text field being typed
};

}  // namespace scree::editor
