#include "Tools.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/euler_angles.hpp>

namespace scree::editor {

glm::vec3 eulerDegrees(const glm::quat& q) {
    float z = 0.f, y = 0.f, x = 0.f;
    glm::extractEulerAngleZYX(glm::mat4_cast(glm::normalize(q)), z, y, x);
    return glm::degrees(glm::vec3(x, y, z));
}

glm::quat fromEulerDegrees(const glm::vec3& d) {
    const glm::vec3 r = glm::radians(d);
    return glm::normalize(glm::quat_cast(glm::eulerAngleZYX(r.z, r.y, r.x)));
}

Result<Pose> poseOf(const World& w, const Address& a) {
    const Scene& s = w.scene();
    if (a.kind == ObjectKind::Instance) {
        const int i = s.instanceIndex(a.id);
        if (i < 0) return makeError(a.str() + ": no such rock");
        const Instance& inst = s.instances[size_t(i)];
        Pose p;
        p.position = inst.position;
        if (inst.anchor == Anchor::Terrain && w.terrain()) p.position.y += w.terrain()->height(p.position.x, p.position.z);
        p.rotation = fromEulerDegrees(inst.rotation);
        p.scale = inst.scale;
        return p;
    }
    if (a.kind == ObjectKind::LayerInstance) {
        const long row = w.rowOf(a);
        if (row < 0) return makeError(a.str() + ": the rock is not placed");
        const ScatterInstance& si = w.scatter().instances[size_t(row) - w.table().placed];
        return Pose{si.position, si.rotation, si.scale};
    }
    return makeError(a.str() + ": not a rock");
}

namespace {
bool near(const glm::vec3& a, const glm::vec3& b) { return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(1e-6f))); }
bool near(const glm::quat& a, const glm::quat& b) { return std::fabs(glm::dot(a, b)) > 1.f - 1e-7f; }
}  // namespace

Edit setPoses(const World& w, const std::vector<std::pair<Address, Pose>>& poses, const std::string& label, unsigned always) {
    std::vector<Edit> edits;
    const Scene& s = w.scene();
    for (const auto& [a, pose] : poses) {
        Result<Pose> old = poseOf(w, a);
        if (!old) continue;
        const Address obj = a.object();
        if ((always & posefield::kPosition) || !near(old->position, pose.position)) {
            glm::vec3 p = pose.position;
            if (a.kind == ObjectKind::Instance) {
                const Instance& inst = s.instances[size_t(s.instanceIndex(a.id))];
                if (inst.anchor == Anchor::Terrain && w.terrain()) p.y -= w.terrain()->height(p.x, p.z);
            }
            edits.push_back(setProperty(obj.with("position"), p, label));
        }
        if ((always & posefield::kRotation) || !near(old->rotation, pose.rotation)) edits.push_back(setProperty(obj.with("rotation"), eulerDegrees(pose.rotation), label));
        if ((always & posefield::kScale) || !near(old->scale, pose.scale)) edits.push_back(setProperty(obj.with("scale"), pose.scale, label));
    }
    return batch(std::move(edits), label);
}

Edit deleteRocks(const World& w, const std::vector<Address>& rocks) {
    std::vector<Edit> edits;
    for (const Address& a : rocks) {
        if (a.kind == ObjectKind::Instance && w.scene().instanceIndex(a.id) >= 0) edits.push_back(Edit{EraseInstance{a.id}, "Delete"});
        else if (a.kind == ObjectKind::LayerInstance && w.rowOf(a) >= 0) edits.push_back(setProperty(a.object().with("deleted"), true, "Delete"));
    }
    const std::string label = edits.size() == 1 ? "Delete rock" : "Delete " + std::to_string(edits.size()) + " rocks";
    return batch(std::move(edits), label);
}

Edit duplicateRocks(const World& w, const std::vector<Address>& rocks, glm::vec3 offset, std::vector<Address>* created) {
    const Scene& s = w.scene();
    std::vector<Edit> edits;
    uint32_t next = s.nextInstanceId();
    size_t index = s.instances.size();
    for (const Address& a : rocks) {
        Result<Pose> pose = poseOf(w, a);
        if (!pose) continue;
        Instance inst;
        inst.id = next++;
        inst.position = pose->position + offset;
        inst.rotation = eulerDegrees(pose->rotation);
        inst.scale = pose->scale;
        if (a.kind == ObjectKind::Instance) {
            const Instance& src = s.instances[size_t(s.instanceIndex(a.id))];
            inst.deposit = src.deposit;
        } else {
            // The layer's deposit, then the rock's own, as a hand-placed rock's single block.
            const ScatterLayer& L = s.layers[size_t(s.layerIndex(a.id))];
            inst.deposit = L.deposit;
            if (const InstanceOverride* o = L.findOverride(a.candidate)) {
                for (size_t i = 0; i < kDepositParamCount; ++i)
                    if (o->deposit.isSet(i)) (void)inst.deposit.setValue(i, o->deposit.value(i));
                if (!o->deposit.preset.empty()) inst.deposit.preset = o->deposit.preset;
            }
        }
        if (created) created->push_back(Address::instance(inst.id));
        edits.push_back(Edit{InsertInstance{inst, index++}, "Duplicate"});
    }
    const std::string label = edits.size() == 1 ? "Duplicate rock" : "Duplicate " + std::to_string(edits.size()) + " rocks";
    return batch(std::move(edits), label);
}

