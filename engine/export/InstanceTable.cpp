// The plain instance table (export/LevelExport.h): one CSV line or JSON object per rock.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/Progress.h"
#include "export/ExportCommon.h"
#include "export/LevelExport.h"

namespace scree {
namespace {

using json = nlohmann::json;

Result<std::string> instanceTableImpl(const World& world, const std::string& format) {
    if (format != "csv" && format != "json") return makeError("instance table: write csv or json, not '" + format + "'");
    const Scene& scene = world.evaluated();
    const InstanceTable& t = world.table();
    const size_t rows = t.hasTerrain ? t.size() - 1 : t.size();
    const size_t coverage = size_t(depositProperties().indexOf("coverage")), direction = size_t(depositProperties().indexOf("direction"));
    std::string out;
    if (format == "csv") out = "id,layer,asset,px,py,pz,qx,qy,qz,qw,sx,sy,sz,preset,coverage,dx,dy,dz\n";
    else out = "[\n";
    char buf[512];
    for (size_t r = 0; r < rows; ++r) {
        std::string layer;
        if (r >= t.placed)
            for (size_t l = 0; l + 1 < t.layerBegin.size(); ++l)
                if (r >= t.layerBegin[l] && r < t.layerBegin[l + 1]) layer = scene.layers[l].name;
        glm::vec3 p, s;
        glm::quat q;
        exportDecompose(t.model[r], p, q, s);
        float cov[3], dir[3];
        exportParamValues(coverage, t.deposit[r], cov);
        exportParamValues(direction, t.deposit[r], dir);
        const std::string preset = t.preset[r] >= 0 && size_t(t.preset[r]) < world.presets().size() ? world.presets().presets()[size_t(t.preset[r])].name : "";
        const std::string id = world.addressOf(r).str();
        const std::string& asset = scene.assets[t.asset[r]].name;
        if (format == "csv") {
            // RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
            auto field = [](const std::string& s) {
                if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
                std::string q = "\"";
                for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
                return q + "\"";
            };
            std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,", p.x, p.y, p.z, q.x, q.y, q.z, q.w, s.x, s.y, s.z);
            out += field(id) + "," + field(layer) + "," + field(asset) + buf + field(preset);
            std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g,%.9g\n", cov[0], dir[0], dir[1], dir[2]);
            out += buf;
        } else {
            json o{{"id", id}, {"layer", layer}, {"asset", asset}, {"position", {p.x, p.y, p.z}}, {"rotation", {q.x, q.y, q.z, q.w}},
                   {"scale", {s.x, s.y, s.z}}, {"preset", preset}, {"coverage", cov[0]}, {"direction", {dir[0], dir[1], dir[2]}}};
            out += "  " + o.dump(-1, ' ', false, json::error_handler_t::replace) + (r + 1 < rows ? ",\n" : "\n");
        }
        if ((r & 4095) == 0 && reportProgress(float(r) / float(std::max<size_t>(rows, 1)))) return makeError("cancelled");
    }
    if (format == "json") out += "]\n";
    return out;
}

}  // namespace

Result<std::string> instanceTable(const World& world, const std::string& format) {
    try {
        return instanceTableImpl(world, format);
    } catch (const std::exception& e) {  // memory, JSON: an error, not an abort
        return makeError(std::string("cannot write the instance table: ") + e.what());
    }
}

}  // namespace scree
