#include "deposit/Preset.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <glm/geometric.hpp>

#include "core/FileIO.h"
#include "core/Json.h"
#include "core/PropertyJson.h"
#include "deposit/DepositJson.h"

namespace scree {

namespace fs = std::filesystem;

namespace {
const EnumName kMappings[] = {{"uv", int(DepositMapping::Uv)}, {"triplanar", int(DepositMapping::Triplanar)}};
static_assert(sizeof(DepositMapping) == sizeof(int));  // Enum properties store the int
const Property kPreset[] = {
    {"description", PropType::String, SCREE_FIELD(DepositPreset, description), 0, 0, "", Interp::None, {}, prop::kSkipIfEmpty,
     "What the preset is for"},
    {"mapping", PropType::Enum, SCREE_FIELD(DepositPreset, mapping), 0, 0, "", Interp::None, kMappings, 0,
     "uv: the mesh's UVs; triplanar: world space, no seams, one texel size everywhere"},
};
const DepositPreset kPresetDefaults{};
const PropertyTable kPresetTable{"preset", kPreset, &kPresetDefaults};
const Property kTextures[] = {
    {"diffuse", PropType::Path, SCREE_FIELD(PresetTextures, diffuse), 0, 0, "", Interp::None, {}, prop::kRequired, "DiffuseDeposit (sRGB)"},
    {"normal", PropType::Path, SCREE_FIELD(PresetTextures, normal), 0, 0, "", Interp::None, {}, prop::kRequired, "NormalDeposit"},
    {"specular", PropType::Path, SCREE_FIELD(PresetTextures, specular), 0, 0, "", Interp::None, {}, prop::kRequired, "SpecularDeposit"},
    {"packed", PropType::Path, SCREE_FIELD(PresetTextures, packed), 0, 0, "", Interp::None, {}, prop::kSkipIfEmpty,
     "The merged form: NormalDeposit.rgb + grey DiffuseDeposit in alpha (packed on load when absent)"},
};
const PresetTextures kTextureDefaults{};
const PropertyTable kTextureTable{"preset textures", kTextures, &kTextureDefaults};
}  // namespace

const PropertyTable& presetProperties() { return kPresetTable; }
const PropertyTable& presetTextureProperties() { return kTextureTable; }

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
    readProperties(root, kPresetTable, &p);
    if (auto t = root.object("textures", true)) {
        readProperties(*t, kTextureTable, &p.textures);
        t->finish();
    }
    if (auto o = root.object("params", true)) {
        readDepositParams(*o, p.params, nullptr);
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
    writeProperties(j, kPresetTable, &p);
    OrderedJson t = OrderedJson::object();
    writeProperties(t, kTextureTable, &p.textures);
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

void PresetLibrary::insert(DepositPreset preset, size_t index) {
    index = std::min(index, mPresets.size());
    mPresets.insert(mPresets.begin() + std::ptrdiff_t(index), std::move(preset));
}

bool PresetLibrary::remove(const std::string& name) {
    const int i = indexOf(name);
    if (i < 0) return false;
    mPresets.erase(mPresets.begin() + i);
    return true;
}

DepositPreset* PresetLibrary::findMutable(const std::string& name) {
    int i = indexOf(name);
    return i < 0 ? nullptr : &mPresets[size_t(i)];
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
    back->origin = p.origin == PresetOrigin::Builtin ? PresetOrigin::User : p.origin;  // saved next to a scene: the user's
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
