// Runs a --script (editor/core/Script.h, the verbs by family in editor/core/ScriptVerbs.h): an
// action runs its command by id (editor/core/Commands.h), as a menu or a key would; input is
// injected into ImGui's IO frame by frame with a fixed time step, so a script drives the real
// code paths; session verbs wait, measure and take pictures; checks compare the outcome. The
// first failed expectation ends the run with status 1 ("FILE:LINE: verb: what"), a bad script or
// scene with 2.
//
// [SECTION] index: ScriptRunner.cpp (the run, actions, the session's verbs), ScriptInput.cpp
// (input), ScriptChecks.cpp (checks), ScriptMeasure.cpp (measure)
#pragma once
#include <map>
#include <string>
#include <vector>

#include "../core/Script.h"
#include "App.h"

namespace scree::editor {

class ScriptRunner {
public:
    explicit ScriptRunner(App& app) : mApp(app), mS(app.session()) {}
    int run(const std::string& path);

    struct Failure {
        int status;
        std::string message;
    };

private:
    void execute(const ScriptCommand& c);
    void action(const ScriptCommand& c);
    bool sessionVerb(const ScriptCommand& c);
    void measure(const ScriptCommand& c);
    bool pointerInput(const ScriptCommand& c);
    bool targetedInput(const ScriptCommand& c);
    bool documentCheck(const ScriptCommand& c);
    bool viewCheck(const ScriptCommand& c);
    bool timelineCheck(const ScriptCommand& c);
    // Frames and input.
    void step(int frames = 1);
    void mods(const ScriptCommand& c, size_t from);
    void clickAt(ImVec2 p, int button, const ScriptCommand& c, size_t modsFrom);
    void dragFromTo(ImVec2 a, ImVec2 b, int button, int steps);
    ImVec2 viewport(float x, float y) const;  // viewport pixels to window pixels
    // Arguments.
    static float num(const ScriptCommand& c, size_t i);
    static const std::string& arg(const ScriptCommand& c, size_t i);
    static int steps(const ScriptCommand& c, size_t from, int fallback);
    Address address(const std::string& text) const;
    std::string snapshot(const std::string& name) const;

    App& mApp;
    Session& mS;
    std::map<std::string, size_t> mRemembered;  // remember-count
    float mFigure = 0.f;                        // repetition
    std::vector<std::pair<std::string, std::string>> mSnapshots;  // name, text
    int mExit = 0;
};

}  // namespace scree::editor
