// A file browser inside ImGui (a modal): a path field, the folder's sub-folders and matching
// files, Up, New folder, and a file name field when saving. What the user typed wins: a path
// typed into the path field (a file, or a folder to go to) is what Open opens, a name with
// folders in it (or an absolute one) is where Save saves; a file that is not there or cannot be
// read is said in the dialog, which stays open. Returns the chosen path once.
#pragma once
#include <string>
#include <vector>

namespace scree::editor {

class Probe;

class FileBrowser {
public:
    // `extensions`: lower-case, with the dot (".json"); empty: every file.
    void open(const std::string& title, const std::string& startPath, std::vector<std::string> extensions, bool saving);
    bool isOpen() const { return mOpen; }
    // Draws the modal; true (and the path) when the user chose a file.
    bool draw(std::string& chosen, float scale, Probe* probe = nullptr);
    // Why `path` cannot be opened ("" when it can): not there, a folder, not readable.
    static std::string cannotOpen(const std::string& path);

private:
    void list();
    void go(const std::string& dir);
    std::string typedPath() const;  // the path field or the name field as a full path
    bool choose(std::string& chosen);
    std::string mTitle, mDir, mName, mPathField, mError, mFolder;
    std::vector<std::string> mExt, mDirs, mFiles;
    bool mOpen = false, mSaving = false, mJustOpened = false, mNewFolder = false;
};

}  // namespace scree::editor
