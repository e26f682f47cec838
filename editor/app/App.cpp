#include "App.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui_stdlib.h>
#include <sys/stat.h>

#include "Keys.h"
#include "Theme.h"
#include "core/Log.h"
#include "asset/Image.h"
#include "render/Output.h"

namespace scree::editor {

namespace fs = std::filesystem;

int key::fromName(const std::string& n) {
    if (n.size() == 1 && n[0] >= 'A' && n[0] <= 'Z') return n[0];
    if (n.size() == 1 && n[0] >= 'a' && n[0] <= 'z') return n[0] - 'a' + 'A';
    if (n == "Delete") return Delete;
    if (n == "Home") return Home;
    if (n == "End") return End;
    if (n == "Escape") return Escape;
    if (n == "Enter") return Enter;
    if (n == "F2") return F2;
    if (n == "F12") return F12;
    if (n == "[") return LeftBracket;
    if (n == "]") return RightBracket;
    if (n == "Space") return Space;
    if (n == "Left") return Left;
    if (n == "Right") return Right;
    if (n == "Up") return Up;
    if (n == "Down") return Down;
    return -1;
}

App::App(AppOptions o) : mOpt(std::move(o)) { mScript = !mOpt.script.empty(); }

App::~App() {
    mDoc.reset();
    mFull.reset();
    mLow.reset();
    mRenderer.reset();
    if (ImGui::GetCurrentContext()) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
}

Status App::init() {
    if (mOpt.loadPrefs && !mScript) {
        Result<Prefs> p = loadPrefs(prefsPath());
        if (p) mPrefs = *p;
        else message(p.error() + " (using the defaults)", true);
    }
    Result<std::unique_ptr<GlContext>> ctx = GlContext::createWindow({.width = mOpt.width, .height = mOpt.height, .title = "Scree Editor", .visible = true, .vsync = !mScript});
    if (!ctx) return ctx.takeError();
    mCtx = std::move(*ctx);
    Result<std::unique_ptr<Renderer>> r = Renderer::create();
    if (!r) return r.takeError();
    mRenderer = std::move(*r);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is ours (splitters in the preferences), not imgui.ini
    io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
    mScale = mPrefs.uiScale > 0.f ? mPrefs.uiScale : (mScript ? 1.f : std::clamp(mCtx->contentScale(), 1.f, 3.f));
    applyTheme(mScale);
    mFont = loadFonts(mScale, &mFontBig);
    if (!mFont) message("the bundled font (DejaVu Sans, fonts-dejavu-core) is missing: using Dear ImGui's own", true);
    // Our key listener first: ImGui's backend chains to the callback it finds installed.
    mCtx->setKeyListener([this](int k, int action, int mods) {
        if (action == 1) mKeyPresses.push_back({k, mods});
    });
    ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(mCtx->nativeWindow()), true);
    ImGui_ImplOpenGL3_Init("#version 450");

    std::string path = mOpt.scene.empty() ? std::string(SCREE_DEFAULT_SCENE) : mOpt.scene;
    return openDocument(path);
}

void App::message(const std::string& text, bool error) {
    mMessages.emplace_back(text, error);
    if (mMessages.size() > 200) mMessages.erase(mMessages.begin());
    mStatus = text;
    mStatusUntil = mTime + 6.0;
    // Scripts: errors on stderr (one line each), the rest on stdout.
    if (error) std::fprintf(stderr, "error: %s\n", text.c_str());
    else if (mScript) std::printf("%s\n", text.c_str());
}

void App::updateTitle() {
    static std::string last;
    std::string t = "Scree Editor - " + (mDoc ? mDoc->displayName() : std::string("?")) + (mDoc && mDoc->dirty() ? " *" : "");
    if (mDoc && !mDoc->path().empty()) t += "  (" + fs::path(mDoc->path()).parent_path().string() + ")";
    if (t != last) {
        mCtx->setTitle(t);
        last = t;
    }
}

