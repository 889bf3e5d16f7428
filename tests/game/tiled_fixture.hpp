// Helpers of the Tiled tests: inline TMX/JSON maps on the shipped tileset, positions of text, parse results.
#pragma once

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "level/level_file.hpp"
#include "level/level_schema.hpp"
#include "sim_fixture.hpp"

namespace deixis::game::testing {

/// Inline maps are parsed as if they were tests/levels/<name>, so "../../assets/tiled/deixis.tsx" is
/// the shipped tileset.
inline std::string fixturePath(const std::string& name) { return std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/" + name; }

/// The gid of a .lvl map character in a map whose first tileset is the shipped one (0 for none).
inline std::uint32_t gidOfSymbol(char c) {
    const auto names = legendNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i].symbol == c) return static_cast<std::uint32_t>(i) + 1;
    return 0;
}

/// CSV rows of gids for ASCII rows ('.' and ' ' are empty cells).
inline std::string csvOf(const std::vector<std::string>& rows) {
    std::string out;
    for (std::size_t r = 0; r < rows.size(); ++r) {
        for (std::size_t c = 0; c < rows[r].size(); ++c) {
            const char ch = rows[r][c];
            out += std::to_string(ch == ' ' ? 0u : gidOfSymbol(ch));
            if (c + 1 < rows[r].size() || r + 1 < rows.size()) out += ',';
        }
        out += '\n';
    }
    return out;
}

/// A TMX map: one CSV tile layer per entry of `layers` (ASCII rows in .lvl symbols, ' ' empty), then
/// `extra` (object layers, ...) before </map>. `properties` are <property .../> lines.
inline std::string tmxMap(const std::vector<std::vector<std::string>>& layers, const std::string& properties = "",
                          const std::string& extra = "", const std::string& mapAttrs = "orientation=\"orthogonal\"",
                          const std::string& tileset = "<tileset firstgid=\"1\" source=\"../../assets/tiled/deixis.tsx\"/>") {
    const std::size_t h = layers[0].size(), w = layers[0][0].size();
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<map version=\"1.8\" " + mapAttrs + " width=\"" +
                      std::to_string(w) + "\" height=\"" + std::to_string(h) +
                      "\" tilewidth=\"32\" tileheight=\"32\" infinite=\"0\">\n";
    if (!properties.empty()) out += " <properties>\n" + properties + " </properties>\n";
    out += " " + tileset + "\n";
    int id = 1;
    for (const auto& rows : layers) {
        out += " <layer id=\"" + std::to_string(id) + "\" name=\"layer" + std::to_string(id) + "\" width=\"" + std::to_string(w) +
               "\" height=\"" + std::to_string(h) + "\">\n  <data encoding=\"csv\">\n" + csvOf(rows) + "</data>\n </layer>\n";
        ++id;
    }
    return out + extra + "</map>\n";
}

/// `text` with its first `from` replaced by `to` (which must be there). Built by concatenation:
/// GCC 12 warns falsely (-Wrestrict) on std::string::replace with a temporary.
inline std::string replaceFirst(const std::string& text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.substr(0, at) + to + text.substr(at + from.size());
}

/// "line:col" of the first occurrence of `needle` in `text` (1-based, bytes), for expected positions.
inline std::string positionOf(const std::string& text, const std::string& needle, std::size_t from = 0) {
    const std::size_t at = text.find(needle, from);
    REQUIRE(at != std::string::npos);
    int line = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < at; ++i)
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    return std::to_string(line) + ":" + std::to_string(at - lineStart + 1);
}

/// "line:col" of a diagnostic.
inline std::string positionOf(const ai::Diagnostic& d) { return std::to_string(d.line) + ":" + std::to_string(d.col); }

/// Every diagnostic as formatted lines, for INFO.
inline std::string formatted(const LevelParse& p) {
    std::string all;
    for (const ai::Diagnostic& d : p.diagnostics) all += ai::format(d) + "\n";
    return all;
}

/// The errors of a parse that must fail.
inline std::vector<ai::Diagnostic> errorsOf(const std::string& text, const std::string& name) {
    const LevelParse p = parseLevelFile(text, fixturePath(name));
    INFO(formatted(p));
    CHECK_FALSE(p.level.has_value());
    std::vector<ai::Diagnostic> errors;
    for (const ai::Diagnostic& d : p.diagnostics)
        if (d.severity == ai::Severity::Error) errors.push_back(d);
    return errors;
}

/// The one error of a parse that must fail.
inline ai::Diagnostic onlyErrorOf(const std::string& text, const std::string& name) {
    const std::vector<ai::Diagnostic> errors = errorsOf(text, name);
    REQUIRE(errors.size() == 1);
    return errors[0];
}

/// A parse that must succeed.
inline Level tiledLevel(const std::string& text, const std::string& name) {
    const LevelParse p = parseLevelFile(text, fixturePath(name));
    INFO(formatted(p));
    REQUIRE(p.level.has_value());
    return *p.level;
}

/// A level with the fields that name files cleared: what two formats of one level share.
inline Level playable(Level level) { return withoutOrigin(std::move(level)); }

}  // namespace deixis::game::testing
