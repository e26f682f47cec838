// The panels under the viewport besides the timeline: the history (click a step to go there),
// the messages (repeats collapse with a count), and the keys (the keymap as it is: commands by
// family with their chords, and the navigation). And the status bar.
#pragma once
#include "Ui.h"

namespace scree::editor {

class HistoryPanel {
public:
    explicit HistoryPanel(Ui& ui) : mUi(ui) {}
    void draw();

private:
    Ui& mUi;
};

class MessagesPanel {
public:
    explicit MessagesPanel(Ui& ui) : mUi(ui) {}
    void draw();

private:
    Ui& mUi;
    size_t mSeen = 0;  // messages shown when the panel last drew (it scrolls to a new one)
};

class KeysPanel {
public:
    explicit KeysPanel(Ui& ui) : mUi(ui) {}
    void draw();

private:
    Ui& mUi;
};

class ViewportPanel;
class StatusBar {
public:
    StatusBar(Ui& ui, const ViewportPanel& viewport) : mUi(ui), mViewport(viewport) {}
    void draw(double frameMs);
    bool busyShown() const { return mBusyShown; }  // the spinner was drawn this frame

private:
    Ui& mUi;
    const ViewportPanel& mViewport;
    bool mBusyShown = false;
};

}  // namespace scree::editor
