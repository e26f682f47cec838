#include "asset/ObjImport.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "core/FileIO.h"

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

namespace scree {
namespace {

// Only space and tab separate tokens for tinyobj; \r, \v and \f are refused below.
bool isSpace(char c) { return c == ' ' || c == '\t'; }

constexpr double kMaxObjCoordinate = 1e6;  // metres; beyond this, squared lengths overflow floats

// Checks a real-number token: strtod must consume it whole and give a finite, sane value.
bool validReal(std::string_view tok) {
    if (tok.empty() || tok.size() > 64) return false;
    std::string s(tok);
    char* end = nullptr;
    errno = 0;
    double d = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(d)) return false;
    return std::fabs(d) <= kMaxObjCoordinate;
}

// Checks an index (possibly negative, never 0) that must fit in [-limit, limit].
bool validIndex(std::string_view tok, long limit) {
    if (tok.empty() || tok.size() > 11) return false;
    std::string s(tok);
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(s.c_str(), &end, 10);
    if (end != s.c_str() + s.size() || errno == ERANGE) return false;
    return v != 0 && v >= -limit && v <= limit;
}

std::string lineError(const std::string& name, size_t line, const std::string& what) {
    return name + ":" + std::to_string(line) + ": " + what;
}

// The validating pre-pass. It does not merely check the text: it rewrites it into the subset
// tinyobj is then given (v, vt, vn and f statements only, single spaces, \n line ends, no
// comments), so the library never tokenises anything this pass did not check. Returns an error
// message, or "" with `clean` filled.
std::string prevalidate(const std::string& text, const std::string& name, std::string& clean) {
    long nv = 0, nvt = 0, nvn = 0;
    size_t lineNo = 0, pos = 0;
    clean.clear();
    clean.reserve(text.size());
    while (pos < text.size()) {
        ++lineNo;
        size_t eol = text.find('\n', pos);
        if (eol == std::string::npos) eol = text.size();
        if (eol - pos > kMaxObjLineBytes)
            return lineError(name, lineNo, "line longer than " + std::to_string(kMaxObjLineBytes) + " bytes");
        std::string_view line(text.data() + pos, eol - pos);
        pos = eol + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF
        for (char c : line) {
            if (c == '\0') return lineError(name, lineNo, "binary data (NUL byte) in a text OBJ");
            if (c == '\r' || c == '\v' || c == '\f') return lineError(name, lineNo, "stray control character (CR, VT or FF) in a line");
        }
        if (size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        // Tokenise.
        std::string_view toks[kMaxObjFaceVertices + 1];
        size_t nt = 0, i = 0;
        bool tooMany = false;
        while (i < line.size()) {
            while (i < line.size() && isSpace(line[i])) ++i;
            if (i >= line.size()) break;
            size_t start = i;
            while (i < line.size() && !isSpace(line[i])) ++i;
            if (nt < std::size(toks)) toks[nt++] = line.substr(start, i - start);
            else tooMany = true;
        }
        if (nt == 0) continue;
        std::string_view kw = toks[0];
        if (kw == "v" || kw == "vn" || kw == "vt") {
            size_t need = kw == "vt" ? 2 : 3, most = kw == "v" ? 6 : 3;  // v may carry an RGB colour
            if (nt - 1 < need) return lineError(name, lineNo, "'" + std::string(kw) + "' needs " + std::to_string(need) + " numbers");
            if (tooMany || nt - 1 > most) return lineError(name, lineNo, "too many numbers after '" + std::string(kw) + "'");
            for (size_t k = 1; k < nt; ++k)
                if (!validReal(toks[k]))
                    return lineError(name, lineNo, "'" + std::string(toks[k].substr(0, 32)) + "' is not a finite number within +-1e6");
            // Only what we use goes on: positions (no colours), 2D texture coordinates, normals.
            size_t keep = kw == "vt" ? 2 : 3;
            clean += kw;
            for (size_t k = 1; k <= keep; ++k) {
                clean += ' ';
                clean += toks[k];
            }
            clean += '\n';
            (kw == "v" ? nv : kw == "vt" ? nvt : nvn)++;
        } else if (kw == "f") {
            if (tooMany || nt - 1 > size_t(kMaxObjFaceVertices))
                return lineError(name, lineNo, "face with more than " + std::to_string(kMaxObjFaceVertices) + " vertices");
            if (nt - 1 < 3) return lineError(name, lineNo, "face with fewer than 3 vertices");
            clean += 'f';
            for (size_t k = 1; k < nt; ++k) {
                std::string_view t = toks[k];
                size_t s1 = t.find('/');
                std::string_view vi = t.substr(0, s1);
                if (!validIndex(vi, nv))
                    return lineError(name, lineNo, "vertex index '" + std::string(vi.substr(0, 16)) + "' is out of range (" + std::to_string(nv) + " vertices so far)");
                if (s1 != std::string_view::npos) {
                    std::string_view rest = t.substr(s1 + 1);
                    size_t s2 = rest.find('/');
                    std::string_view ti = rest.substr(0, s2);
                    std::string_view ni = s2 == std::string_view::npos ? std::string_view() : rest.substr(s2 + 1);
                    if (ti.empty() && s2 == std::string_view::npos)
                        return lineError(name, lineNo, "malformed face vertex '" + std::string(t.substr(0, 32)) + "' (nothing after '/')");
                    if (!ti.empty() && !validIndex(ti, nvt))
                        return lineError(name, lineNo, "texture coordinate index '" + std::string(ti.substr(0, 16)) + "' is out of range");
                    if (s2 != std::string_view::npos && (ni.empty() || ni.find('/') != std::string_view::npos))
                        return lineError(name, lineNo, "malformed face vertex '" + std::string(t.substr(0, 32)) + "'");
                    if (!ni.empty() && !validIndex(ni, nvn))
                        return lineError(name, lineNo, "normal index '" + std::string(ni.substr(0, 16)) + "' is out of range");
                }
                clean += ' ';
                clean += t;
            }
            clean += '\n';
        } else if (kw == "vp" || kw == "curv" || kw == "curv2" || kw == "surf" || kw == "cstype" || kw == "t" || kw == "vw") {
            return lineError(name, lineNo, "unsupported statement '" + std::string(kw) + "' (only polygon meshes are read)");
        }
        // Everything else (o, g, s, usemtl, mtllib, l, p, ...) carries nothing Scree uses and
        // is not passed on.
    }
    if (nv == 0) return name + ": no vertices";
    return {};
}

}  // namespace

Result<PolyMesh> parseObj(const std::string& text, const std::string& name) {
    if (text.empty()) return makeError(name + ": file is empty");
    std::string clean;
    if (std::string e = prevalidate(text, name, clean); !e.empty()) return makeError(e);

    tinyobj::ObjReaderConfig config;
    config.triangulate = false;  // keep quads and n-gons: the subdivision needs the real cage
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(clean, std::string(), config)) {
        std::string err = reader.Error();
        while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
        if (size_t nl = err.find('\n'); nl != std::string::npos) err = err.substr(0, nl);
        return makeError(name + ": " + (err.empty() ? "cannot parse" : err));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    PolyMesh mesh;
    size_t nv = attrib.vertices.size() / 3;
    mesh.positions.resize(nv);
    for (size_t i = 0; i < nv; ++i)
        mesh.positions[i] = {attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]};

