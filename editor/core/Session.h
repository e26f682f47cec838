// The editing session (docs/ARCHITECTURE.md, "The editor"): the open document, the selection,
// the view and the tools' state, the timeline's transport, the messages, and the requests the
// interface answers (a dialog to show, a tab to raise). Commands act on it (editor/core/
// Commands.h); the application draws it (editor/app). It needs no window: the unit tests drive
// it as the editor does, and what only the application can do (render a screenshot) is its Host.
//
//   Session s;
//   s.openDocument("level.json");
//   s.tryEdit(setProperty(*parseAddress("sun/intensity"), 2.f));
//   s.undo();
//
// [SECTION] index: State · Messages · Files · Edits · View · Tools · Timeline
#pragma once
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "Brush.h"
#include "CameraNav.h"
#include "AssetImport.h"
#include "Document.h"
#include "Keymap.h"
#include "Prefs.h"
#include "Selection.h"
#include "TimelineEdit.h"
#include "Tools.h"

namespace scree::editor {

class CommandRegistry;

enum class GizmoMode { Translate, Rotate, Scale };
enum class Tool { Select, Paint, Erase, Deposit };  // the viewport's left button: select and the gizmo, or a brush
enum class Overlay { None, Spread, Repetition };    // colours over the rocks
enum class CloseAction { None, Quit, Open, New };   // what waits for the unsaved-changes answer
enum class Answer { Save, Discard, Cancel };
enum class Dialog { None, Open, SaveAs, Screenshot, Preferences, Palette, ImportAsset, Export };
enum class LeftTab { Outliner, Presets, Assets };
enum class BottomTab { Timeline, History, Messages, Keys };
const char* toolName(Tool t);

// A key by its track's target and its id (anim/Timeline.h): it stays the same key through edits.
struct KeyId {
    std::string track;
    uint32_t key = 0;
    auto operator<=>(const KeyId&) const = default;
};

struct Message {
    std::string text;
    bool error = false;
    int count = 1;      // the same message again and again shows once, with a count
    double time = 0.0;  // the session's clock when it last came
};

// What only the application can do for the session.
class Host {
public:
    virtual ~Host() = default;
    virtual Status screenshot(const std::string& path, int width, int height, int samples) = 0;
    // A new document: the application drops what it keeps of the old one (thumbnails, previews).
    virtual void documentAdopted() {}
};

class Session {
public:
    // [SECTION] State
    Selection selection;
    ViewCamera camera;
    Prefs prefs;
    Keymap keymap;
    const CommandRegistry* commands = nullptr;
    Host* host = nullptr;
    bool scripted = false;   // --script: no preferences written, messages on stdout
    bool quit = false;
    double clock = 0.0;      // seconds since the start (the script's fixed steps)
    uint64_t frames = 0;     // frames drawn (the frame loop counts them)

    struct View {
        GizmoMode gizmo = GizmoMode::Translate;
        bool local = false;            // the gizmo's axes: the first rock's, not the world's
        Tool tool = Tool::Select;
        Overlay overlay = Overlay::None;
        glm::vec2 size{0.f};           // the viewport, in pixels (the panel sets it every frame)
        int samples = 1;               // the refined picture's MSAA (the application sets it)
        double lastMove = -1.0;        // when the camera last moved (the quick picture follows it)
        bool dirty = true;             // the picture must be drawn again
        bool flying = false;           // the look chord is held: plain keys fly, they run no command
        bool interacting = false;      // a drag or a stroke is going on: undo waits
        std::set<uint32_t> hiddenLayers, lockedLayers;
        uint64_t hiddenRevision = 0;   // bumped when the hidden layers change
    } view;
    struct Brushes {
        BrushSettings settings;
        uint32_t layerChoice = 0;      // the options' layer, when the selection names none
    } brush;
    struct Transport {
        Playback play;
        double exact = 0.0;            // the unquantised playhead while playing
        std::set<KeyId> keys;          // the selected keys
        bool curves = false;           // the curve view, not the key rows
        bool allTracks = false;        // every track, not the selection's
        TimeView ruler;                // the visible range (empty: the whole duration)
        std::string curveTrack;        // the curve view's track (its target)
        bool hovered = false;          // the mouse is over the timeline (its keys win there)
        int playFrames = 0;            // frames of the scene shown while playing
        double playClock = 0.0;
    } timeline;
    struct Requests {
        Dialog dialog = Dialog::None;  // the dialog to open (the application clears it)
        std::string dialogPath;        // where the file dialog starts
        std::optional<LeftTab> leftTab;
        std::optional<BottomTab> bottomTab;
        bool resetLayout = false;
        uint32_t renameLayer = 0;      // start renaming this layer in the outliner
        std::vector<Address> presetTargets;  // what was selected before a preset was picked ("Give to N selected")
        CloseAction pending = CloseAction::None;
        std::string pendingPath;
        bool askUnsaved = false;       // show the unsaved-changes question
        bool offerRecovery = false;    // show the recovery question
        bool recoveryOffered = false;  // the last open found a recovery file
    } ui;

    Session();
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    bool hasDocument() const { return mDoc != nullptr; }
    Document& document() { return *mDoc; }
    const Document& document() const { return *mDoc; }
    World& world() { return mDoc->world(); }
    const World& world() const { return mDoc->world(); }
    const Scene& scene() const { return mDoc->scene(); }