void App::adoptDocument(std::unique_ptr<Document> d) {
    mDoc = std::move(d);
    mSel.clear();
    mHiddenLayers.clear();
    mLockedLayers.clear();
    updateHiddenRows();
    mRefined = false;
    mDirtyView = true;
    mAutosaveClock = 0.0;
    // The new document's tools: no stroke, no key selection, the preview built from its rock.
    mStroke.reset();
    mKeySel.clear();
    mPlay.playing = false;
    mPlayExact = mDoc->world().time();
    mCurveTrack = -1;
    mTlScroll = 0;
    mTlView = {};  // the whole duration
    mPreviewWorld.reset();
    mPreviewFailed = false;
    mThumbs.clear();
    mPreviewKey.clear();
    mTexThumbs.clear();
    mRepetitionRevision = 0;
    mUnsaved.clear();
}

Status App::openDocument(const std::string& path, bool offerRecovery, bool report) {
    Result<std::unique_ptr<Document>> d = Document::open(path);
    if (!d) {
        if (mDoc && report) message(d.error(), true);  // at start (and in scripts) the caller reports it: one line
        return d.takeError();
    }
    adoptDocument(std::move(*d));
    const Scene& s = mDoc->scene();
    mCam = s.cameras.empty() ? ViewCamera{} : ViewCamera::fromCamera(s.cameras.front());
    if (s.cameras.empty()) {
        const Bounds b = worldBounds(mDoc->world());
        mCam.frame(b.center, b.radius);
    }
    mPrefs.addRecent(path);
    if (!mScript) (void)savePrefs(mPrefs, prefsPath());
    message("Opened " + path);
    mRecoveryOffered = offerRecovery && Document::hasRecovery(path);
    if (mRecoveryOffered) {
        mOfferRecovery = true;
        mPendingPath = path;
    }
    return okStatus();
}

void App::newDocument() {
    Result<Scene> s = loadScene(SCREE_DEFAULT_SCENE);
    if (!s) {
        message(s.error(), true);
        return;
    }
    // The default level's terrain, sun, sky and rock; no layers, rocks or animation.
    rebaseScenePaths(*s, "");
    s->layers.clear();
    s->instances.clear();
    s->timeline = Timeline{};
    ScatterLayer L;
    L.name = "boulders";
    L.density = 1.f;
    L.spacing = 3.f;
    L.scale = {0.6f, 1.4f};
    L.slope = {0.f, 40.f};
    L.id = 1;
    s->layers.push_back(L);
    s->path.clear();
    Result<std::unique_ptr<Document>> d = Document::create(std::move(*s), "");
    if (!d) {
        message(d.error(), true);
        return;
    }
    adoptDocument(std::move(*d));
    message("New level");
}

bool App::saveDocument() {
    mUnsaved.clear();  // saving writes the changed presets too
    if (mDoc->path().empty()) {
        mBrowser.open("Save As", fs::current_path().string() + "/level.json", {".json"}, true);
        mBrowserPurpose = 2;
        return false;
    }
    if (Status s = mDoc->save(); !s) {
        message(s.error(), true);
        return false;
    }
    message("Saved " + mDoc->path());
    return true;
}

void App::saveDocumentAs(const std::string& path) {
    mUnsaved.clear();
    if (Status s = mDoc->saveAs(path); !s) {
        message(s.error(), true);
        return;
    }
    mPrefs.addRecent(path);
    if (!mScript) (void)savePrefs(mPrefs, prefsPath());
    message("Saved " + path);
}

void App::requestClose(int action, const std::string& path) {
    mPendingAction = action;
    mPendingPath = path;
    if (mDoc && mDoc->dirty()) mAskUnsaved = true;
    else doPending();
}

void App::doPending() {
    const int a = mPendingAction;
    mPendingAction = 0;
    if (a == 1) {
        if (mDoc) mDoc->removeRecovery();
        mQuit = true;
    } else if (a == 2) {
        if (mDoc) mDoc->removeRecovery();
        static_cast<void>(openDocument(mPendingPath));  // a refusal is in the messages already
    } else if (a == 3) {
        if (mDoc) mDoc->removeRecovery();
        newDocument();
    }
}

void App::autosaveTick(double dt) {
    mAutosaveClock += dt;
    if (mPrefs.autosaveSeconds <= 0.f || mAutosaveClock < mPrefs.autosaveSeconds) return;
    mAutosaveClock = 0.0;
    if (!mDoc->dirty()) return;
    if (Status s = mDoc->autosave(); !s) message("autosave: " + s.error(), true);
    else message("Autosaved to " + mDoc->recoveryPath());
}

