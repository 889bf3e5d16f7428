// The sweep's pictures: a damage heat map over the level (OSMesa) and an outcome plot (gnuplot).
#include "sweep/sweep_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "files/files.hpp"
#include "render/context.hpp"
#include "render/font.hpp"
#include "render/renderer.hpp"
#include "render/screenshot.hpp"
#include "sim/simulation.hpp"

namespace deixis::app {

namespace {

/// Yellow (a little) -> red (the worst cell), by share of the worst cell; nothing stays untinted.
render::Colour heat(double share) {
    const float t = static_cast<float>(std::sqrt(std::clamp(share, 0.0, 1.0)));  // light damage still shows
    return {1.0f, 0.95f - 0.85f * t, 0.15f - 0.1f * t, 0.4f + 0.45f * t};
}

void drawCross(render::Renderer& r, float x, float y) {
    constexpr render::Colour kDeath{1.0f, 1.0f, 1.0f, 0.95f};
    constexpr float s = 0.3f;
    r.addLine({x - s, y - s}, {x + s, y + s}, kDeath);
    r.addLine({x - s, y + s}, {x + s, y - s}, kDeath);
}

}  // namespace

bool writeDamageMap(const std::string& path, const game::Level& level, const std::vector<const nlohmann::ordered_json*>& runs) {
    // Damage per cell, summed over the runs.
    std::vector<double> cells(static_cast<std::size_t>(level.width * level.height), 0.0);
    double worst = 0;
    for (const nlohmann::ordered_json* run : runs)
        for (const auto& h : (*run)["hurts"]) {
            const int x = static_cast<int>(std::floor(h[0].get<double>())), y = static_cast<int>(std::floor(h[1].get<double>()));
            if (x < 0 || y < 0 || x >= level.width || y >= level.height) continue;
            double& c = cells[static_cast<std::size_t>(y * level.width + x)];
            c += h[2].get<double>();
            worst = std::max(worst, c);
        }
    const int ppm = std::clamp(1600 / std::max(1, level.width), 16, 40);  // a whole map, readable tiles
    const int width = level.width * ppm, height = level.height * ppm + render::hudHeight(level.height * ppm);
    std::string error;
    auto ctx = render::createOsmesaContext(width, height, &error);
    std::unique_ptr<render::Renderer> renderer;
    if (ctx) renderer = render::Renderer::create(ctx->gl(), &error);
    if (!renderer) {
        std::fprintf(stderr, "deixis sweep: cannot render %s: %s\n", path.c_str(), error.c_str());
        return false;
    }
    game::Simulation sim(level, nullptr);  // the level at tick 0, as the game draws it
    for (int y = 0; y < level.height; ++y)
        for (int x = 0; x < level.width; ++x) {
            const double c = cells[static_cast<std::size_t>(y * level.width + x)];
            if (c <= 0) continue;
            renderer->addRect({static_cast<float>(x), static_cast<float>(y)}, {static_cast<float>(x + 1), static_cast<float>(y + 1)},
                              heat(c / worst));
        }
    int deaths = 0;
    for (const nlohmann::ordered_json* run : runs)
        if (!(*run)["death"].is_null()) {
            drawCross(*renderer, (*run)["death"]["at"][0].get<float>(), (*run)["death"]["at"][1].get<float>());
            ++deaths;
        }
    // The title sits in the band above the map (the HUD's place, unused here), shortened when the
    // map is too narrow for the whole sentence (labels use the HUD's font scale on large tiles).
    char title[200];
    std::snprintf(title, sizeof title, "%s: damage the hero took in %zu runs (yellow a little, red the most), x: %d deaths",
                  level.name.c_str(), runs.size(), deaths);
    const int glyphPixels = render::kGlyphAdvance * render::hudFontScale(height);
    if (static_cast<int>(std::strlen(title)) * glyphPixels > width - 2 * glyphPixels)
        std::snprintf(title, sizeof title, "%s: damage in %zu runs (yellow-red), x: %d deaths", level.name.c_str(),
                      runs.size(), deaths);
    renderer->addLabel({static_cast<float>(level.width) * 0.5f, static_cast<float>(level.height) + 0.15f}, title,
                       render::Colour{1, 1, 1, 1});
    renderer->draw(sim.world(), width, height, {0, false, 0});
    const render::Image image = render::readFramebuffer(ctx->gl(), width, height);
    renderer.reset();
    if (!render::writePng(path, image, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return false;
    }
    return true;
}

bool writeOutcomePlot(const std::string& path, const std::string& title, const std::vector<const nlohmann::ordered_json*>& runs) {
    // One column per outcome, each run a point at its finishing time, spread sideways a little by run.
    const char* const outcomes[] = {"completed", "died", "time_up", "running"};
    std::string data;
    for (const nlohmann::ordered_json* run : runs) {
        int column = 0;
        while (column < 3 && (*run)["outcome"] != outcomes[column]) ++column;
        const double spread = ((*run)["run"].get<int>() * 37 % 100) / 100.0 * 0.5 - 0.25;
        char line[64];
        std::snprintf(line, sizeof line, "%.3f %.2f\n", column + spread, (*run)["ticks"].get<double>() / 60.0);
        data += line;
    }
    const std::string dat = path + ".dat";
    std::string error;
    if (!game::writeFile(dat, data, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return false;
    }
    const std::string script = "set terminal pngcairo size 900,540 font 'sans,11'; set output '" + path + "';"
                               "set title '" + title + ": finishing time by outcome (" + std::to_string(runs.size()) + " runs)';"
                               "set ylabel 'seconds of game time'; set xrange [-0.6:3.6]; set yrange [0:*]; set grid ytics;"
                               "set xtics ('completed' 0, 'died' 1, 'time up' 2, 'running' 3);"
                               "plot '" + dat + "' using 1:2 with points pt 7 ps 0.8 lc rgb '#3060c0' notitle";
    const std::string command = "gnuplot -e \"" + script + "\" 2>/dev/null";
    const int rc = std::system(command.c_str());
    std::filesystem::remove(dat);
    if (rc != 0) {
        std::fprintf(stderr, "deixis sweep: gnuplot failed for %s (is gnuplot-nox installed?)\n", path.c_str());
        return false;
    }
    return true;
}

}  // namespace deixis::app
