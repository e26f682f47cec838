#include "deposit/Preset.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <glm/geometric.hpp>

#include "core/FileIO.h"
#include "core/Json.h"

namespace scree {

namespace fs = std::filesystem;

std::string DepositPreset::resolve(const std::string& relative) const {
    if (relative.empty()) return relative;
    return resolveRelativeTo(path.empty() ? std::string("./preset.json") : path, relative);
}

Result<DepositPreset> parsePreset(const std::string& text, const std::string& path) {
    Result<Json> parsed = parseJsonStrict(text, path);
    if (!parsed) return parsed.takeError();
    JsonErrors errs{path, {}};
    JsonObject root(*parsed, "$", errs);
    if (!root.valid()) return makeError(errs.message());
    if (Result<int> v = readDocumentHeader(root, errs, kPresetFormat, kPresetVersion, "preset"); !v) return v.takeError();
    DepositPreset p;
    p.path = path;
    if (root.string("name", p.name, true) && !validPresetName(p.name))
        errs.fail("$.name", "\"" + p.name.substr(0, 64) + "\" is not a preset name (1-64 of a-z, 0-9, _ and -)");
    root.string("description", p.description);
    std::string mapping = "uv";
    if (root.string("mapping", mapping)) {
        if (mapping == "uv") p.mapping = DepositMapping::Uv;
        else if (mapping == "triplanar") p.mapping = DepositMapping::Triplanar;
        else errs.fail("$.mapping", "expected \"uv\" or \"triplanar\", got \"" + mapping.substr(0, 64) + "\"");
    }
    if (auto t = root.object("textures", true)) {
        auto req = [&](const char* key, std::string& out) {
            if (t->string(key, out, true) && out.empty()) errs.fail(t->pathOf(key), "path must not be empty");
        };
        req("diffuse", p.textures.diffuse);
        req("normal", p.textures.normal);
        req("specular", p.textures.specular);
        if (t->has("packed")) req("packed", p.textures.packed);
        t->finish();
    }
    if (auto o = root.object("params", true)) {
        readDepositParams(*o, p.params, nullptr);
        if (!errs.failed() && glm::length(p.params.direction) < 1e-6f) errs.fail("$.params.direction", "direction must not be the zero vector");
        o->finish();
    }
    if (auto t = root.object("terrain")) {
        readDepositOverride(*t, p.terrain, errs);
        if (!errs.failed() && !p.terrain.preset.empty()) errs.fail("$.terrain.preset", "a preset's terrain block cannot name another preset");
    }
    root.finish();
    if (errs.failed()) return makeError(errs.message());
    return p;
}

Result<DepositPreset> loadPreset(const std::string& path) {
    Result<std::string> text = readTextFile(path, kMaxPresetFileBytes);
    if (!text) return text.takeError();
    Result<DepositPreset> p = parsePreset(*text, path);
    if (!p) return p;
    const std::string stem = fs::path(path).stem().string();
    if (p->name != stem)
        return makeError(path + ": $.name: \"" + p->name + "\" does not match the file name (expected \"" + stem + "\")");
    const PresetTextures& t = p->textures;
    const std::pair<const char*, const std::string*> maps[] = {
        {"diffuse", &t.diffuse}, {"normal", &t.normal}, {"specular", &t.specular}, {"packed", &t.packed}};
    for (const auto& [key, rel] : maps) {
        if (rel->empty()) continue;
        std::error_code ec;
        if (!fs::is_regular_file(p->resolve(*rel), ec))
            return makeError(path + ": $.textures." + key + ": no such file: " + p->resolve(*rel));
    }
    return p;
}

std::string serializePreset(const DepositPreset& p) {
    OrderedJson j;
    j["format"] = kPresetFormat;
    j["version"] = kPresetVersion;
    j["name"] = p.name;
    if (!p.description.empty()) j["description"] = p.description;
    j["mapping"] = p.mapping == DepositMapping::Triplanar ? "triplanar" : "uv";
    OrderedJson t = {{"diffuse", p.textures.diffuse}, {"normal", p.textures.normal}, {"specular", p.textures.specular}};
    if (!p.textures.packed.empty()) t["packed"] = p.textures.packed;
    j["textures"] = t;
    j["params"] = writeDepositParams(p.params);
    if (!p.terrain.empty()) j["terrain"] = writeDepositOverride(p.terrain);
    return j.dump(2) + "\n";
}

Status savePreset(const DepositPreset& preset, const std::string& path) {
    DepositPreset copy = preset;
    // Rebase texture paths from the old file's folder to the new one.
    const fs::path to = fs::absolute(fs::path(path)).parent_path();
    for (std::string* t : {&copy.textures.diffuse, &copy.textures.normal, &copy.textures.specular, &copy.textures.packed}) {
        if (t->empty()) continue;
        fs::path abs = fs::absolute(fs::path(preset.resolve(*t))).lexically_normal();
        *t = abs.lexically_proximate(to).string();
    }
    return writeFileAtomic(path, serializePreset(copy));
}

Status PresetLibrary::addFolder(const std::string& folder, PresetOrigin origin) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        if (origin == PresetOrigin::User) return okStatus();
        return makeError(folder + ": preset folder not found");
    }
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
        if (e.is_regular_file() && lowerExtension(e.path().string()) == ".json") files.push_back(e.path().string());
    if (ec) return makeError(folder + ": cannot list the preset folder (" + ec.message() + ")");
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
        Result<DepositPreset> p = loadPreset(f);
        if (!p) return p.takeError();
        p->origin = origin;
        add(std::move(*p));
        if (mPresets.size() > kMaxPresets)
            return makeError(f + ": more than " + std::to_string(kMaxPresets) + " presets");
    }
    return okStatus();
}