Status App::tryEdit(const Edit& e, bool merge) {
    Status s = Document::needsBackground(e) ? mDoc->applyInBackground(e) : mDoc->apply(e, merge);
    if (!s) message(s.error(), true);
    return s;
}

void App::undo() {
    if (mDrag != Handle::None || mStroke || mTlDrag) return;
    if (!mDoc->history().canUndo()) return;
    const std::string label = mDoc->history().undoSteps().back().forward.label;
    if (Status s = mDoc->undo(); !s) message(s.error(), true);
    else message("Undo " + label);
    mSel.prune(mDoc->world());
}

void App::redo() {
    if (mDrag != Handle::None || mStroke || mTlDrag) return;
    if (!mDoc->history().canRedo()) return;
    const std::string label = mDoc->history().redoSteps().back().forward.label;
    if (Status s = mDoc->redo(); !s) message(s.error(), true);
    else message("Redo " + label);
    mSel.prune(mDoc->world());
}

std::string App::defaultScreenshotPath() const {
    const fs::path dir = mDoc->path().empty() ? fs::current_path() : fs::path(mDoc->path()).parent_path();
    char stamp[32];
    std::time_t t = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
    const std::string stem = mDoc->path().empty() ? std::string("untitled") : fs::path(mDoc->path()).stem().string();
    return (dir / "screenshots" / (stem + "-" + stamp + ".png")).string();
}

