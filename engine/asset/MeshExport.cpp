#include "asset/MeshExport.h"

#include <tiny_gltf.h>

#include <cstdio>
#include <cstring>
#include <glm/common.hpp>
#include <sstream>

#include "core/FileIO.h"

namespace scree {
namespace {

std::string objText(const TriMesh& m, const std::string& name) {
    std::string out = "# Written by Scree (scree-asset smooth)\no " + name + "\n";
    char buf[160];
    for (const Vertex& v : m.vertices) {
        std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", v.position.x, v.position.y, v.position.z);
        out += buf;
    }
    for (const Vertex& v : m.vertices) {
        std::snprintf(buf, sizeof buf, "vt %.9g %.9g\n", v.uv.x, v.uv.y);
        out += buf;
    }
    for (const Vertex& v : m.vertices) {
        std::snprintf(buf, sizeof buf, "vn %.7g %.7g %.7g\n", v.normal.x, v.normal.y, v.normal.z);
        out += buf;
    }
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        const uint32_t a = m.indices[i] + 1, b = m.indices[i + 1] + 1, c = m.indices[i + 2] + 1;
        std::snprintf(buf, sizeof buf, "f %u/%u/%u %u/%u/%u %u/%u/%u\n", a, a, a, b, b, b, c, c, c);
        out += buf;
    }
    return out;
}

Result<std::string> gltfBytes(const TriMesh& m, const std::string& name, bool binary) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "Scree (scree-asset smooth)";
    tinygltf::Buffer buffer;
    auto append = [&](const void* p, size_t bytes) {
        size_t at = buffer.data.size();
        buffer.data.resize(at + bytes);
        std::memcpy(buffer.data.data() + at, p, bytes);
        return at;
    };
    const size_t nv = m.vertices.size();
    std::vector<float> pos, nrm, tan, uv;
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Vertex& v : m.vertices) {
        pos.insert(pos.end(), {v.position.x, v.position.y, v.position.z});
        nrm.insert(nrm.end(), {v.normal.x, v.normal.y, v.normal.z});
        tan.insert(tan.end(), {v.tangent.x, v.tangent.y, v.tangent.z, v.tangent.w < 0.f ? -1.f : 1.f});
        uv.insert(uv.end(), {v.uv.x, 1.f - v.uv.y});  // glTF's v runs down the image
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    struct Attr {
        const std::vector<float>* data;
        int type;
        const char* name;
    };
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    for (const Attr& a : {Attr{&pos, TINYGLTF_TYPE_VEC3, "POSITION"}, Attr{&nrm, TINYGLTF_TYPE_VEC3, "NORMAL"},
                          Attr{&tan, TINYGLTF_TYPE_VEC4, "TANGENT"}, Attr{&uv, TINYGLTF_TYPE_VEC2, "TEXCOORD_0"}}) {
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = append(a.data->data(), a.data->size() * 4);
        view.byteLength = a.data->size() * 4;
        view.target = TINYGLTF_TARGET_ARRAY_BUFFER;
        model.bufferViews.push_back(view);
        tinygltf::Accessor acc;
        acc.bufferView = int(model.bufferViews.size()) - 1;
        acc.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        acc.count = nv;
        acc.type = a.type;
        if (std::strcmp(a.name, "POSITION") == 0) {
            acc.minValues = {lo.x, lo.y, lo.z};
            acc.maxValues = {hi.x, hi.y, hi.z};
        }
        model.accessors.push_back(acc);
        prim.attributes[a.name] = int(model.accessors.size()) - 1;
    }
    tinygltf::BufferView iview;
    iview.buffer = 0;
    iview.byteOffset = append(m.indices.data(), m.indices.size() * 4);
    iview.byteLength = m.indices.size() * 4;
    iview.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
    model.bufferViews.push_back(iview);
    tinygltf::Accessor iacc;
    iacc.bufferView = int(model.bufferViews.size()) - 1;
    iacc.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    iacc.count = m.indices.size();
    iacc.type = TINYGLTF_TYPE_SCALAR;
    model.accessors.push_back(iacc);
    prim.indices = int(model.accessors.size()) - 1;
    model.buffers.push_back(buffer);
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(prim);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = name;
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    tinygltf::TinyGLTF writer;
    std::ostringstream out;
    if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary)) return makeError("cannot encode the glTF");
    return out.str();
}

}  // namespace

Status writeMesh(const TriMesh& m, const std::string& path, const std::string& name) {
    if (m.indices.empty()) return makeError(path + ": nothing to write (no triangles)");
    const std::string ext = lowerExtension(path);
    if (ext == ".obj") return writeFileAtomic(path, objText(m, name));
    if (ext == ".gltf" || ext == ".glb") {
        Result<std::string> bytes = gltfBytes(m, name, ext == ".glb");
        if (!bytes) return makeError(path + ": " + bytes.error());
        return writeFileAtomic(path, *bytes);
    }
    return makeError(path + ": write .obj, .gltf or .glb");
}

}  // namespace scree
