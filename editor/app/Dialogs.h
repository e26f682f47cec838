// The editor's dialogs: the file browser (open, save as, a screenshot's file, a path property),
// the unsaved-changes and recovery questions, the screenshot settings, the preferences, and the
// command palette (Ctrl+P, F3: fuzzy search over every command, its binding and why it cannot
// run now; Enter runs the highlighted one). Each opens when the session asks for it
// (Session::ui.dialog) and answers through commands.
#pragma once
#include <string>
#include <vector>

#include "FileBrowser.h"
#include "Ui.h"

namespace scree::editor {

class Dialogs {
public:
    explicit Dialogs(Ui& ui) : mUi(ui) {}
    void draw();
    void reset() { mPaletteOpen = false; }
    // A path property's file picker: `edit` is made with the chosen file (its value replaced).
    void choosePath(const std::string& title, const std::string& start, Edit edit);
    bool paletteOpen() const { return mPaletteOpen; }
    void closeAll();

private:
    enum class Purpose { None, Open, SaveAs, ScreenshotFile, Path, ImportAsset, Export };
    void browser();
    void unsaved();
    void recovery();
    void screenshot();
    void preferences();
    void palette();
    void openBrowser(const std::string& title, const std::string& start, std::vector<std::string> ext, bool saving, Purpose p);

    Ui& mUi;
    FileBrowser mBrowser;
    Purpose mPurpose = Purpose::None;
    Edit mPathEdit;
    bool mPrefsOpen = false, mShotOpen = false, mPaletteOpen = false, mPaletteFocus = false;
    int mShotW = 1920, mShotH = 1080, mShotSamples = 4;
    std::string mShotPath;
    std::string mQuery;
    int mPick = 0;  // the palette's highlighted row
};

}  // namespace scree::editor
