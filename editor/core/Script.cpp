#include "Script.h"

#include <sstream>

#include "core/FileIO.h"

namespace scree::editor {

Result<std::vector<ScriptCommand>> parseScript(const std::string& text, const std::string& path) {
    std::vector<ScriptCommand> out;
    std::istringstream in(text);
    std::string raw;
    int line = 0;
    while (std::getline(in, raw)) {
        ++line;
        ScriptCommand c;
        c.line = line;
        std::vector<std::string> words;
        std::string cur;
        bool quoted = false, has = false;
        for (size_t i = 0; i < raw.size(); ++i) {
            const char ch = raw[i];
            if (quoted) {
                if (ch == '"') quoted = false;
                else cur += ch;
            } else if (ch == '"') {
                quoted = has = true;
            } else if (ch == '#') {
                break;
            } else if (ch == ' ' || ch == '\t' || ch == '\r') {
                if (has) words.push_back(cur), cur.clear(), has = false;
            } else {
                cur += ch;
                has = true;
            }
        }
        if (quoted) return makeError(path + ":" + std::to_string(line) + ": a quote is not closed");
        if (has) words.push_back(cur);
        if (words.empty()) continue;
        c.verb = words.front();
        c.args.assign(words.begin() + 1, words.end());
        out.push_back(std::move(c));
    }
    return out;
}

Result<std::vector<ScriptCommand>> loadScript(const std::string& path) {
    Result<std::string> text = readTextFile(path, 4 << 20);
    if (!text) return text.takeError();
    return parseScript(*text, path);
}

}  // namespace scree::editor