    // [SECTION] Messages: the log (errors on stderr, the rest on stdout in scripts) and the status line.
    void message(const std::string& text, bool error = false);
    void status(const std::string& text, double seconds = 4.0);  // the status line only, not logged
    // Writes the level as it is now (the world at the playhead) to `path`: .glb or .gltf
    // (export/LevelExport.h), .csv or .json (the instance table); atomically. Says what it wrote.
    Result<std::string> exportLevel(const std::string& path);
    const std::vector<Message>& messages() const { return mMessages; }
    const std::string& statusText() const { return mStatus; }
    uint64_t saves() const { return mSaves; }  // counts saves (what caches "unsaved" answers)
    bool statusShown() const { return clock < mStatusUntil; }

    // [SECTION] Files
    Status openDocument(const std::string& path, bool offerRecovery = true, bool report = true);
    void adopt(std::unique_ptr<Document> d);  // the new current document: a fresh selection and tool state
    void newDocument();
    bool save();                              // false: cancelled (no file yet: the Save As dialog) or failed
    bool saveAs(const std::string& path);
    void requestClose(CloseAction action, const std::string& path = "");  // asks first when there are unsaved changes
    void answerUnsaved(Answer a);
    void recoverNow();
    void discardRecovery();
    void autosaveTick(double dt);
    Status autosaveNow();
    void applyPreferences(const Prefs& p);     // the keymap follows the navigation preset and the overrides
    void savePreferences();

    // [SECTION] Edits: applied, refused with the reason in the messages.
    Status tryEdit(const Edit& e, bool merge = false);
    void undo();
    void redo();
    Status jumpTo(size_t undoCount);

    // Long work on this thread (a layer re-scattered while its rule is dragged): the edit waits
    // for the next frame, so that the frame in between shows the new value and a busy sign
    // (busyText) before the work holds the window. A newer edit replaces one still waiting.
    void deferEdit(Edit e, bool merge, std::string what);
    bool applyDeferred();  // at the start of a frame; true when an edit ran
    const std::string& busyText() const { return mBusy; }

    // [SECTION] View
    void frameSelection();
    void frameAll();
    void bookmarkView();
    Status lookThrough(const std::string& camera);
    void moved() { view.lastMove = clock; }
    void setHidden(uint32_t layer, bool hidden);
    void setLocked(uint32_t layer, bool locked);

    // [SECTION] Tools
    void setTool(Tool t);
    void setGizmo(GizmoMode m);
    uint32_t currentLayer() const;  // the selection's layer, else the one chosen in the brush options, else the first
    Status addRock();               // hand-placed, resting on the ground where the view's centre meets it

    // [SECTION] Assets (editor/core/AssetImport.h): one import at a time, on a worker thread.
    Status startImport(const std::string& mesh, const AssetImportSettings& settings = {});
    const AssetImport* importJob() const { return mImport.get(); }
    void cancelImport();
    // Call every frame: when the import is done, its asset is added (one edit) and named in the
    // messages. Scripts wait for it (waitImport).
    void pollImport();
    void waitImport();
    // Assigns an asset: to layers (their rocks) and hand-placed rocks among `targets`; one undo step.
    Status assignAsset(const std::string& asset, const std::vector<Address>& targets);

    // [SECTION] Timeline
    void setPlayhead(float t);      // the world at t (the document does not change)
    void togglePlay();
    void stepFrames(int frames);
    void playbackTick(double dt);
    // The timeline made `after` (the keys' ids kept) as per-key edits, one undo step.
    Status applyTimeline(const Timeline& after, const std::string& label, bool merge = false);
    Status keySelection();          // K: the selection's animated properties (or its coverage) at the playhead
    Status keyProperty(const Address& property);     // the inspector's key button: the value at the playhead
    Status deleteKeyAt(const Address& property);     // the key within half a frame of the playhead
    std::vector<KeyRef> selectedKeyRefs() const;     // the selected keys as indices into the timeline
    void pruneKeys();                                // keys that no longer exist leave the selection

private:
    void pushMessage(const std::string& text, bool error);
    void doPending();
    std::unique_ptr<Document> mDoc;
    std::unique_ptr<AssetImport> mImport;
    std::vector<Message> mMessages;
    std::string mStatus;
    double mStatusUntil = 0.0;
    double mAutosaveClock = 0.0;
    struct Deferred {
        Edit edit;
        bool merge = false;
    };
    std::optional<Deferred> mDeferred;
    // The last refused edit: the same refusal again within two frames (a drag or typing over a
    // value out of range, one refusal per frame) is the same answer, logged once.
    struct Refusal { std::string text; uint64_t frame = 0; };
    Refusal mRefusal;
    std::string mBusy;
    std::vector<std::pair<uint32_t, size_t>> mLayerCounts;  // each layer's rocks before the edit (or drag)
    uint64_t mSaves = 0;
};

// The value at the playhead of an animatable property (the world's evaluated document, a layer's
// spread track's value at the playhead itself); monostate when it has none.
PropValue valueAtPlayhead(const World& w, const Address& property);

}  // namespace scree::editor
