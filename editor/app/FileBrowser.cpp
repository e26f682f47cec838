#include "FileBrowser.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "Probe.h"
#include "core/FileIO.h"

namespace scree::editor {

namespace fs = std::filesystem;

void FileBrowser::open(const std::string& title, const std::string& startPath, std::vector<std::string> extensions, bool saving) {
    mTitle = title;
    mExt = std::move(extensions);
    mSaving = saving;
    std::error_code ec;
    fs::path p = fs::absolute(startPath.empty() ? fs::current_path(ec) : fs::path(startPath), ec);
    if (fs::is_directory(p, ec)) {
        mDir = p.string();
        mName.clear();
    } else {
        mDir = p.parent_path().string();
        mName = p.filename().string();
    }
    mPathField = mDir;
    mError.clear();
    mNewFolder = false;
    mOpen = mJustOpened = true;
    list();
}

void FileBrowser::go(const std::string& dir) {
    std::error_code ec;
    mDir = fs::absolute(dir, ec).lexically_normal().string();
    if (mDir.size() > 1 && mDir.back() == '/') mDir.pop_back();
    mPathField = mDir;
    mError.clear();
    list();
}

void FileBrowser::list() {
    mDirs.clear();
    mFiles.clear();
    std::error_code ec;
    for (fs::directory_iterator it(mDir, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code e2;
        if (it->is_directory(e2)) mDirs.push_back(name);
        else if (mExt.empty() || std::find(mExt.begin(), mExt.end(), lowerExtension(name)) != mExt.end()) mFiles.push_back(name);
    }
    if (ec) mError = mDir + ": " + ec.message();
    std::sort(mDirs.begin(), mDirs.end());
    std::sort(mFiles.begin(), mFiles.end());
}

std::string FileBrowser::cannotOpen(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) return path + ": not found";
    if (fs::is_directory(path, ec)) return path + ": a folder, not a file";
    std::ifstream f(path, std::ios::binary);
    if (!f) return path + ": cannot be read (permission denied)";
    return "";
}

std::string FileBrowser::typedPath() const {
    // The path field, when the user typed there (it no longer names the folder shown).
    if (mPathField != mDir && !mPathField.empty()) {
        const fs::path p(mPathField);
        return (p.is_absolute() ? p : fs::path(mDir) / p).lexically_normal().string();
    }
    std::string n = mName;
    if (n.empty()) return "";
    if (mSaving && !mExt.empty() && lowerExtension(n).empty()) n += mExt.front();
    const fs::path p(n);
    return (p.is_absolute() ? p : fs::path(mDir) / p).lexically_normal().string();
}

bool FileBrowser::choose(std::string& chosen) {
    const std::string path = typedPath();
    if (path.empty()) return false;
    std::error_code ec;
    if (fs::is_directory(path, ec)) {  // a folder typed: go there
        go(path);
        return false;
    }
    if (mSaving) {
        const fs::path dir = fs::path(path).parent_path();
        if (!fs::is_directory(dir, ec)) {
            mError = dir.string() + ": no such folder (New folder makes one)";
            return false;
        }
        chosen = path;
        return true;
    }
    if (std::string why = cannotOpen(path); !why.empty()) {
        mError = why;
        return false;
    }
    chosen = path;
    return true;
}

bool FileBrowser::draw(std::string& chosen, float scale, Probe* probe) {
    if (!mOpen) return false;
    if (mJustOpened) {
        ImGui::OpenPopup(mTitle.c_str());
        mJustOpened = false;
    }
    bool done = false;
    auto mark = [&](const char* name, const std::string& text = {}) {
        if (probe) probe->item(name, text);
    };
    ImGui::SetNextWindowSize(ImVec2(640 * scale, 460 * scale), ImGuiCond_Appearing);
    if (ImGui::BeginPopupModal(mTitle.c_str(), &mOpen)) {
        if (probe) probe->set("dialog.title", mTitle);
        if (ImGui::Button("Up")) go(fs::path(mDir).parent_path().string());
        mark("dialog.up");
        ImGui::SameLine();
        if (ImGui::Button("New folder")) mNewFolder = true, mFolder.clear();
        mark("dialog.new_folder");
        ImGui::SameLine();
        ImGui::SetNextItemWidth(-1);
        if (ImGui::InputText("##path", &mPathField, ImGuiInputTextFlags_EnterReturnsTrue)) done = choose(chosen);
        mark("dialog.path", mPathField);
        if (mNewFolder) {
            ImGui::SetNextItemWidth(260 * scale);
            if (ImGui::IsWindowAppearing() || mFolder.empty()) ImGui::SetKeyboardFocusHere();
            const bool enter = ImGui::InputTextWithHint("##folder", "new folder's name", &mFolder, ImGuiInputTextFlags_EnterReturnsTrue);
            mark("dialog.folder_name", mFolder);
            ImGui::SameLine();
            if ((ImGui::Button("Create") || enter) && !mFolder.empty()) {
                std::error_code ec;
                const fs::path made = fs::path(mDir) / mFolder;
                if (mFolder.find('/') != std::string::npos || mFolder == "." || mFolder == "..") mError = mFolder + ": a folder's name, without /";
                else if (fs::exists(made, ec)) mError = made.string() + ": exists already";
                else if (!fs::create_directory(made, ec)) mError = made.string() + ": cannot be made (" + ec.message() + ")";
                else go(made.string()), mNewFolder = false;
            }
            mark("dialog.create");
            ImGui::SameLine();
            if (ImGui::Button("Cancel##folder")) mNewFolder = false;
        }
        const float footer = ImGui::GetFrameHeightWithSpacing() * (mSaving ? 2.4f : 1.3f) + (mError.empty() ? 0 : ImGui::GetTextLineHeightWithSpacing() * 2);
        ImGui::BeginChild("##list", ImVec2(0, -footer), true);
        for (const std::string& d : mDirs) {
            if (ImGui::Selectable((d + "/").c_str(), false, ImGuiSelectableFlags_AllowDoubleClick) && ImGui::IsMouseDoubleClicked(0)) {
                go((fs::path(mDir) / d).string());
                break;
            }
            mark(("dialog.dir." + d).c_str());
        }
        for (const std::string& f : mFiles) {
            if (ImGui::Selectable(f.c_str(), f == mName, ImGuiSelectableFlags_AllowDoubleClick)) {
                mName = f;
                mPathField = mDir;  // a file picked in the list: the list wins over an old typed path
                mError.clear();
                if (ImGui::IsMouseDoubleClicked(0)) done = choose(chosen);
            }
            mark(("dialog.file." + f).c_str());
        }
        ImGui::EndChild();
        if (!mError.empty()) {
            ImGui::PushTextWrapPos(0.f);
            ImGui::TextColored(ImVec4(1.f, 0.45f, 0.4f, 1.f), "%s", mError.c_str());
            ImGui::PopTextWrapPos();
            mark("dialog.error", mError);
        }
        if (mSaving) {
            ImGui::SetNextItemWidth(-1);
            ImGui::InputTextWithHint("##name", "file name", &mName);
            mark("dialog.name", mName);
        }
        const bool can = !typedPath().empty();
        if (!can) ImGui::BeginDisabled();
        if (ImGui::Button(mSaving ? "Save" : "Open", ImVec2(110 * scale, 0))) done = choose(chosen);
        mark("dialog.ok");
        if (!can) ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(110 * scale, 0)) || (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)) && !mNewFolder)) mOpen = false;
        mark("dialog.cancel");
        if (done) mOpen = false;
        if (!mOpen) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    } else {
        mOpen = false;
    }
    return done;
}

}  // namespace scree::editor
