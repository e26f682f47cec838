#include "asset/ObjImport.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "core/FileIO.h"

namespace scree {
namespace {

// Only space and tab separate tokens; \r, \v and \f inside a line are refused.
bool isSpace(char c) { return c == ' ' || c == '\t'; }

constexpr double kMaxObjCoordinate = 1e6;  // metres; beyond this, squared lengths overflow floats

// A real-number token: strtod must consume it whole and give a finite, sane value.
bool parseReal(std::string_view tok, float& out) {
    if (tok.empty() || tok.size() > 64) return false;
    char buf[80];
    tok.copy(buf, tok.size());
    buf[tok.size()] = '\0';
    char* end = nullptr;
    errno = 0;
    double d = std::strtod(buf, &end);
    if (end != buf + tok.size() || errno == ERANGE || !std::isfinite(d) || std::fabs(d) > kMaxObjCoordinate) return false;
    out = float(d);
    return true;
}

// An index (1-based, or negative: relative to the end), never 0, that must name one of `count`.
// Gives the 0-based index.
bool parseIndex(std::string_view tok, long count, int& out) {
    if (tok.empty() || tok.size() > 11) return false;
    char buf[16];
    tok.copy(buf, tok.size());
    buf[tok.size()] = '\0';
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(buf, &end, 10);
    if (end != buf + tok.size() || errno == ERANGE || v == 0 || v < -count || v > count) return false;
    out = int(v > 0 ? v - 1 : count + v);
    return true;
}

std::string lineError(const std::string& name, size_t line, const std::string& what) {
    return name + ":" + std::to_string(line) + ": " + what;
}

std::string clip(std::string_view s, size_t n) { return std::string(s.substr(0, n)); }

}  // namespace

Result<PolyMesh> parseObj(const std::string& text, const std::string& name, const MeshImportOptions& options, ImportReport* report) {
    if (text.empty()) return makeError(name + ": file is empty");
    ImportReport localReport;
    ImportReport& rep = report ? *report : localReport;
    PolyMesh mesh;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> normals;
    std::vector<int> faceUv, faceN;
    size_t facesWithUv = 0, facesWithN = 0, faces = 0;
    std::string current;              // the current object or group name ("" before any)
    bool selected = options.object.empty();
    bool foundObject = options.object.empty();
    std::vector<std::string_view> toks;
    size_t lineNo = 0, pos = 0;
    // UTF-16 (a byte-order mark; Windows tools write it): one clear line instead of "NUL byte".
    if (text.size() >= 2 && ((uint8_t(text[0]) == 0xFF && uint8_t(text[1]) == 0xFE) || (uint8_t(text[0]) == 0xFE && uint8_t(text[1]) == 0xFF)))
        return makeError(name + ": UTF-16 text (save the OBJ as UTF-8 or ASCII)");
    while (pos < text.size()) {
        ++lineNo;
        size_t eol = text.find('\n', pos);
        if (eol == std::string::npos) eol = text.size();
        if (eol - pos > kMaxObjLineBytes) return makeError(lineError(name, lineNo, "line longer than " + std::to_string(kMaxObjLineBytes) + " bytes"));
        std::string_view line(text.data() + pos, eol - pos);
        pos = eol + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF
        for (char c : line) {
            if (c == '\0') return makeError(lineError(name, lineNo, "binary data (NUL byte) in a text OBJ"));
            if (c == '\r' || c == '\v' || c == '\f') return makeError(lineError(name, lineNo, "stray control character (CR, VT or FF) in a line"));
        }
        if (size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        toks.clear();
        for (size_t i = 0; i < line.size();) {
            while (i < line.size() && isSpace(line[i])) ++i;
            if (i >= line.size()) break;
            size_t start = i;
            while (i < line.size() && !isSpace(line[i])) ++i;
            toks.push_back(line.substr(start, i - start));
        }
        if (toks.empty()) continue;
        const std::string_view kw = toks[0];
        const size_t nt = toks.size();
        if (kw == "v" || kw == "vn" || kw == "vt") {
            const size_t need = kw == "v" || kw == "vn" ? 3 : 1, most = kw == "v" ? 7 : 3;  // v: xyz [w] or xyz rgb; vt: u [v [w]]
            if (nt - 1 < need) return makeError(lineError(name, lineNo, "'" + std::string(kw) + "' needs " + std::to_string(need) + " numbers"));
            if (nt - 1 > most) return makeError(lineError(name, lineNo, "too many numbers after '" + std::string(kw) + "'"));
            float f[7] = {0, 0, 0, 0, 0, 0, 0};
            for (size_t k = 1; k < nt; ++k)
                if (!parseReal(toks[k], f[k - 1]))
                    return makeError(lineError(name, lineNo, "'" + clip(toks[k], 32) + "' is not a finite number within +-1e6"));
            if (kw == "v") {
                if (nt - 1 >= 6) rep.note("vertex colours ignored");
                mesh.positions.emplace_back(f[0], f[1], f[2]);
            } else if (kw == "vt") {
                uvs.emplace_back(f[0], f[1]);
            } else {
                normals.emplace_back(f[0], f[1], f[2]);
            }
        } else if (kw == "f") {
            if (nt - 1 > size_t(kMaxObjFaceVertices))
                return makeError(lineError(name, lineNo, "face with more than " + std::to_string(kMaxObjFaceVertices) + " vertices"));
            if (nt - 1 < 3) return makeError(lineError(name, lineNo, "face with fewer than 3 vertices"));
            // Every corner is checked, selected or not: a broken file is broken whatever is picked.
            const size_t base = mesh.faceIndices.size();
            bool hasUv = true, hasN = true;
            for (size_t k = 1; k < nt; ++k) {
                std::string_view t = toks[k];
                size_t s1 = t.find('/');
                std::string_view vi = t.substr(0, s1);
                int v = 0, ti = -1, ni = -1;
                if (!parseIndex(vi, long(mesh.positions.size()), v))
                    return makeError(lineError(name, lineNo, "vertex index '" + clip(vi, 16) + "' is out of range (" + std::to_string(mesh.positions.size()) + " vertices so far)"));
                if (s1 != std::string_view::npos) {
                    std::string_view rest = t.substr(s1 + 1);
                    size_t s2 = rest.find('/');
                    std::string_view ts = rest.substr(0, s2);
                    std::string_view ns = s2 == std::string_view::npos ? std::string_view() : rest.substr(s2 + 1);
                    if (ts.empty() && s2 == std::string_view::npos)
                        return makeError(lineError(name, lineNo, "malformed face vertex '" + clip(t, 32) + "' (nothing after '/')"));
                    if (!ts.empty() && !parseIndex(ts, long(uvs.size()), ti))
                        return makeError(lineError(name, lineNo, "texture coordinate index '" + clip(ts, 16) + "' is out of range"));
                    if (s2 != std::string_view::npos && (ns.empty() || ns.find('/') != std::string_view::npos))
                        return makeError(lineError(name, lineNo, "malformed face vertex '" + clip(t, 32) + "'"));
                    if (!ns.empty() && !parseIndex(ns, long(normals.size()), ni))
                        return makeError(lineError(name, lineNo, "normal index '" + clip(ns, 16) + "' is out of range"));
                }
                mesh.faceIndices.push_back(v);
                faceUv.push_back(ti);
                faceN.push_back(ni);
                hasUv = hasUv && ti >= 0;
                hasN = hasN && ni >= 0;
            }
            // A corner repeated next to itself (a closing corner equal to the first, "f 1 2 3 1",
            // or a doubled one) is dropped; a face left with fewer than three is degenerate and
            // dropped. A vertex met again further on (a hole bridged into the polygon) stays:
            // prepareCage triangulates such a face.
            size_t count = faceUv.size() - base;
            for (size_t k = 0; k < count && count > 1;) {
                const size_t next = (k + 1) % count;
                if (mesh.faceIndices[base + k] == mesh.faceIndices[base + next]) {
                    mesh.faceIndices.erase(mesh.faceIndices.begin() + long(base + next));
                    faceUv.erase(faceUv.begin() + long(base + next));
                    faceN.erase(faceN.begin() + long(base + next));
                    --count;
                    rep.note("repeated corners (a closing corner equal to the first, or a doubled one) removed");
                    if (next == 0) break;
                } else {
                    ++k;
                }
            }
            if (count < 3) {
                mesh.faceIndices.resize(base);
                faceUv.resize(base);
                faceN.resize(base);
                rep.note("degenerate faces (fewer than three different corners) dropped");
                continue;
            }
            if (!selected) {
                mesh.faceIndices.resize(base);
                faceUv.resize(base);
                faceN.resize(base);
                continue;
            }
            if (!hasUv)
                for (size_t j = base; j < faceUv.size(); ++j) faceUv[j] = -1;  // a face with UVs on some corners only has none
            mesh.faceSizes.push_back(int(count));
            ++faces;
            facesWithUv += hasUv;
            facesWithN += hasN;
        } else if (kw == "o" || kw == "g") {
            // "g a b" puts the faces in groups a and b: each name can select them.
            std::vector<std::string> names;
            for (size_t k = 1; k < nt; ++k) names.emplace_back(toks[k]);
            if (names.empty()) names.emplace_back("default");
            for (const std::string& n : names) {
                bool known = false;
                for (const std::string& o : rep.objects) known = known || o == n;
                if (!known) rep.objects.push_back(n);
            }
            if (!options.object.empty()) {
                selected = false;
                for (const std::string& n : names) selected = selected || n == options.object;
                foundObject = foundObject || selected;
            }
            current = names.front();
        } else if (kw == "usemtl" || kw == "mtllib") {
            rep.note("materials ignored (Scree's textures come from the asset's own maps and bakes)");
        } else if (kw == "l" || kw == "p") {
            rep.note("lines and points ignored");
        } else if (kw == "vp" || kw == "curv" || kw == "curv2" || kw == "surf" || kw == "cstype" || kw == "deg" || kw == "bmat" || kw == "step" ||
                   kw == "t" || kw == "vw" || kw == "parm" || kw == "trim" || kw == "hole" || kw == "scrv" || kw == "sp" || kw == "end" ||
                   kw == "con") {
            return makeError(lineError(name, lineNo, "unsupported statement '" + std::string(kw) + "' (only polygon meshes are read)"));
        }
        // Anything else (s, smoothing groups; mg, lod, shadow_obj, trace_obj, ...) carries nothing Scree uses.
    }
    if (mesh.positions.empty()) return makeError(name + ": no vertices");
    if (!foundObject) {
        std::string list;
        for (const std::string& o : rep.objects) list += (list.empty() ? "" : ", ") + o;
        return makeError(name + ": no object or group named '" + options.object + "'" + (list.empty() ? " (the file has none)" : " (it has: " + list + ")"));
    }
    if (faces == 0)
        return makeError(name + ": no faces" + (options.object.empty() ? "" : " in '" + options.object + "'") +
                         (rep.notes.empty() || rep.notes.back().find("degenerate") == std::string::npos ? "" : " (every face is degenerate)"));
    if (facesWithUv > 0) {
        mesh.uvs = std::move(uvs);
        mesh.faceUvIndices = std::move(faceUv);
        if (facesWithUv < faces) rep.note(std::to_string(faces - facesWithUv) + " of " + std::to_string(faces) + " faces have no texture coordinates");
    } else if (!uvs.empty()) {
        rep.note("texture coordinates not used by any face");
    }
    if (facesWithN == faces && !normals.empty()) {
        mesh.normals = std::move(normals);
        mesh.faceNormalIndices = std::move(faceN);
    }
    return mesh;
}

Result<PolyMesh> readObj(const std::string& path, const MeshImportOptions& options, ImportReport* report) {
    Result<std::string> text = readTextFile(path, kMaxObjFileBytes);
    if (!text) return text.takeError();
    return parseObj(*text, path, options, report);
}

}  // namespace scree