void PresetLibrary::add(DepositPreset preset) {
    for (DepositPreset& p : mPresets)
        if (p.name == preset.name) {
            p = std::move(preset);
            return;
        }
    mPresets.push_back(std::move(preset));
}

const DepositPreset* PresetLibrary::find(const std::string& name) const {
    int i = indexOf(name);
    return i < 0 ? nullptr : &mPresets[size_t(i)];
}

int PresetLibrary::indexOf(const std::string& name) const {
    for (size_t i = 0; i < mPresets.size(); ++i)
        if (mPresets[i].name == name) return int(i);
    return -1;
}

std::string PresetLibrary::names() const {
    std::vector<std::string> n;
    for (const DepositPreset& p : mPresets) n.push_back(p.name);
    std::sort(n.begin(), n.end());
    std::string out;
    for (const std::string& s : n) out += (out.empty() ? "" : ", ") + s;
    return out.empty() ? "none" : out;
}

Result<const DepositPreset*> PresetLibrary::duplicate(const std::string& from, const std::string& newName) {
    const DepositPreset* src = find(from);
    if (!src) return makeError("unknown preset \"" + from + "\" (known: " + names() + ")");
    if (!validPresetName(newName)) return makeError("\"" + newName.substr(0, 64) + "\" is not a preset name (1-64 of a-z, 0-9, _ and -)");
    if (find(newName)) return makeError("a preset named \"" + newName + "\" exists already");
    if (mPresets.size() >= kMaxPresets) return makeError("more than " + std::to_string(kMaxPresets) + " presets");
    DepositPreset copy = *src;
    copy.name = newName;
    copy.origin = PresetOrigin::User;
    // Texture paths stay relative to the source file until the copy is saved (savePreset rebases).
    mPresets.push_back(std::move(copy));
    return &mPresets.back();
}

Status PresetLibrary::savePreset(const std::string& name, const std::string& folder) {
    int i = indexOf(name);
    if (i < 0) return makeError("unknown preset \"" + name + "\" (known: " + names() + ")");
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) return makeError(folder + ": cannot create the preset folder (" + ec.message() + ")");
    const std::string path = (fs::path(folder) / (name + ".json")).string();
    DepositPreset& p = mPresets[size_t(i)];
    if (Status s = scree::savePreset(p, path); !s) return s;
    // Re-read what was written: the saved file is what later loads see (and it is validated).
    Result<DepositPreset> back = loadPreset(path);
    if (!back) return back.takeError();
    back->origin = p.origin;
    p = std::move(*back);
    return okStatus();
}

std::string builtinPresetDirectory() {
    if (const char* e = std::getenv("SCREE_PRESET_DIR"); e && *e) return e;
    return SCREE_PRESET_DIR;
}

std::string userPresetDirectory(const std::string& scenePath) {
    fs::path p = fs::path(scenePath.empty() ? "./scene.json" : scenePath).parent_path();
    return (p / "presets").string();
}

}  // namespace scree
