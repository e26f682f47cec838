#include "render/ShaderLibrary.h"

#include <cstdlib>
#include <regex>
#include <set>
#include <sstream>

#include "core/FileIO.h"
#include "render/GlObjects.h"
#include "render/InstanceLayout.h"

namespace scree {

std::string defaultShaderDirectory() {
    if (const char* e = std::getenv("SCREE_SHADER_DIR"); e && *e) return e;
    return SCREE_SHADER_DIR;
}

ShaderLibrary::ShaderLibrary(std::string directory) : mDir(std::move(directory)) {}
ShaderLibrary::~ShaderLibrary() { clear(); }

void ShaderLibrary::clear() {
    for (auto& [key, id] : mPrograms) glDeleteProgram(id);
    mPrograms.clear();
}

namespace {
constexpr int kMaxIncludeDepth = 16;

Status expand(const std::string& dir, const std::string& file, std::vector<std::string>& files, std::string& out,
              int depth, std::set<std::string>& once) {
    if (depth > kMaxIncludeDepth) return makeError(dir + "/" + file + ": #include nested too deeply");
    // A generated include comes from its declaration, not from a file: instance_layout.glsl is
    // render/InstanceLayout.h's.
    const bool generated = file == "instance_layout.glsl";
    std::string path = generated ? "(generated) " + file : dir + "/" + file;
    Result<std::string> text = generated ? Result<std::string>(gpu::instanceLayout().glsl()) : readTextFile(path, 1u << 20);
    if (!text) return text.takeError();
    const int id = static_cast<int>(files.size());
    files.push_back(path);
    out += "#line 1 " + std::to_string(id) + "\n";
    std::istringstream in(*text);
    std::string line;
    int lineNo = 0;
    static const std::regex includeRe(R"(^\s*#\s*include\s+\"([^\"]+)\"\s*$)");
    static const std::regex pragmaOnce(R"(^\s*#\s*pragma\s+once\s*$)");
    while (std::getline(in, line)) {
        ++lineNo;
        std::smatch m;
        if (std::regex_match(line, m, includeRe)) {
            std::string inc = m[1].str();
            if (!once.count(inc)) {
                if (Status s = expand(dir, inc, files, out, depth + 1, once); !s)
                    return makeError(path + ":" + std::to_string(lineNo) + ": in #include: " + s.error());
            }
            out += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(id) + "\n";
        } else if (std::regex_match(line, pragmaOnce)) {
            once.insert(file);
            out += "\n";
        } else {
            out += line + "\n";
        }
    }
    return okStatus();
}

// Rewrites driver messages "0:12(5): error: x" (Mesa) or "0(12) : error x" (NVIDIA) as
// "file:12: error: x", keeping the first error line only.
std::string mapLog(const std::string& log, const std::vector<std::string>& files, const std::string& fallback) {
    static const std::regex mesa(R"(^\s*(\d+):(\d+)\(\d+\):\s*(.*)$)");
    static const std::regex nv(R"(^\s*(\d+)\((\d+)\)\s*:\s*(.*)$)");
    std::istringstream in(log);
    std::string line, firstAny;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nv)) {
            size_t id = std::stoul(m[1].str());
            std::string f = id < files.size() ? files[id] : fallback;
            std::string r = f + ":" + m[2].str() + ": " + m[3].str();
            if (line.find("error") != std::string::npos) return r;
            if (firstAny.empty()) firstAny = r;
        } else if (firstAny.empty() && !line.empty()) {
            firstAny = fallback + ": " + line;
        }
    }
    return firstAny.empty() ? fallback + ": compile failed with no log" : firstAny;
}
}  // namespace

Result<std::string> ShaderLibrary::preprocess(const std::string& file, const std::vector<std::string>& defines,
                                              std::vector<std::string>& files) const {
    std::string out = "#version 450 core\n";
    for (const std::string& d : defines) out += "#define " + d + "\n";
    std::set<std::string> once;
    if (Status s = expand(mDir, file, files, out, 0, once); !s) return s.takeError();
    return out;
}

Result<unsigned> ShaderLibrary::compileStage(unsigned stage, const std::string& file, const std::vector<std::string>& defines) const {
    std::vector<std::string> files;
    Result<std::string> src = preprocess(file, defines, files);
    if (!src) return src.takeError();
    GLuint sh = glCreateShader(stage);
    const char* p = src->c_str();
    glShaderSource(sh, 1, &p, nullptr);
    glCompileShader(sh);
    GLint ok = 0;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
        std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
        glGetShaderInfoLog(sh, len, nullptr, log.data());
        glDeleteShader(sh);
        return makeError(mapLog(log, files, mDir + "/" + file));
    }
    return static_cast<unsigned>(sh);
}

Result<unsigned> ShaderLibrary::computeProgram(const std::string& file, const std::vector<std::string>& defines) {
    std::string key = file;
    for (const std::string& d : defines) key += "|" + d;
    if (auto it = mPrograms.find(key); it != mPrograms.end()) return it->second;
    Result<unsigned> c = compileStage(GL_COMPUTE_SHADER, file, defines);
    if (!c) return c;
    GLuint prog = glCreateProgram();
    glAttachShader(prog, *c);
    glLinkProgram(prog);
    glDeleteShader(*c);
    GLint ok = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        glDeleteProgram(prog);
        return makeError(mDir + "/" + file + ": link failed");
    }
    mPrograms[key] = prog;
    return static_cast<unsigned>(prog);
}

Result<unsigned> ShaderLibrary::program(const std::string& vs, const std::string& fs, const std::vector<std::string>& defines) {
    std::string key = vs + "|" + fs;
    for (const std::string& d : defines) key += "|" + d;
    if (auto it = mPrograms.find(key); it != mPrograms.end()) return it->second;

    auto compile = [&](GLenum stage, const std::string& file) { return compileStage(stage, file, defines); };
    Result<unsigned> v = compile(GL_VERTEX_SHADER, vs);
    if (!v) return v;
    Result<unsigned> f = compile(GL_FRAGMENT_SHADER, fs);
    if (!f) {
        glDeleteShader(*v);
        return f;
    }
    GLuint prog = glCreateProgram();
    glAttachShader(prog, *v);
    glAttachShader(prog, *f);
    glLinkProgram(prog);
    glDeleteShader(*v);
    glDeleteShader(*f);
    GLint ok = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
        std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
        glGetProgramInfoLog(prog, len, nullptr, log.data());
        glDeleteProgram(prog);
        std::string first = log.substr(0, log.find('\n'));
        return makeError(mDir + "/" + fs + ": link failed: " + first);
    }
    mPrograms[key] = prog;
    return static_cast<unsigned>(prog);
}

}  // namespace scree
