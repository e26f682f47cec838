// The registry, the palette's search, the shared helpers of the command families, and the
// families of files, edits and the selection.
#include "Commands.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "CommandHelpers.h"
#include "Inspect.h"

namespace scree::editor {

// [SECTION] The registry
void CommandRegistry::add(Command c) {
    if (!c.disabled) c.disabled = cmd::ok;
    mCommands.push_back(std::move(c));
}

const Command* CommandRegistry::find(std::string_view id) const {
    for (const Command& c : mCommands)
        if (c.id == id) return &c;
    return nullptr;
}

std::string CommandRegistry::whyNot(std::string_view id, const Session& s, const CommandArgs& args) const {
    const Command* c = find(id);
    if (!c) return "no command \"" + std::string(id) + "\"";
    if (!s.hasDocument()) return "no document is open";
    return c->disabled(s, args);
}

Status CommandRegistry::run(std::string_view id, Session& s, const CommandArgs& args) const {
    if (std::string why = whyNot(id, s, args); !why.empty()) return makeError(std::string(id) + ": " + why);
    return find(id)->run(s, args);
}

std::string CommandRegistry::label(const Command& c, const Session& s) const { return c.liveLabel && s.hasDocument() ? c.liveLabel(s) : c.label; }

// [SECTION] The palette's search
int fuzzyScore(std::string_view text, std::string_view query) {
    if (query.empty()) return 0;
    int score = 0, run = 0;
    size_t q = 0;
    for (size_t i = 0; i < text.size() && q < query.size(); ++i) {
        const char a = char(std::tolower(static_cast<unsigned char>(text[i]))), b = char(std::tolower(static_cast<unsigned char>(query[q])));
        if (a != b) {
            run = 0;
            continue;
        }
        const bool wordStart = i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1]));
        score += 1 + (wordStart ? 8 : 0) + run * 4;  // words and consecutive letters first
        ++run;
        ++q;
    }
    if (q < query.size()) return -1;
    return score * 100 / int(text.size() + 8);  // shorter texts that match as well rank higher
}

std::vector<PaletteHit> searchCommands(const CommandRegistry& r, std::string_view query) {
    std::vector<PaletteHit> hits;
    std::string q;
    for (char c : query)
        if (!std::isspace(static_cast<unsigned char>(c))) q += c;
    for (const Command& c : r.all()) {
        const int byLabel = fuzzyScore(c.label, q), byId = fuzzyScore(c.id, q);
        const int s = std::max(byLabel >= 0 ? byLabel + 50 : -1, byId);  // a label match before an id match
        if (s >= 0) hits.push_back({&c, s});
    }
    std::stable_sort(hits.begin(), hits.end(), [&](const PaletteHit& a, const PaletteHit& b) {
        if (q.empty()) return a.command->id < b.command->id;
        return a.score > b.score;
    });
    return hits;
}

// [SECTION] Helpers (CommandHelpers.h)
namespace cmd {
std::string needsRocks(const Session& s, const CommandArgs&) { return s.selection.rocks().empty() ? "select one or more rocks first" : ""; }
std::string needsSelection(const Session& s, const CommandArgs&) { return s.selection.empty() ? "nothing is selected" : ""; }
std::string needsArgs(const CommandArgs& a, size_t n, const char* what) { return a.size() < n ? std::string("needs ") + what : ""; }

Result<float> number(const CommandArgs& a, size_t i) {
    if (i >= a.size()) return makeError("argument " + std::to_string(i + 1) + " is missing");
    try {
        size_t used = 0;
        const float v = std::stof(a[i], &used);
        if (used != a[i].size() || !std::isfinite(v)) throw std::invalid_argument("");
        return v;
    } catch (const std::exception&) {
        return makeError("\"" + a[i] + "\" is not a number");
    }
}

Result<uint32_t> id(const CommandArgs& a, size_t i) {
    Result<float> v = number(a, i);
    if (!v) return v.takeError();
    if (*v < 0.f || *v > 4294967295.f || *v != std::floor(*v)) return makeError("\"" + a[i] + "\" is not an id");
    return uint32_t(*v);
}

Result<uint32_t> layerArg(const Session& s, const CommandArgs& a, size_t i) {
    if (i < a.size()) {
        Result<uint32_t> l = id(a, i);
        if (!l) return l;
        if (s.scene().layerIndex(*l) < 0) return makeError("no layer " + a[i]);
        return l;
    }
    const uint32_t l = s.currentLayer();
    if (s.scene().layerIndex(l) < 0) return makeError("the level has no layer");
    return l;
}

Result<PropValue> parseValue(const Property* p, const CommandArgs& a, size_t from) {
    if (from >= a.size()) return makeError("argument " + std::to_string(from + 1) + " (the value) is missing");
    if (!p) return PropValue(a[from]);  // a preset name
    if (a[from] == "unset") return PropValue(std::monostate{});
    auto num = [&](size_t i) { return number(a, i); };
    switch (p->type) {
        case PropType::Bool: return PropValue(a[from] == "true" || a[from] == "1" || a[from] == "on");
        case PropType::Int: {
            Result<float> v = num(from);
            if (!v) return v.takeError();
            return PropValue(int(std::lround(*v)));
        }
        case PropType::UInt: {
            Result<float> v = num(from);
            if (!v) return v.takeError();
            return PropValue(uint32_t(std::lround(std::max(*v, 0.f))));
        }
        case PropType::Float: {
            Result<float> v = num(from);
            if (!v) return v.takeError();
            return PropValue(*v);
        }
        case PropType::Vec2:
        case PropType::Range: {
            Result<float> x = num(from), y = num(from + 1);
            if (!x) return x.takeError();
            if (!y) return y.takeError();
            return PropValue(glm::vec2(*x, *y));
        }
        case PropType::Enum:
            for (const EnumName& e : p->enums)
                if (a[from] == e.name) return PropValue(e.value);
            return makeError("\"" + a[from] + "\" is not " + enumChoices(*p));
        case PropType::String:
        case PropType::Path: return PropValue(a[from]);
        default: {
            Result<float> x = num(from);
            if (!x) return x.takeError();
            if (a.size() == from + 1) return PropValue(glm::vec3(*x));
            Result<float> y = num(from + 1), z = num(from + 2);
            if (!y) return y.takeError();
            if (!z) return z.takeError();
            return PropValue(glm::vec3(*x, *y, *z));
        }
    }
}

void add(CommandRegistry& r, std::string id, std::string label, std::string help, std::vector<std::string> keys,
         std::function<Status(Session&, const CommandArgs&)> run, std::function<std::string(const Session&, const CommandArgs&)> disabled, std::string args,
         bool editsDocument) {
    Command c;
    c.id = std::move(id);
    c.label = std::move(label);
    c.help = std::move(help);
    c.keys = std::move(keys);
    c.run = std::move(run);
    c.disabled = std::move(disabled);
    c.args = std::move(args);
    c.editsDocument = editsDocument;
    r.add(std::move(c));
}
}  // namespace cmd

void registerCommands(CommandRegistry& r) {
    registerFileCommands(r);
    registerViewCommands(r);
    registerTimelineCommands(r);
}

}  // namespace scree::editor
