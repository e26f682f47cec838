#include "Probe.h"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace scree::editor {

struct Probe::State {
    nlohmann::json j = nlohmann::json::object();
};

Probe::Probe(std::string path) : mPath(std::move(path)), mState(std::make_unique<State>()) {}
Probe::~Probe() = default;

namespace {
nlohmann::json::json_pointer pointer(const std::string& key) {
    std::string p;
    for (char c : key) p += c == '.' ? '/' : c == '/' ? '|' : c;  // '/' in a name (an address) is kept as '|'
    return nlohmann::json::json_pointer("/" + p);
}
}  // namespace

void Probe::widget(const std::string& name, ImVec2 min, ImVec2 max, const std::string& text) {
    if (!active()) return;
    nlohmann::json& w = mState->j["widgets"][name];
    w["rect"] = {min.x, min.y, max.x - min.x, max.y - min.y};
    w["text"] = text;
}

void Probe::item(const std::string& name, const std::string& text) {
    if (!active()) return;
    widget(name, ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), text);
    if (ImGui::IsItemFocused()) mState->j["focus"]["item"] = name;
    if (ImGui::IsItemActive()) mState->j["focus"]["active"] = name;
}

void Probe::set(const std::string& key, double v) {
    if (active()) mState->j[pointer(key)] = v;
}
void Probe::set(const std::string& key, const std::string& v) {
    if (active()) mState->j[pointer(key)] = v;
}
void Probe::set(const std::string& key, bool v) {
    if (active()) mState->j[pointer(key)] = v;
}
void Probe::set(const std::string& key, std::initializer_list<double> v) {
    if (active()) mState->j[pointer(key)] = std::vector<double>(v);
}
void Probe::set(const std::string& key, const std::vector<std::string>& v) {
    if (active()) mState->j[pointer(key)] = v;
}

void Probe::append(const std::string& key, const std::string& jsonObject) {
    if (!active()) return;
    nlohmann::json& list = mState->j[pointer(key)];
    if (!list.is_array()) list = nlohmann::json::array();
    list.push_back(nlohmann::json::parse(jsonObject, nullptr, false));
}

void Probe::write(long frame) {
    if (!active()) return;
    nlohmann::json& j = mState->j;
    j["frame"] = frame;
    j["time"] = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    const std::string tmp = mPath + ".tmp";
    if (std::FILE* f = std::fopen(tmp.c_str(), "wb")) {
        const std::string text = j.dump();
        const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
        if (std::fclose(f) == 0 && ok) std::rename(tmp.c_str(), mPath.c_str());
    }
    j = nlohmann::json::object();
}

}  // namespace scree::editor