void App::takeScreenshot(const std::string& path, int w, int h, int samples) {
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    Result<Image> img = mRenderer->renderImage(mDoc->world(), mCam.toCamera(), {.width = w, .height = h, .samples = samples});
    if (!img) {
        message(img.error(), true);
        return;
    }
    const RenderSettings& rs = mDoc->world().evaluated().render;
    if (Status s = saveRender(path, *img, rs.exposure, rs.tonemap); !s) {
        message(s.error(), true);
        return;
    }
    mDirtyView = true;  // the renderer's frame state moved to the screenshot's size
    message("Screenshot " + path + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
}

void App::shortcuts() {
    ImGuiIO& io = ImGui::GetIO();
    std::vector<KeyPress> presses;
    presses.swap(mKeyPresses);
    if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
    // The presses of this frame: the window's (with the modifiers held at the time), and those
    // ImGui saw (a script's injected keys) that the window did not report.
    static const int keys[] = {key::A, key::Z, key::Y, key::S, key::O, key::N, key::Q, key::D, key::W, key::E, key::R, key::F, key::Home, key::End, key::Delete, key::Escape, key::F12,
                               key::B, key::X, key::G, key::K, key::L, key::LeftBracket, key::RightBracket, key::Space, key::Left, key::Right};
    const int heldMods = (io.KeyShift ? 1 : 0) | (io.KeyCtrl ? 2 : 0) | (io.KeyAlt ? 4 : 0);
    for (int k : keys)
        if (ImGui::IsKeyPressed(k, false) && std::none_of(presses.begin(), presses.end(), [&](const KeyPress& p) { return p.key == k; }))
            presses.push_back({k, heldMods});
    // Viewport keys are off while flying (right mouse held: W A S D Q E move the camera).
    const bool flying = io.MouseDown[1] && mPrefs.navigation == Navigation::Unreal && mNavigating;
    for (const KeyPress& p : presses) {
        const bool ctrl = p.mods & 2, shift = p.mods & 1;
        const int k = p.key;
        if (ctrl) {
            if (k == key::Z) shift ? redo() : undo();
            else if (k == key::Y) redo();
            else if (k == key::S && shift) {
                mBrowser.open("Save As", mDoc->path(), {".json"}, true);
                mBrowserPurpose = 2;
            } else if (k == key::S) {
                saveDocument();
            } else if (k == key::O) {
                mBrowser.open("Open", mDoc->path(), {".json"}, false);
                mBrowserPurpose = 1;
            } else if (k == key::N) {
                requestClose(3);
            } else if (k == key::Q) {
                requestClose(1);
            } else if (k == key::D && !mSel.rocks().empty()) {
                std::vector<Address> created;
                if (applyEdit(duplicateRocks(mDoc->world(), mSel.rocks(), glm::vec3(1.5f, 0.f, 0.f), &created))) mSel.set(created);
            }
            continue;
        }
        if (k == key::A && shift && !flying) {
            addRock();
            continue;
        }
        if (k == key::F12) takeScreenshot(defaultScreenshotPath(), std::max(int(mViewSize.x), 16), std::max(int(mViewSize.y), 16), viewportSamples());
        if (flying) continue;
        if (k == key::W) mGizmo = GizmoMode::Translate, setTool(Tool::Select);
        else if (k == key::E) mGizmo = GizmoMode::Rotate, setTool(Tool::Select);
        else if (k == key::R) mGizmo = GizmoMode::Scale, setTool(Tool::Select);
        else if (k == key::B) setTool(Tool::Paint);
        else if (k == key::X) setTool(Tool::Erase);
        else if (k == key::G) setTool(Tool::Deposit);
        else if (k == key::LeftBracket) mBrush.radius = std::max(0.25f, mBrush.radius / 1.25f);
        else if (k == key::RightBracket) mBrush.radius = std::min(50.f, mBrush.radius * 1.25f);
        else if (k == key::Space) togglePlay();
        else if (k == key::Left) stepFrames(shift ? -10 : -1);
        else if (k == key::Right) stepFrames(shift ? 10 : 1);
        else if (k == key::K && !mSel.empty()) keySelection();
        else if (k == key::Q && !shift) mLocal = !mLocal;
        else if (k == key::F) frameSelection();
        else if (k == key::Home && mTimelineHovered) mTlView = {};  // over the timeline: its whole duration
        else if (k == key::Home) frameAll();
        else if (k == key::End && !mSel.rocks().empty()) applyEdit(snapToGround(mDoc->world(), mSel.rocks()));
        else if (k == key::Delete && mTimelineHovered && !mKeySel.empty()) {
            applyTimeline(withoutKeys(mDoc->scene().timeline, std::vector<KeyRef>(mKeySel.begin(), mKeySel.end())), "Delete keys");
            mKeySel.clear();
        } else if (k == key::Delete && !mSel.rocks().empty()) {
            if (applyEdit(deleteRocks(mDoc->world(), mSel.rocks()))) mSel.clear();
        } else if (k == key::Escape) {
            if (mTool != Tool::Select) setTool(Tool::Select);
            else mSel.clear();
        }
    }
}

void App::frame() {
    const auto t0 = std::chrono::steady_clock::now();
    if (!mScript) mCtx->waitEvents(mRefined && !mDoc->busy() && mDrag == Handle::None ? 0.05 : 0.0);
    else mCtx->pollEvents();
    if (mCtx->shouldClose()) {
        mCtx->setShouldClose(false);
        requestClose(1);
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (mScript) {
        io.DeltaTime = float(mDt);
        io.MousePos = mIn.mouse;
        for (int b = 0; b < 3; ++b) io.MouseDown[b] = mIn.buttons[b];
        io.KeyCtrl = mIn.ctrl;
        io.KeyShift = mIn.shift;
        io.KeyAlt = mIn.alt;
        for (bool& k : io.KeysDown) k = false;
        for (int k : mIn.keys) io.KeysDown[k] = true;
        io.MouseWheel = mIn.wheel;
        mIn.wheel = 0.f;
    }
    if (!mScript || mRealTimeScript) {
        static auto last = std::chrono::steady_clock::now();
        const auto now = std::chrono::steady_clock::now();
        mDt = std::clamp(std::chrono::duration<double>(now - last).count(), 1e-4, 0.25);
        last = now;
        if (mScript) io.DeltaTime = float(mDt);
    }
    mTime += mDt;
    playbackTick();
    ImGui::NewFrame();
    if (mFont) ImGui::PushFont(mFont);
    layout();
    shortcuts();
    if (mFont) ImGui::PopFont();
    if (Result<bool> done = mDoc->pollBackground(); !done) message(done.error(), true);
    else if (*done) message("Terrain rebuilt");
    autosaveTick(mDt);
    updateTitle();
    ImGui::Render();
    const glm::ivec2 fb = mCtx->framebufferSize();
    Renderer::clearWindow(fb.x, fb.y, 0.08f, 0.085f, 0.095f);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!mWindowShot.empty()) {
        Result<Image> img = Renderer::readWindow(fb.x, fb.y);
        if (img && mShotCrop.z > 0) {
            const float k = float(fb.x) / std::max(ImGui::GetIO().DisplaySize.x, 1.f);
            const int x0 = int(mShotCrop.x * k), y0 = int(mShotCrop.y * k);
            const int cw = std::min(int(mShotCrop.z * k), img->width - x0), ch = std::min(int(mShotCrop.w * k), img->height - y0);
            Image crop(cw, ch, 4);
            for (int y = 0; y < ch; ++y)
                for (int x = 0; x < cw; ++x)
                    for (int c = 0; c < 4; ++c) crop.at(x, y)[c] = img->at(x0 + x, y0 + y)[c];
            *img = std::move(crop);
        }
        std::error_code ec;
        fs::create_directories(fs::path(mWindowShot).parent_path(), ec);
        Status ok = img ? saveImage(mWindowShot, *img) : Status(img.takeError());
        if (!ok) message(ok.error(), true);
        mWindowShot.clear();
    }
    mCtx->swapBuffers();
    mUiMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void App::layout() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float W = vp->Size.x, H = vp->Size.y;
    const float menuH = ImGui::GetFrameHeight();
    const float statusH = ImGui::GetFrameHeight() + 4 * mScale;
    menuBar();
    const float split = 5.f * mScale;
    mPrefs.leftWidth = std::clamp(mPrefs.leftWidth, 150.f, W * 0.4f);
    mPrefs.rightWidth = std::clamp(mPrefs.rightWidth, 200.f, W * 0.45f);
    mPrefs.bottomHeight = std::clamp(mPrefs.bottomHeight, 80.f, H * 0.5f);
    const float L = mPrefs.leftWidth * mScale, R = mPrefs.rightWidth * mScale, B = mPrefs.bottomHeight * mScale;
    const float top = menuH, bottom = H - statusH;
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus;
    mPanels.clear();
    mPanels.emplace_back("menu", ImVec4(0, 0, W, menuH));
    auto place = [&](float x, float y, float w, float h) {
        ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + x, vp->Pos.y + y));
        ImGui::SetNextWindowSize(ImVec2(std::max(w, 10.f), std::max(h, 10.f)));
        mPanels.emplace_back("", ImVec4(x, y, w, h));
    };
    place(0, top, L, bottom - top);
    mPanels.back().first = "outliner";
    if (ImGui::Begin("Outliner", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) {
        if (ImGui::BeginTabBar("left")) {
            const char* names[] = {"Outliner", "Presets"};
            for (int t = 0; t < 2; ++t) {
                const ImGuiTabItemFlags f = mLeftTabRequest == t ? ImGuiTabItemFlags_SetSelected : 0;
                if (ImGui::BeginTabItem(names[t], nullptr, f)) {
                    mLeftTab = t;
                    if (t == 0) outliner();
                    else presetPanel();
                    ImGui::EndTabItem();
                }
            }
            mLeftTabRequest = -1;
            ImGui::EndTabBar();
        }
    }
    ImGui::End();
    place(W - R, top, R, bottom - top);
    mPanels.back().first = "inspector";
    if (ImGui::Begin("Inspector", nullptr, fixed)) inspector();
    ImGui::End();
    place(L + split, bottom - B, W - L - R - 2 * split, B);
    mPanels.back().first = "history";
    mPanels.push_back({"timeline", mPanels.back().second});
    if (ImGui::Begin("History", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) historyPanel();
    ImGui::End();
    place(L + split, top, W - L - R - 2 * split, bottom - B - top - split);
    mPanels.back().first = "viewport";
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    if (ImGui::Begin("Viewport", nullptr, fixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoTitleBar))
        viewportPanel();
    ImGui::End();
    ImGui::PopStyleVar();
    place(0, bottom, W, statusH);
    mPanels.back().first = "status";
    if (ImGui::Begin("##status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) statusBar();
    ImGui::End();
    splitters();
    modals();
}

void App::modals() {
    std::string chosen;
    if (mBrowser.isOpen() && mBrowser.draw(chosen, mScale)) {
        if (mBrowserPurpose == 1) requestClose(2, chosen);
        else if (mBrowserPurpose == 2) {
            saveDocumentAs(chosen);
            if (!mDoc->dirty() && mPendingAction) doPending();
        } else if (mBrowserPurpose == 3) {
            mShotPath = chosen;
        } else if (mBrowserPurpose == 4) {
            // A path property: relative to the file that holds it — the scene, or for a preset's
            // texture slot the preset's file (absolute while the preset has none).
            std::string v = chosen;
            std::string holder = mDoc->path();
            const SetProperty* first = std::get_if<SetProperty>(&mPathEdit.op);
            if (const auto* b = std::get_if<EditBatch>(&mPathEdit.op); b && !b->edits.empty()) first = std::get_if<SetProperty>(&b->edits.front().op);
            if (first && first->address.kind == ObjectKind::Preset) {
                const DepositPreset* p = mDoc->world().presets().find(first->address.name);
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
            applyEdit(mPathEdit);
        }
    }
    if (mAskUnsaved) {
        ImGui::OpenPopup("Unsaved changes");
        mAskUnsaved = false;
    }
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s has changes that are not saved.", mDoc->displayName().c_str());
        ImGui::TextDisabled("%s", mPendingAction == 1 ? "Save them before quitting?" : "Save them before closing it?");
        ImGui::Spacing();
        if (ImGui::Button("Save", ImVec2(120 * mScale, 0))) ImGui::CloseCurrentPopup(), unsavedAnswer(0);
        ImGui::SameLine();
        if (ImGui::Button("Don't save", ImVec2(120 * mScale, 0))) ImGui::CloseCurrentPopup(), unsavedAnswer(1);
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(120 * mScale, 0)) || ImGui::IsKeyPressed(key::Escape)) ImGui::CloseCurrentPopup(), unsavedAnswer(2);
        if (mPendingAction == 0 && !mAskUnsaved) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (mOfferRecovery) {
        ImGui::OpenPopup("Recover unsaved changes?");
        mOfferRecovery = false;
    }
    if (ImGui::BeginPopupModal("Recover unsaved changes?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        struct stat st{};
        char when[64] = "?";
        if (::stat(Document::recoveryPathFor(mPendingPath).c_str(), &st) == 0) std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&st.st_mtime));
        ImGui::Text("The editor did not close cleanly last time.");
        ImGui::Text("An autosave of %s from %s has changes the file does not.", fs::path(mPendingPath).filename().string().c_str(), when);
        ImGui::Spacing();
        if (ImGui::Button("Recover", ImVec2(140 * mScale, 0))) ImGui::CloseCurrentPopup(), recoverNow();
        ImGui::SameLine();
        if (ImGui::Button("Discard it", ImVec2(140 * mScale, 0))) ImGui::CloseCurrentPopup(), discardRecovery();
        if (!mRecoveryOffered) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (mShowPrefs) preferencesWindow();
    if (mShowShot) {
        ImGui::OpenPopup("Screenshot");
        mShowShot = false;
        if (mShotPath.empty()) mShotPath = defaultScreenshotPath();
    }
    if (ImGui::BeginPopupModal("Screenshot", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextDisabled("Through the same renderer as scree-render, from the viewport's camera.");
        if (ImGui::Button("Viewport size")) mShotW = int(mViewSize.x), mShotH = int(mViewSize.y);
        ImGui::SameLine();
        if (ImGui::Button("1920x1080")) mShotW = 1920, mShotH = 1080;
        ImGui::SameLine();
        if (ImGui::Button("3840x2160")) mShotW = 3840, mShotH = 2160;
        ImGui::InputInt("width", &mShotW);
        ImGui::InputInt("height", &mShotH);
        ImGui::SliderInt("samples", &mShotSamples, 1, 8);
        mShotW = std::clamp(mShotW, 16, kMaxRenderDimension);
        mShotH = std::clamp(mShotH, 16, kMaxRenderDimension);
        ImGui::SetNextItemWidth(420 * mScale);
        ImGui::InputText("file", &mShotPath);
        ImGui::SameLine();
        if (ImGui::Button("...")) {
            mBrowser.open("Screenshot file", mShotPath, {".png", ".exr"}, true);
            mBrowserPurpose = 3;
        }
        if (ImGui::Button("Render", ImVec2(120 * mScale, 0))) {
            takeScreenshot(mShotPath, mShotW, mShotH, mShotSamples);
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(120 * mScale, 0))) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

void App::unsavedAnswer(int answer) {
    if (answer == 0) {
        if (saveDocument()) doPending();
    } else if (answer == 1) {
        doPending();
    } else {
        mPendingAction = 0;
    }
}

void App::recoverNow() {
    mRecoveryOffered = false;
    Result<std::unique_ptr<Document>> d = Document::recover(mPendingPath);
    if (!d) {
        message(d.error(), true);
        return;
    }
    adoptDocument(std::move(*d));
    message("Recovered the autosave of " + mPendingPath + " (not saved yet)");
}

void App::discardRecovery() {
    mRecoveryOffered = false;
    std::remove(Document::recoveryPathFor(mPendingPath).c_str());
    message("Discarded the autosave of " + mPendingPath);
}

void App::addRock() {
    // Where the view's centre meets the ground (else 10 m ahead), resting on it: one step.
    glm::vec3 o, d;
    ray(glm::vec2(mViewSize.x * 0.5f, mViewSize.y * 0.5f), o, d);
    const World& w = mDoc->world();
    std::optional<glm::vec3> hit = w.terrain() ? raycastTerrain(*w.terrain(), o, d) : std::nullopt;
    Instance inst;
    inst.position = hit ? *hit + glm::vec3(0.f, restHeight(w, glm::quat(1.f, 0.f, 0.f, 0.f), glm::vec3(1.f)), 0.f) : o + d * 10.f;
    Edit e = addInstance(mDoc->scene(), inst);
    e.label = "Add rock";
    const uint32_t id = std::get<InsertInstance>(e.op).instance.id;
    if (!applyEdit(e)) return;
    mSel.set({Address::instance(id)});
    message("Added rock " + std::to_string(id));
}

int App::viewportSamples() const {
    if (mPrefs.viewportSamples > 0) return mPrefs.viewportSamples;
    return mCtx && mCtx->renderer().find("llvmpipe") != std::string::npos ? 1 : 4;
}

void App::preferencesWindow() {
    ImGui::SetNextWindowSize(ImVec2(460 * mScale, 0), ImGuiCond_Appearing);
    if (!ImGui::Begin("Preferences", &mShowPrefs, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    const Prefs before = mPrefs;
    int nav = int(mPrefs.navigation);
    ImGui::TextDisabled("Stored in %s", prefsPath().c_str());
    ImGui::Separator();
    ImGui::Text("Navigation");
    ImGui::RadioButton("Unreal: RMB + WASD fly, Alt+LMB orbit, MMB pan", &nav, 0);
    ImGui::RadioButton("Blender: MMB orbit, Shift+MMB pan, wheel zoom", &nav, 1);
    mPrefs.navigation = Navigation(nav);
    ImGui::SliderFloat("Autosave every", &mPrefs.autosaveSeconds, 0.f, 600.f, mPrefs.autosaveSeconds <= 0.f ? "off" : "%.0f s");
    ImGui::SliderFloat("UI scale", &mPrefs.uiScale, 0.f, 3.f, mPrefs.uiScale <= 0.f ? "monitor" : "%.2f");
    ImGui::SliderInt("Viewport samples (still)", &mPrefs.viewportSamples, 0, 8, mPrefs.viewportSamples == 0 ? "auto" : "%d");
    ImGui::SliderFloat("Pixels while moving", &mPrefs.interactiveScale, 0.2f, 1.f, "%.2f per side");
    if (mPrefs.uiScale != before.uiScale) ImGui::TextDisabled("The UI scale applies at the next start.");
    ImGui::End();
    if (!(mPrefs == before)) {
        mDirtyView = true;
        if (!mScript) (void)savePrefs(mPrefs, prefsPath());
    }
}

int App::run() {
    if (Status s = init(); !s) {
        std::fprintf(stderr, "error: %s\n", s.error().c_str());
        return 2;
    }
    if (mScript) return runScript();
    while (!mQuit) frame();
    if (mDoc) mDoc->cancelBackground();
    (void)savePrefs(mPrefs, prefsPath());
    return 0;
}

}  // namespace scree::editor
