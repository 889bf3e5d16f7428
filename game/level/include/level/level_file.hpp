// Level files of every format behind one entry point: .lvl text and Tiled maps (.tmx XML, .tmj/.json), read and written.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "level/level.hpp"

namespace deixis::game {

/// The formats a level file can have, chosen by the file name's extension.
enum class LevelFormat { Lvl, Tmx, Tmj };

/// .tmx -> Tmx; .tmj and .json -> Tmj; anything else -> Lvl (the level text format).
LevelFormat levelFormatOf(std::string_view path);

/// Parses a level file of any format (levelFormatOf(path)) from its bytes. A Tiled map's external
/// tilesets (.tsx, .tsj) are read from disk relative to `path` with readFile, and the tileset images
/// must exist there too; every such file goes into Level::dependencies. Diagnostics carry
/// `file:line:col`; for JSON maps the message starts with the JSON path of the bad value
/// (`layers[1].objects[0].type: unknown class 'gruntt'`). Never throws on bad input.
/// The level equals what the equivalent .lvl file gives: same tiles, same placements in the same
/// (row-major, north to south) order, same parameters.
/// `checks` Design adds the design warnings of `level check` (LevelChecks).
LevelParse parseLevelFile(std::string_view bytes, std::string_view path, LevelChecks checks = LevelChecks::File);

/// .lvl text of a level (header keys that differ from the defaults, then the map in the default
/// legend). Reads back to an equal level when levelTextLosses(level) is empty.
std::string writeLevelText(const Level& level);
/// What writeLevelText cannot express, one line each (per-object generator properties, a name with
/// '#' in it, ...); empty when the text says everything.
std::vector<std::string> levelTextLosses(const Level& level);

/// A Tiled map of the level, TMX or JSON, drawn with the tileset at `tilesetSource` (a path relative
/// to the written map, normally the shipped assets/tiled/deixis.tsx): a "terrain" tile layer, a
/// "things" tile layer, and an "objects" layer for the generators that carry their own properties.
/// Map properties hold the header keys. Reads back to an equal level.
std::string writeTmx(const Level& level, std::string_view tilesetSource);
std::string writeTmj(const Level& level, std::string_view tilesetSource);
/// What a Tiled map of `format` (Tmx or Tmj) cannot hold, one line each: header text (the name, a brain
/// path) that is not UTF-8, and for TMX control characters XML does not allow. Empty when the writers'
/// map reads back to an equal level; otherwise they still return a map, with such bytes replaced.
std::vector<std::string> tiledMapLosses(const Level& level, LevelFormat format);

/// The shipped tileset's .tsx text: one tile per legend name (legendNames() order, class = name) in a
/// sheet of `columns` columns of tileSize-pixel tiles, image file `imageSource`.
std::string writeTsx(std::string_view imageSource, int tileSize, int columns);
/// Rows of the tileset sheet for `columns` columns.
int tilesetRows(int columns);

/// Where the shipped tileset lives: `<repoRoot>/assets/tiled/deixis.tsx`.
std::string shippedTilesetPath();

}  // namespace deixis::game
