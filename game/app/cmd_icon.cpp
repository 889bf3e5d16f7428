// `deixis icon SIZE OUT.png`: the game's icon drawn by its renderer (the build makes the installed ones with it).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "render/icon.hpp"

namespace deixis::app {
namespace {

int runIcon(int argc, char** argv) {
    CLI::App cli{"Draws the game's icon, SIZE pixels square, with the game's own renderer (OSMesa, no display\n"
                 "needed): a corner of a room with the hero, a treasure, a grunt and a ghost. The build makes the\n"
                 "installed icons (hicolor 64, 128 and 256) with it.",
                 "deixis icon"};
    int size = 0;
    std::string out;
    cli.add_option("SIZE", size, "width and height in pixels")
        ->required()
        ->check(CLI::Range(render::kIconMinSize, render::kIconMaxSize));
    cli.add_option("OUT", out, "PNG file to write")->required();
    if (const std::optional<int> rc = parseCommandLine(cli, argc, argv, "icon")) return *rc;

    std::string why;
    const std::optional<render::Image> icon = render::renderIcon(size, &why);
    if (!icon) {
        std::fprintf(stderr, "deixis icon: error: cannot render the icon: %s\n", why.c_str());
        return kExitUsage;
    }
    if (!render::writePng(out, *icon, &why)) {
        std::fprintf(stderr, "%s\n", why.c_str());
        return kExitUsage;
    }
    std::printf("wrote %s (%d x %d pixels)\n", out.c_str(), icon->width, icon->height);
    return kExitOk;
}

const CommandRegistration kRegistration{{"icon", "draw the game's icon as a PNG with its own renderer", runIcon}};

}  // namespace
}  // namespace deixis::app
