// The dialogs (Dialogs.h).
//
// [SECTION] index: File browser · Questions · Screenshot · Preferences · Palette
#include "Dialogs.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <imgui_stdlib.h>
#include <sys/stat.h>

namespace scree::editor {

namespace fs = std::filesystem;

void Dialogs::closeAll() {
    mBrowser = FileBrowser{};
    mPrefsOpen = mShotOpen = mPaletteOpen = false;
}

void Dialogs::openBrowser(const std::string& title, const std::string& start, std::vector<std::string> ext, bool saving, Purpose p) {
    mBrowser.open(title, start, std::move(ext), saving);
    mPurpose = p;
}

void Dialogs::choosePath(const std::string& title, const std::string& start, Edit edit) {
    openBrowser(title, start, {".png", ".exr", ".tif", ".tiff", ".jpg", ".obj", ".gltf", ".glb"}, false, Purpose::Path);
    mPathEdit = std::move(edit);
}

void Dialogs::draw() {
    Session& s = mUi.s;
    switch (std::exchange(s.ui.dialog, Dialog::None)) {
        case Dialog::None: break;
        case Dialog::Open: openBrowser("Open", s.ui.dialogPath, {".json"}, false, Purpose::Open); break;
        case Dialog::SaveAs: openBrowser("Save As", s.ui.dialogPath, {".json"}, true, Purpose::SaveAs); break;
        case Dialog::ImportAsset: openBrowser("Import mesh", s.ui.dialogPath, {".obj", ".gltf", ".glb"}, false, Purpose::ImportAsset); break;
        case Dialog::Export: openBrowser("Export", s.ui.dialogPath, {".glb", ".gltf", ".csv", ".json"}, true, Purpose::Export); break;
        case Dialog::Screenshot:
            ImGui::OpenPopup("Screenshot");
            mShotOpen = true;
            break;
        case Dialog::Preferences: mPrefsOpen = true; break;
        case Dialog::Palette:
            ImGui::OpenPopup("Command palette");
            mPaletteOpen = mPaletteFocus = true;
            mQuery.clear();
            mPick = 0;
            break;
    }
    browser();
    unsaved();
    recovery();
    screenshot();
    preferences();
    palette();
}

// [SECTION] File browser
void Dialogs::browser() {
    Session& s = mUi.s;
    std::string chosen;
    if (!mBrowser.isOpen() || !mBrowser.draw(chosen, mUi.scale, mUi.probe)) return;
    switch (mPurpose) {
        case Purpose::Open: mUi.run("file.open_recent", {chosen}); break;
        case Purpose::SaveAs: mUi.run("file.save_as", {chosen}); break;
        case Purpose::ImportAsset: mUi.run("asset.import", {chosen}); break;
        case Purpose::Export: mUi.run("file.export", {chosen}); break;
        case Purpose::ScreenshotFile: mShotPath = chosen; break;
        case Purpose::Path: {
            // A path property: relative to the file that holds it — the scene, or for a preset's
            // texture slot the preset's file (absolute while the preset has none).
            std::string v = chosen;
            std::string holder = s.document().path();
            const SetProperty* first = std::get_if<SetProperty>(&mPathEdit.op);
            if (const auto* b = std::get_if<EditBatch>(&mPathEdit.op); b && !b->edits.empty()) first = std::get_if<SetProperty>(&b->edits.front().op);
            if (first && first->address.kind == ObjectKind::Preset) {
                const DepositPreset* p = s.world().presets().find(first->address.name);
                holder = p ? p->path : std::string();
            }
            if (!holder.empty()) {
                const fs::path rel = fs::path(chosen).lexically_relative(fs::absolute(holder).parent_path());
                if (!rel.empty()) v = rel.string();
            }
            auto set = [&](Edit& e, auto& self) -> void {
                if (auto* sp = std::get_if<SetProperty>(&e.op)) sp->value = v;
                else if (auto* b = std::get_if<EditBatch>(&e.op))
                    for (Edit& x : b->edits) self(x, self);
            };
            set(mPathEdit, set);
            (void)s.tryEdit(mPathEdit);
            break;
        }
        case Purpose::None: break;
    }
}

// [SECTION] Questions
void Dialogs::unsaved() {
    Session& s = mUi.s;
    if (s.ui.askUnsaved) {
        ImGui::OpenPopup("Unsaved changes");
        s.ui.askUnsaved = false;
    }
    if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("%s has changes that are not saved.", s.document().displayName().c_str());
    ImGui::TextDisabled("%s", s.ui.pending == CloseAction::Quit ? "Save them before quitting?" : "Save them before closing it?");
    ImGui::Spacing();
    const ImVec2 b(120 * mUi.scale, 0);
    if (ImGui::Button("Save", b)) ImGui::CloseCurrentPopup(), mUi.run("file.answer", {"save"});
    ImGui::SameLine();
    if (ImGui::Button("Don't save", b)) ImGui::CloseCurrentPopup(), mUi.run("file.answer", {"discard"});
    ImGui::SameLine();
    if (ImGui::Button("Cancel", b) || ImGui::IsKeyPressed(key::Escape)) ImGui::CloseCurrentPopup(), mUi.run("file.answer", {"cancel"});
    if (s.ui.pending == CloseAction::None && !s.ui.askUnsaved) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void Dialogs::recovery() {
    Session& s = mUi.s;
    if (s.ui.offerRecovery) {
        ImGui::OpenPopup("Recover unsaved changes?");
        s.ui.offerRecovery = false;
    }
    if (!ImGui::BeginPopupModal("Recover unsaved changes?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    struct stat st{};
    char when[64] = "?";
    if (::stat(Document::recoveryPathFor(s.ui.pendingPath).c_str(), &st) == 0) std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&st.st_mtime));
    ImGui::Text("The editor did not close cleanly last time.");
    ImGui::Text("An autosave of %s from %s has changes the file does not.", fs::path(s.ui.pendingPath).filename().string().c_str(), when);
    ImGui::Spacing();
    if (ImGui::Button("Recover", ImVec2(140 * mUi.scale, 0))) ImGui::CloseCurrentPopup(), mUi.run("file.recover");
    ImGui::SameLine();
    if (ImGui::Button("Discard it", ImVec2(140 * mUi.scale, 0))) ImGui::CloseCurrentPopup(), mUi.run("file.discard_recovery");
    if (!s.ui.recoveryOffered) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

// [SECTION] Screenshot
void Dialogs::screenshot() {
    Session& s = mUi.s;
    if (mShotOpen && mShotPath.empty()) {
        const fs::path dir = s.document().path().empty() ? fs::current_path() : fs::path(s.document().path()).parent_path();
        mShotPath = (dir / "screenshots" / "shot.png").string();
    }
    if (!ImGui::BeginPopupModal("Screenshot", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        mShotOpen = false;
        return;
    }
    ImGui::TextDisabled("Through the same renderer as scree-render, from the viewport's camera.");
    if (ImGui::Button("Viewport size")) mShotW = int(s.view.size.x), mShotH = int(s.view.size.y);
    ImGui::SameLine();
    if (ImGui::Button("1920x1080")) mShotW = 1920, mShotH = 1080;
    ImGui::SameLine();
    if (ImGui::Button("3840x2160")) mShotW = 3840, mShotH = 2160;
    ImGui::InputInt("width", &mShotW);
    ImGui::InputInt("height", &mShotH);
    ImGui::SliderInt("samples", &mShotSamples, 1, 8);
    mShotW = std::clamp(mShotW, 16, kMaxRenderDimension);
    mShotH = std::clamp(mShotH, 16, kMaxRenderDimension);
    ImGui::SetNextItemWidth(420 * mUi.scale);
    ImGui::InputText("file", &mShotPath);
    ImGui::SameLine();
    if (ImGui::Button("...")) openBrowser("Screenshot file", mShotPath, {".png", ".exr"}, true, Purpose::ScreenshotFile);
    if (ImGui::Button("Render", ImVec2(120 * mUi.scale, 0))) {
        mUi.run("file.screenshot", {mShotPath, std::to_string(mShotW), std::to_string(mShotH), std::to_string(mShotSamples)});
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120 * mUi.scale, 0))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

// [SECTION] Preferences
void Dialogs::preferences() {
    if (!mPrefsOpen) return;
    Session& s = mUi.s;
    ImGui::SetNextWindowSize(ImVec2(460 * mUi.scale, 0), ImGuiCond_Appearing);
    if (!ImGui::Begin("Preferences", &mPrefsOpen, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    Prefs p = s.prefs;
    int nav = int(p.navigation);
    ImGui::TextDisabled("Stored in %s", prefsPath().c_str());
    ImGui::Separator();
    ImGui::Text("Navigation");
    ImGui::RadioButton("Unreal: RMB + WASD fly, Alt+LMB orbit, MMB pan", &nav, 0);
    ImGui::RadioButton("Blender: MMB orbit, Shift+MMB pan, wheel zoom", &nav, 1);
    p.navigation = Navigation(nav);
    ImGui::SliderFloat("Autosave every", &p.autosaveSeconds, 0.f, 600.f, p.autosaveSeconds <= 0.f ? "off" : "%.0f s");
    ImGui::SliderFloat("UI scale", &p.uiScale, 0.f, 3.f, p.uiScale <= 0.f ? "monitor" : "%.2f");
    ImGui::SliderInt("Viewport samples (still)", &p.viewportSamples, 0, 8, p.viewportSamples == 0 ? "auto" : "%d");
    ImGui::SliderFloat("Pixels while moving", &p.interactiveScale, 0.2f, 1.f, "%.2f per side");
    if (p.uiScale != s.prefs.uiScale) ImGui::TextDisabled("The UI scale applies at the next start.");
    ImGui::Separator();
    ImGui::TextDisabled("Keys: %zu of your own (\"keys\" in the file; the Keys tab lists them all)", p.keys.size());
    ImGui::End();
    if (!(p == s.prefs)) {
        s.applyPreferences(p);
        s.savePreferences();
    }
}

// [SECTION] Palette
void Dialogs::palette() {
    Session& s = mUi.s;
    ImGui::SetNextWindowSize(ImVec2(560 * mUi.scale, 420 * mUi.scale), ImGuiCond_Appearing);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + 60 * mUi.scale), ImGuiCond_Appearing, ImVec2(0.5f, 0.f));
    if (!ImGui::BeginPopupModal("Command palette", &mPaletteOpen, ImGuiWindowFlags_NoSavedSettings)) {
        mPaletteOpen = false;
        return;
    }
    if (mPaletteFocus) ImGui::SetKeyboardFocusHere(), mPaletteFocus = false;
    ImGui::SetNextItemWidth(-1);
    const bool enter = ImGui::InputTextWithHint("##query", "Type a command's name", &mQuery, ImGuiInputTextFlags_EnterReturnsTrue);
    const std::vector<PaletteHit> hits = searchCommands(mUi.commands, mQuery);
    if (ImGui::IsKeyPressed(key::Down)) ++mPick;
    if (ImGui::IsKeyPressed(key::Up)) --mPick;
    mPick = std::clamp(mPick, 0, std::max(0, int(hits.size()) - 1));
    std::string run;
    ImGui::BeginChild("##hits");
    for (int i = 0; i < int(hits.size()); ++i) {
        const Command& c = *hits[size_t(i)].command;
        const std::string why = mUi.commands.whyNot(c.id, s);
        ImGui::PushID(c.id.c_str());
        if (!why.empty()) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        if (ImGui::Selectable(mUi.commands.label(c, s).c_str(), i == mPick)) run = c.id;
        if (i == mPick) ImGui::SetScrollHereY(0.5f);
        const std::string keys = s.keymap.textFor(c.id);
        ImGui::SameLine(ImGui::GetWindowWidth() * 0.55f);
        ImGui::TextDisabled("%s", why.empty() ? c.id.c_str() : why.c_str());
        if (!keys.empty()) {
            ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(keys.c_str()).x - 16 * mUi.scale);
            ImGui::TextUnformatted(keys.c_str());
        }
        if (!why.empty()) ImGui::PopStyleColor();
        ImGui::PopID();
    }
    ImGui::EndChild();
    if (enter && !hits.empty()) run = hits[size_t(mPick)].command->id;
    if (ImGui::IsKeyPressed(key::Escape)) mPaletteOpen = false;
    if (!run.empty()) {
        ImGui::CloseCurrentPopup();
        mPaletteOpen = false;
        ImGui::EndPopup();
        if (const std::string why = mUi.commands.whyNot(run, s); !why.empty()) s.status(run + ": " + why);  // said, not run
        else mUi.run(run);
        return;
    }
    if (!mPaletteOpen) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

}  // namespace scree::editor
