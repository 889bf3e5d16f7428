// `deixis level convert` and `deixis level tileset`: levels to and from Tiled maps, and the shipped tileset.
#pragma once

namespace deixis::app {

/// `level convert IN OUT`: argv[0] is "convert". Exit 0, 1 (invalid input, or OUT's format cannot
/// express the level), 2 (usage, unreadable or unwritable file).
int runLevelConvert(int argc, char** argv);

/// `level tileset OUT_DIR`: argv[0] is "tileset". Writes OUT_DIR/deixis.tsx and OUT_DIR/deixis.png.
int runLevelTileset(int argc, char** argv);

}  // namespace deixis::app