size_t assetOfRock(const World& w, const Address& rock) {
    const Scene& s = w.scene();
    int i = -1;
    if (rock.kind == ObjectKind::Instance && s.instanceIndex(rock.id) >= 0) i = s.assetIndex(s.instances[size_t(s.instanceIndex(rock.id))].asset);
    if (rock.kind == ObjectKind::LayerInstance && s.layerIndex(rock.id) >= 0) i = s.assetIndex(s.layers[size_t(s.layerIndex(rock.id))].asset);
    return i >= 0 && size_t(i) < w.assetCount() ? size_t(i) : 0;
}

Camera framingCamera(Bounds b, float yaw, float pitch, float room, float fov) {
    if (!b.valid) b.radius = 1.f;
    Camera cam;
    cam.fov = fov;
    const float dist = b.radius / std::sin(glm::radians(cam.fov * 0.5f)) * room;
    cam.target = b.center - glm::vec3(0.f, b.radius * 0.12f, 0.f);
    cam.position = cam.target + dist * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    cam.nearPlane = 0.05f;
    cam.farPlane = 100.f;
    return cam;
}

float restHeight(const World& w, const glm::quat& rotation, const glm::vec3& scale, size_t asset) {
    const RockAsset& rock = w.rock(asset < w.assetCount() ? asset : 0);
    const std::vector<glm::vec3>& pts = rock.supportPoints;
    if (pts.empty()) return rock.radius * scale.y;
    float lowest = 1e30f;
    for (const glm::vec3& p : pts) lowest = std::min(lowest, (rotation * (scale * p)).y);
    return -lowest;
}

Edit snapToGround(const World& w, const std::vector<Address>& rocks) {
    std::vector<std::pair<Address, Pose>> poses;
    if (!w.terrain()) return batch({}, "Snap to ground");
    for (const Address& a : rocks) {
        Result<Pose> p = poseOf(w, a);
        if (!p) continue;
        p->position.y = w.terrain()->height(p->position.x, p->position.z) + restHeight(w, p->rotation, p->scale, assetOfRock(w, a));
        poses.emplace_back(a, *p);
    }
    return setPoses(w, poses, "Snap to ground");
}

std::optional<glm::vec3> raycastTerrain(const Heightfield& t, glm::vec3 o, glm::vec3 d, float maxDistance) {
    d = glm::normalize(d);
    const float step = std::max(t.spacing() * 0.5f, 0.05f);
    auto above = [&](float s) {
        const glm::vec3 p = o + d * s;
        return p.y - t.height(p.x, p.z);
    };
    float prev = 0.f, prevH = above(0.f);
    if (prevH < 0.f) return std::nullopt;  // starts under the ground
    const float half = t.size() * 0.5f;
    for (float s = step; s <= maxDistance; s += step) {
        const glm::vec3 p = o + d * s;
        if ((std::fabs(p.x) > half * 1.5f || std::fabs(p.z) > half * 1.5f) && glm::dot(glm::vec2(p.x, p.z), glm::vec2(d.x, d.z)) > 0.f) break;
        const float h = above(s);
        if (h <= 0.f) {
            float lo = prev, hi = s;
            for (int i = 0; i < 24; ++i) {
                const float mid = 0.5f * (lo + hi);
                (above(mid) > 0.f ? lo : hi) = mid;
            }
            const glm::vec3 hit = o + d * hi;
            if (std::fabs(hit.x) > half || std::fabs(hit.z) > half) return std::nullopt;
            return hit;
        }
        prev = s;
        prevH = h;
    }
    return std::nullopt;
}

namespace {
void addSphere(Bounds& b, glm::vec3 c, float r) {
    if (!b.valid) {
        b = {c, r, true};
        return;
    }
    const float d = glm::length(c - b.center);
    if (d + r <= b.radius) return;
    if (d + b.radius <= r) {
        b = {c, r, true};
        return;
    }
    const float nr = 0.5f * (d + r + b.radius);
    b.center += (c - b.center) * ((nr - b.radius) / std::max(d, 1e-6f));
    b.radius = nr;
}
void addRow(Bounds& b, const World& w, size_t row) {
    const glm::mat4& m = w.table().model[row];
    const float s = std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
    addSphere(b, glm::vec3(m[3]), w.rockOfRow(row).radius * s);
}
void addTerrain(Bounds& b, const World& w) {
    const Heightfield* t = w.terrain();
    if (!t) return;
    const float half = t->size() * 0.5f;
    const float mid = 0.5f * (t->minHeight() + t->maxHeight()), dh = 0.5f * (t->maxHeight() - t->minHeight());
    addSphere(b, glm::vec3(0.f, mid, 0.f), std::sqrt(2.f * half * half + dh * dh));
}
}  // namespace

Bounds boundsOf(const World& w, const std::vector<Address>& objects) {
    Bounds b;
    for (const Address& a : objects) {
        if (a.kind == ObjectKind::Instance || a.kind == ObjectKind::LayerInstance) {
            const long r = w.rowOf(a);
            if (r >= 0) addRow(b, w, size_t(r));
        } else if (a.kind == ObjectKind::Layer) {
            const int li = w.scene().layerIndex(a.id);
            if (li >= 0)
                for (size_t r = w.table().layerBegin[size_t(li)]; r < w.table().layerBegin[size_t(li) + 1]; ++r) addRow(b, w, r);
        } else if (a.kind == ObjectKind::Terrain) {
            addTerrain(b, w);
        }
    }
    return b;
}

Bounds worldBounds(const World& w) {
    Bounds b;
    addTerrain(b, w);
    for (size_t r = 0; r < w.table().placed; ++r) addRow(b, w, r);
    if (!b.valid) b = {glm::vec3(0.f), 10.f, true};
    return b;
}

}  // namespace scree::editor
