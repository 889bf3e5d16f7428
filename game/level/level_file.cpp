// The one entry point for level files: picks the reader by extension (.lvl text, Tiled TMX or JSON).
#include "level/level_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "level/tiled_map.hpp"

namespace deixis::game {

LevelFormat levelFormatOf(std::string_view path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".tmx") return LevelFormat::Tmx;
    if (ext == ".tmj" || ext == ".json") return LevelFormat::Tmj;
    return LevelFormat::Lvl;
}

LevelParse parseLevelFile(std::string_view bytes, std::string_view path, LevelChecks checks) {
    switch (levelFormatOf(path)) {
        case LevelFormat::Tmx: return tiled::readTiledLevel(bytes, path, false, checks);
        case LevelFormat::Tmj: return tiled::readTiledLevel(bytes, path, true, checks);
        case LevelFormat::Lvl: break;
    }
    return parseLevel(bytes, path, checks);
}

}  // namespace deixis::game
