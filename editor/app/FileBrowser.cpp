#include "FileBrowser.h"

#include <algorithm>
#include <filesystem>
#include <imgui.h>
#include <imgui_stdlib.h>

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
    mOpen = mJustOpened = true;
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

bool FileBrowser::draw(std::string& chosen, float scale) {
    if (!mOpen) return false;
    if (mJustOpened) {
        ImGui::OpenPopup(mTitle.c_str());
        mJustOpened = false;
    }
    bool done = false;
    ImGui::SetNextWindowSize(ImVec2(640 * scale, 460 * scale), ImGuiCond_Appearing);
    if (ImGui::BeginPopupModal(mTitle.c_str(), &mOpen)) {
        if (ImGui::Button("Up")) {
            mDir = fs::path(mDir).parent_path().string();
            mPathField = mDir;
            list();
        }
        ImGui::SameLine();
        ImGui::SetNextItemWidth(-1);
        if (ImGui::InputText("##path", &mPathField, ImGuiInputTextFlags_EnterReturnsTrue)) {
            std::error_code ec;
            if (fs::is_directory(mPathField, ec)) {
                mDir = fs::absolute(mPathField, ec).lexically_normal().string();
                list();
            } else if (!mSaving && fs::is_regular_file(mPathField, ec)) {
                chosen = mPathField;
                done = true;
            } else if (mSaving) {
                chosen = mPathField;
                done = true;
            } else {
                mError = mPathField + ": no such file or folder";
            }
        }
        const float footer = ImGui::GetFrameHeightWithSpacing() * (mSaving ? 2.4f : 1.3f) + (mError.empty() ? 0 : ImGui::GetTextLineHeightWithSpacing());
        ImGui::BeginChild("##list", ImVec2(0, -footer), true);
        for (const std::string& d : mDirs) {
            if (ImGui::Selectable((d + "/").c_str(), false, ImGuiSelectableFlags_AllowDoubleClick) && ImGui::IsMouseDoubleClicked(0)) {
                mDir = (fs::path(mDir) / d).string();
                mPathField = mDir;
                list();
                break;
            }
        }
        for (const std::string& f : mFiles) {
            if (ImGui::Selectable(f.c_str(), f == mName, ImGuiSelectableFlags_AllowDoubleClick)) {
                mName = f;
                if (ImGui::IsMouseDoubleClicked(0)) {
                    chosen = (fs::path(mDir) / f).string();
                    done = true;
                }
            }
        }
        ImGui::EndChild();
        if (!mError.empty()) ImGui::TextColored(ImVec4(1.f, 0.45f, 0.4f, 1.f), "%s", mError.c_str());
        if (mSaving) {
            ImGui::SetNextItemWidth(-1);
            ImGui::InputTextWithHint("##name", "file name", &mName);
        }
        const bool can = !mName.empty();
        if (!can) ImGui::BeginDisabled();
        if (ImGui::Button(mSaving ? "Save" : "Open", ImVec2(110 * scale, 0))) {
            std::string n = mName;
            if (mSaving && !mExt.empty() && lowerExtension(n).empty()) n += mExt.front();
            chosen = (fs::path(mDir) / n).string();
            done = true;
        }
        if (!can) ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(110 * scale, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) mOpen = false;
        if (done) mOpen = false;
        if (!mOpen) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    } else {
        mOpen = false;
    }
    return done;
}

}  // namespace scree::editor
