// A file browser inside ImGui (a modal): a path field, the folder's sub-folders and matching
// files, Up, and a file name field when saving. Returns the chosen path once.
#pragma once
#include <string>
#include <vector>

namespace scree::editor {

class FileBrowser {
public:
    // `extensions`: lower-case, with the dot (".json"); empty: every file.
    void open(const std::string& title, const std::string& startPath, std::vector<std::string> extensions, bool saving);
    bool isOpen() const { return mOpen; }
    // Draws the modal; true (and the path) when the user chose a file.
    bool draw(std::string& chosen, float scale);

private:
    void list();
    std::string mTitle, mDir, mName, mPathField, mError;
    std::vector<std::string> mExt, mDirs, mFiles;
    bool mOpen = false, mSaving = false, mJustOpened = false;
};

}  // namespace scree::editor