    bool anyUv = false, allUv = true, anyN = false, allN = true;
    for (const auto& shape : reader.GetShapes())
        for (const auto& idx : shape.mesh.indices) {
            if (idx.texcoord_index >= 0) anyUv = true;
            else allUv = false;
            if (idx.normal_index >= 0) anyN = true;
            else allN = false;
        }
    if (anyUv && !allUv) return makeError(name + ": some faces have texture coordinates and others do not");
    bool useUv = anyUv;
    bool useN = anyN && allN;
    if (useUv) {
        size_t nt = attrib.texcoords.size() / 2;
        mesh.uvs.resize(nt);
        for (size_t i = 0; i < nt; ++i) mesh.uvs[i] = {attrib.texcoords[2 * i], attrib.texcoords[2 * i + 1]};
    }
    if (useN) {
        size_t nn = attrib.normals.size() / 3;
        mesh.normals.resize(nn);
        for (size_t i = 0; i < nn; ++i)
            mesh.normals[i] = {attrib.normals[3 * i], attrib.normals[3 * i + 1], attrib.normals[3 * i + 2]};
    }
    for (const auto& shape : reader.GetShapes()) {
        size_t offset = 0;
        for (unsigned char fv : shape.mesh.num_face_vertices) {
            mesh.faceSizes.push_back(fv);
            for (size_t k = 0; k < fv; ++k) {
                const auto& idx = shape.mesh.indices[offset + k];
                if (idx.vertex_index < 0 || static_cast<size_t>(idx.vertex_index) >= nv)
                    return makeError(name + ": vertex index out of range");
                mesh.faceIndices.push_back(idx.vertex_index);
                if (useUv) {
                    if (size_t(idx.texcoord_index) >= mesh.uvs.size()) return makeError(name + ": texture coordinate index out of range");
                    mesh.faceUvIndices.push_back(idx.texcoord_index);
                }
                if (useN) mesh.faceNormalIndices.push_back(idx.normal_index);
            }
            offset += fv;
        }
    }
    if (mesh.faceSizes.empty()) return makeError(name + ": no faces");
    // Degenerate faces (a vertex repeated) break the subdivision topology.
    size_t off = 0;
    for (size_t f = 0; f < mesh.faceSizes.size(); ++f) {
        int n = mesh.faceSizes[f];
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
                if (mesh.faceIndices[off + a] == mesh.faceIndices[off + b])
                    return makeError(name + ": face " + std::to_string(f + 1) + " uses the same vertex twice");
        off += static_cast<size_t>(n);
    }
    return mesh;
}

Result<PolyMesh> importObj(const std::string& path) {
    Result<std::string> text = readTextFile(path, kMaxObjFileBytes);
    if (!text) return text.takeError();
    return parseObj(*text, path);
}

}  // namespace scree
