// scree-asset: looks at a mesh before it becomes a Scree asset, and prepares what it needs.
//   info MESH       counts, bounds, attributes, objects, topology problems, and what import does
//   smooth MESH     the OpenSubdiv limit surface at a level, written as OBJ or glTF
//   pack ...        an asset's merged textures (the article's packed set: diffuse+specular,
//                   normal+cavity, detail normal+detail diffuse)
// Exit codes: 0 success, 2 bad input or usage, 1 internal failure.
//
//   scree-asset info my_rock.glb
//   scree-asset smooth my_rock.obj --level 3 -o my_rock_smooth.glb
#include "ToolCli.h"

#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>

#include "asset/MeshExport.h"
#include "asset/MeshImport.h"
#include "asset/MeshInfo.h"
#include "asset/Subdivision.h"
#include "core/FileIO.h"
#include "core/Json.h"
#include "world/AssetCache.h"

using namespace scree;

namespace {
int info(const std::string& path, const MeshImportOptions& opts, bool json) {
    ImportReport rep;
    Result<PolyMesh> raw = readMesh(path, opts, &rep);
    if (!raw) return fail(raw.error(), 2);
    const MeshStats s = analyzeMesh(*raw);
    PolyMesh cage = *raw;
    ImportReport prep = rep;
    prep.notes.clear();
    Status ready = prepareCage(cage, opts, prep, path);
    Result<int> quads3 = ready ? uniformRefinedFaceCount(cage, 3, path) : Result<int>(makeError(ready.error()));
    if (json) {
        OrderedJson j = {{"file", path},
                         {"vertices", s.vertices},
                         {"faces", s.faces},
                         {"triangles", s.triangles},
                         {"quads", s.quads},
                         {"ngons", s.ngons},
                         {"largest_face", s.largestFace},
                         {"bounds_min", {s.boundsMin.x, s.boundsMin.y, s.boundsMin.z}},
                         {"bounds_max", {s.boundsMax.x, s.boundsMax.y, s.boundsMax.z}},
                         {"faces_with_uvs", s.facesWithUvs},
                         {"faces_with_normals", s.facesWithNormals},
                         {"edges", s.edges},
                         {"open_edges", s.openEdges},
                         {"non_manifold_edges", s.nonManifoldEdges},
                         {"degenerate_faces", s.degenerateFaces},
                         {"concave_faces", s.concaveFaces},
                         {"shells", s.shells},
                         {"objects", rep.objects},
                         {"problems", s.problems},
                         {"notes", rep.notes},
                         {"import", prep.notes},
                         {"subdivides", bool(quads3)}};
        if (quads3) j["quads_at_level_3"] = *quads3;
        else j["subdivision_error"] = quads3.error();
        std::printf("%s\n", j.dump(2).c_str());
        return 0;
    }
    const glm::vec3 size = s.boundsMax - s.boundsMin;
    std::printf("%s\n", path.c_str());
    std::printf("  vertices   %zu\n  faces      %zu (%zu triangles, %zu quads, %zu n-gons; largest %zu corners)\n", s.vertices, s.faces,
                s.triangles, s.quads, s.ngons, s.largestFace);
    std::printf("  bounds     (%.4g, %.4g, %.4g) to (%.4g, %.4g, %.4g); size %.4g x %.4g x %.4g\n", s.boundsMin.x, s.boundsMin.y,
                s.boundsMin.z, s.boundsMax.x, s.boundsMax.y, s.boundsMax.z, size.x, size.y, size.z);
    std::printf("  uvs        %s (%zu of %zu faces)\n", s.facesWithUvs == s.faces ? "yes" : s.facesWithUvs ? "some" : "no", s.facesWithUvs, s.faces);
    std::printf("  normals    %s (%zu of %zu faces; Scree computes its own from the limit surface)\n",
                s.facesWithNormals == s.faces ? "yes" : s.facesWithNormals ? "some" : "no", s.facesWithNormals, s.faces);
    std::printf("  edges      %zu (%zu open, %zu non-manifold); %zu shell%s\n", s.edges, s.openEdges, s.nonManifoldEdges, s.shells, s.shells == 1 ? "" : "s");
    if (!rep.objects.empty()) {
        std::string list;
        for (const std::string& o : rep.objects) list += (list.empty() ? "" : ", ") + (o.empty() ? std::string("(unnamed)") : o);
        std::printf("  objects    %s\n", list.c_str());
    }
    for (const std::string& p : s.problems) std::printf("  problem    %s\n", p.c_str());
    for (const std::string& n : rep.notes) std::printf("  note       %s\n", n.c_str());
    for (const std::string& n : prep.notes) std::printf("  import     %s\n", n.c_str());
    if (quads3) std::printf("  subdivides yes (%d quads at level 3)\n", *quads3);
    else std::printf("  subdivides NO: %s\n", quads3.error().c_str());
    return 0;
}

int smooth(const std::string& path, const MeshImportOptions& opts, int level, const std::string& out) {
    ImportReport rep;
    Result<PolyMesh> cage = importMesh(path, opts, &rep);
    if (!cage) return fail(cage.error(), 2);
    Result<TriMesh> m = subdivide(*cage, {.level = level}, path);
    if (!m) return fail(m.error(), 2);
    for (const std::string& n : rep.notes) std::fprintf(stderr, "note: %s: %s\n", path.c_str(), n.c_str());
    const std::string ext = lowerExtension(out);
    if (ext != ".obj" && ext != ".gltf" && ext != ".glb") return fail(out + ": write .obj, .gltf or .glb", 2);
    if (Status s = writeMesh(*m, out, std::filesystem::path(path).stem().string()); !s) return fail(s.error(), 1);
    std::printf("wrote %s: %zu triangles, %zu vertices (level %d)\n", out.c_str(), m->triangleCount(), m->vertices.size(), level);
    return 0;
}

int pack(const SurfaceTextures& t, const std::string& outDir, const std::string& stem) {
    MaterialImages m;
    struct Slot {
        const std::string* path;
        Image* img;
        int channels;
        const char* flag;
    };
    Slot slots[] = {{&t.diffuse, &m.diffuse, 3, "--diffuse"},         {&t.specular, &m.specular, 1, "--specular"},
                    {&t.normal, &m.normal, 3, "--normal"},            {&t.cavity, &m.cavity, 1, "--cavity"},
                    {&t.detailDiffuse, &m.detailDiffuse, 1, "--detail-diffuse"}, {&t.detailNormal, &m.detailNormal, 3, "--detail-normal"}};
    for (Slot& s : slots) {
        if (s.path->empty()) return fail(std::string(s.flag) + " is needed", 2);
        Result<Image> img = loadImage(*s.path);
        if (!img) return fail(img.error(), 2);
        Image& src = *img;
        Image adapted(src.width, src.height, s.channels);
        for (int y = 0; y < src.height; ++y)
            for (int x = 0; x < src.width; ++x)
                for (int c = 0; c < s.channels; ++c) adapted.at(x, y)[c] = src.at(x, y)[std::min(c, src.channels - 1)];
        *s.img = std::move(adapted);
    }
    if (Status s = packSurfaceMaps(m); !s) return fail(s.error(), 2);
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) return fail(outDir + ": cannot create the folder (" + ec.message() + ")", 1);
    for (auto [suffix, img] : {std::pair{"diffuse_specular", &m.diffuseSpecular}, {"normal_cavity", &m.normalCavity}, {"detail_packed", &m.detailPacked}}) {
        const std::string path = (std::filesystem::path(outDir) / (stem + "_" + suffix + ".png")).string();
        if (Status s = saveImage(path, *img); !s) return fail(s.error(), 1);
        std::printf("wrote %s\n", path.c_str());
    }
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Looks at a mesh before it becomes a Scree asset, and prepares what it needs.\n"
                 "  scree-asset info MESH | smooth MESH --level L -o OUT | pack --diffuse ... -o FOLDER"};
    app.require_subcommand(1);
    MeshImportOptions opts;
    std::string mesh, out, stem = "asset";
    bool json = false;
    int level = 3;
    CLI::App* infoCmd = app.add_subcommand("info", "Counts, bounds, attributes, objects, problems, and what import will repair");
    infoCmd->add_option("mesh", mesh, "Mesh file (.obj, .gltf, .glb)")->required();
    infoCmd->add_option("--object", opts.object, "One object, group or glTF mesh/node, by name");
    infoCmd->add_flag("--json", json, "Print the report as JSON");
    CLI::App* smoothCmd = app.add_subcommand("smooth", "The OpenSubdiv limit surface at a level, as OBJ or glTF");
    smoothCmd->add_option("mesh", mesh, "Mesh file (.obj, .gltf, .glb)")->required();
    smoothCmd->add_option("--object", opts.object, "One object, group or glTF mesh/node, by name");
    smoothCmd->add_option("--level", level, "Subdivision level")->check(CLI::Range(0, kMaxSubdivisionLevel))->capture_default_str();
    smoothCmd->add_option("-o,--output", out, "Output: .obj, .gltf (buffer embedded) or .glb")->required();
    SurfaceTextures t;
    CLI::App* packCmd = app.add_subcommand("pack", "An asset's merged textures (diffuse+specular, normal+cavity, detail pair)");
    packCmd->add_option("--diffuse", t.diffuse, "Diffuse map (sRGB)");
    packCmd->add_option("--specular", t.specular, "Specular map (grey)");
    packCmd->add_option("--normal", t.normal, "Tangent-space normal map");
    packCmd->add_option("--cavity", t.cavity, "Cavity map (grey; scree-bake makes one)");
    packCmd->add_option("--detail-diffuse", t.detailDiffuse, "Detail diffuse (grey)");
    packCmd->add_option("--detail-normal", t.detailNormal, "Detail normal map");
    packCmd->add_option("-o,--output", out, "Folder for <name>_diffuse_specular.png, _normal_cavity.png, _detail_packed.png")->required();
    packCmd->add_option("--name", stem, "File name stem")->capture_default_str();
    if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;
    if (infoCmd->parsed()) return info(mesh, opts, json);
    if (smoothCmd->parsed()) return smooth(mesh, opts, level, out);
    return pack(t, out, stem);
}
