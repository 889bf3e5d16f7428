// One header value edited in place in a .lvl or TMX file's text: a designer's comments and layout survive.
#include "level/level_edit.hpp"

#include "level/level_schema.hpp"

namespace deixis::game {

namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// [first, last) of `s` without surrounding blanks, as offsets.
std::pair<std::size_t, std::size_t> trimmed(std::string_view s, std::size_t first, std::size_t last) {
    while (first < last && blank(s[first])) ++first;
    while (last > first && blank(s[last - 1])) --last;
    return {first, last};
}

std::optional<std::string> editLvl(std::string_view text, std::string_view key, std::string_view value) {
    std::size_t insertAt = 0;  // after the last header line (a `key = value` or legend line)
    for (std::size_t start = 0; start < text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::size_t hash = text.substr(start, end - start).find('#');
        const std::size_t contentEnd = hash == std::string_view::npos ? end : start + hash;
        const auto [a, b] = trimmed(text, start, contentEnd);
        const std::string_view line = text.substr(a, b - a);
        if (line == "map:") break;
        if (const std::size_t eq = line.find('='); !line.empty() && eq != std::string_view::npos) {
            insertAt = end < text.size() ? end + 1 : end;
            const auto [ka, kb] = trimmed(text, a, a + eq);
            if (text.substr(ka, kb - ka) == key) {
                const auto [va, vb] = trimmed(text, a + eq + 1, b);
                std::string out(text.substr(0, va));
                out += value;
                out += text.substr(vb);
                return out;
            }
        }
        start = end + 1;
    }
    std::string out(text.substr(0, insertAt));
    if (insertAt > 0 && text[insertAt - 1] != '\n') out += '\n';
    out += std::string(key) + " = " + std::string(value) + "\n";
    out += text.substr(insertAt);
    return out;
}

std::optional<std::string> editTmx(std::string_view text, std::string_view key, std::string_view value, std::string* error) {
    // Map properties come before the first tileset or layer; properties after that belong to objects.
    std::size_t mapEnd = text.find("<tileset");
    for (const char* tag : {"<layer", "<objectgroup"}) mapEnd = std::min(mapEnd, text.find(tag));
    const std::string name = "name=\"" + std::string(key) + "\"";
    for (std::size_t p = text.find("<property"); p < mapEnd; p = text.find("<property", p + 1)) {
        const std::size_t close = text.find('>', p);
        if (close == std::string_view::npos) break;
        const std::string_view tag = text.substr(p, close - p);
        if (tag.find(name) == std::string_view::npos) continue;
        const std::size_t v = tag.find("value=\"");
        if (v == std::string_view::npos) break;
        const std::size_t first = p + v + 7, last = text.find('"', first);
        return std::string(text.substr(0, first)) + std::string(value) + std::string(text.substr(last));
    }
    const std::size_t props = text.find("<properties>");
    if (props >= mapEnd) {
        if (error) *error = "the map has no map properties to add " + std::string(key) + " to (add any map property in Tiled first)";
        return std::nullopt;
    }
    const std::size_t after = props + std::string_view("<properties>").size();
    const std::size_t lineStart = text.rfind('\n', props);
    const std::string indent(text.substr(lineStart == std::string_view::npos ? 0 : lineStart + 1,
                                         props - (lineStart == std::string_view::npos ? 0 : lineStart + 1)));
    const char* type = headerKeyType(key) == HeaderKeyType::Int ? "int" : "float";
    return std::string(text.substr(0, after)) + "\n" + indent + " <property name=\"" + std::string(key) + "\" type=\"" + type +
           "\" value=\"" + std::string(value) + "\"/>" + std::string(text.substr(after));
}

}  // namespace

std::optional<std::string> withHeaderValue(std::string_view text, LevelFormat format, std::string_view key,
                                           std::string_view value, std::string* error) {
    switch (format) {
        case LevelFormat::Lvl: return editLvl(text, key, value);
        case LevelFormat::Tmx: return editTmx(text, key, value, error);
        case LevelFormat::Tmj: break;
    }
    if (error) *error = "tuned JSON maps cannot be written with their layout kept (convert the map to .tmx or .lvl)";
    return std::nullopt;
}

}  // namespace deixis::game
