// Editing one header value in a level file's text, keeping every other byte (comments, layout, order).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "level/level_file.hpp"

namespace deixis::game {

/// `text` (a level file of `format`) with header key `key` set to `value` (its text as a .lvl file
/// writes it): in a .lvl file the value of the key's line is replaced, the rest of the line (spacing,
/// a `# comment`) kept; a key the file does not set gets a line `key = value` after the last header
/// line. In a TMX map the `value` attribute of the map property is replaced, or a property is added to
/// the map's <properties>. nullopt with a one-line reason in *error when the text cannot be edited so
/// (a JSON map; a TMX map without map properties).
std::optional<std::string> withHeaderValue(std::string_view text, LevelFormat format, std::string_view key,
                                           std::string_view value, std::string* error);

}  // namespace deixis::game
