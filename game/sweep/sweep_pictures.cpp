// The sweep's pictures: a damage heat map over the level (OSMesa) and an outcome plot (gnuplot).
#include "sweep/sweep_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "files/gnuplot.hpp"
#include "render/context.hpp"
#include "render/font.hpp"
#include "render/renderer.hpp"
#include "render/screenshot.hpp"
#include "sim/simulation.hpp"

namespace deixis::app {

namespace {

constexpr int kMinBinPixels = 12;   // a heat bin is at least this wide in the picture, visible at overview size
constexpr int kMinPictureWidth = 720;  // room for the title and the scale beside a small map
constexpr int kTextScale = 2;       // the 5x7 font at twice its size
constexpr int kMargin = 12;

/// Yellow (a little) -> red (the top of the scale); nothing hurt stays untinted.
render::Colour heat(double share) {
    const float t = static_cast<float>(std::sqrt(std::clamp(share, 0.0, 1.0)));  // light damage still shows
    return {1.0f, 0.95f - 0.85f * t, 0.15f - 0.1f * t, 0.4f + 0.45f * t};
}

struct Rgb {
    std::uint8_t r, g, b;
};

Rgb toRgb(render::Colour c) {
    auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    return {byte(c.r), byte(c.g), byte(c.b)};
}

/// `c` blended over `under` by its alpha, as the renderer blends a heat rectangle over the floor.
Rgb over(render::Colour c, render::Colour under) {
    return toRgb({c.r * c.a + under.r * (1 - c.a), c.g * c.a + under.g * (1 - c.a), c.b * c.a + under.b * (1 - c.a), 1});
}

void put(render::Image& im, int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
    std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) + static_cast<std::size_t>(x)) * 4];
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
}

void fill(render::Image& im, int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) put(im, x, y, c);
}

int textWidth(std::string_view text) { return static_cast<int>(text.size()) * render::kGlyphAdvance * kTextScale; }

/// The HUD's 5x7 font, scaled, with its top-left corner at (x, y); characters outside ASCII show as '?'.
void drawText(render::Image& im, int x, int y, std::string_view text, Rgb c) {
    for (const char ch : text) {
        for (int gy = 0; gy < render::kGlyphHeight; ++gy)
            for (int gx = 0; gx < render::kGlyphWidth; ++gx)
                if (render::glyphPixel(ch, gx, gy))
                    fill(im, x + gx * kTextScale, y + gy * kTextScale, x + (gx + 1) * kTextScale, y + (gy + 1) * kTextScale, c);
        x += render::kGlyphAdvance * kTextScale;
    }
}

/// A death cross of fixed size in pixels, white on a black outline, so it shows on any tile and at any
/// scale (the renderer's one-pixel lines vanish when a large map is scaled down).
void drawCross(render::Image& im, int cx, int cy, int r) {
    for (const bool outline : {true, false})
        for (int t = -r; t <= r; ++t)
            for (int w = outline ? -2 : -1; w <= (outline ? 2 : 0); ++w) {
                const Rgb c = outline ? Rgb{0, 0, 0} : Rgb{255, 255, 255};
                put(im, cx + t + w, cy + t, c);
                put(im, cx + t + w, cy - t, c);
            }
}

/// Damage summed per bin of bin x bin cells; the worst bin's value.
struct HeatBins {
    int bin = 1, columns = 0, rows = 0;
    std::vector<double> value;
    double worst = 0;
};

HeatBins binDamage(const game::Level& level, const std::vector<const nlohmann::ordered_json*>& runs, int bin) {
    HeatBins h;
    h.bin = bin;
    h.columns = (level.width + bin - 1) / bin;
    h.rows = (level.height + bin - 1) / bin;
    h.value.assign(static_cast<std::size_t>(h.columns * h.rows), 0.0);
    for (const nlohmann::ordered_json* run : runs)
        for (const auto& hurt : (*run)["hurts"]) {
            const int x = static_cast<int>(std::floor(hurt[0].get<double>())), y = static_cast<int>(std::floor(hurt[1].get<double>()));
            if (x < 0 || y < 0 || x >= level.width || y >= level.height) continue;
            double& v = h.value[static_cast<std::size_t>((y / bin) * h.columns + x / bin)];
            v += hurt[2].get<double>();
            h.worst = std::max(h.worst, v);
        }
    return h;
}

/// The map as the game draws it with the heat on top, cropped to the map and scaled down by `shrink`.
std::optional<render::Image> renderMap(const game::Level& level, const HeatBins& heatBins, double top, int ppm, int shrink,
                                       render::Camera* camera, std::string* error) {
    const int width = level.width * ppm, height = level.height * ppm + render::hudHeight(level.height * ppm);
    auto ctx = render::createOsmesaContext(width, height, error);
    std::unique_ptr<render::Renderer> renderer;
    if (ctx) renderer = render::Renderer::create(ctx->gl(), error);
    if (!renderer) return std::nullopt;
    game::Simulation sim(level, nullptr);  // the level at tick 0, as the game draws it
    for (int by = 0; by < heatBins.rows; ++by)
        for (int bx = 0; bx < heatBins.columns; ++bx) {
            const double v = heatBins.value[static_cast<std::size_t>(by * heatBins.columns + bx)];
            if (v <= 0) continue;
            const int b = heatBins.bin;
            renderer->addRect({static_cast<float>(bx * b), static_cast<float>(by * b)},
                              {static_cast<float>(std::min(level.width, (bx + 1) * b)), static_cast<float>(std::min(level.height, (by + 1) * b))},
                              heat(v / top));
        }
    renderer->draw(sim.world(), width, height, {0, false, 0});
    const render::Image full = render::readFramebuffer(ctx->gl(), width, height);
    *camera = renderer->camera();
    renderer.reset();
    // The map's pixels: from the camera's corners of the map.
    const render::Point a = camera->worldToScreen({0, 0});
    const render::Point b = camera->worldToScreen({static_cast<float>(level.width), static_cast<float>(level.height)});
    const int x0 = std::clamp(static_cast<int>(std::lround(std::min(a.x, b.x))), 0, width);
    const int x1 = std::clamp(static_cast<int>(std::lround(std::max(a.x, b.x))), x0, width);
    const int y0 = std::clamp(static_cast<int>(std::lround(std::min(a.y, b.y))), 0, height);
    const int y1 = std::clamp(static_cast<int>(std::lround(std::max(a.y, b.y))), y0, height);
    render::Image map;
    map.width = (x1 - x0) / shrink;
    map.height = (y1 - y0) / shrink;
    map.rgba.assign(static_cast<std::size_t>(map.width * map.height) * 4, 255);
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            int sum[3] = {0, 0, 0};  // a box filter over shrink x shrink pixels
            for (int dy = 0; dy < shrink; ++dy)
                for (int dx = 0; dx < shrink; ++dx) {
                    const render::Image::Rgba p = full.at(x0 + x * shrink + dx, y0 + y * shrink + dy);
                    sum[0] += p.r, sum[1] += p.g, sum[2] += p.b;
                }
            const int n = shrink * shrink;
            put(map, x, y, {static_cast<std::uint8_t>(sum[0] / n), static_cast<std::uint8_t>(sum[1] / n), static_cast<std::uint8_t>(sum[2] / n)});
        }
    // What the crosses need: world -> map-picture pixels.
    camera->originX = (camera->originX - static_cast<float>(x0)) / static_cast<float>(shrink);
    camera->originY = (camera->originY - static_cast<float>(y0)) / static_cast<float>(shrink);
    camera->pixelsPerMetre /= static_cast<float>(shrink);
    return map;
}

/// "12", "2.5": a value on the colour scale.
std::string scaleNumber(double v, double top) {
    char b[32];
    std::snprintf(b, sizeof b, top >= 10 ? "%.0f" : "%.1f", v);
    return b;
}

/// The colour scale under the map: a bar from 0 to `top` hit points with five numbered ticks.
void drawScale(render::Image& im, int y, double top, bool clipped, const std::string& caption) {
    const Rgb text{230, 230, 230};
    drawText(im, kMargin, y, caption, text);
    y += render::kLineAdvance * kTextScale + 4;
    const int barWidth = std::min(520, im.width - 2 * kMargin - 40), barHeight = 18, x0 = kMargin + 10;
    for (int x = 0; x < barWidth; ++x) {
        const Rgb c = over(heat(static_cast<double>(x) / (barWidth - 1)), render::palette::kFloor);
        fill(im, x0 + x, y, x0 + x + 1, y + barHeight, c);
    }
    for (int k = 0; k <= 4; ++k) {
        const int x = x0 + k * (barWidth - 1) / 4;
        fill(im, x, y + barHeight, x + 2, y + barHeight + 6, text);
        std::string label = scaleNumber(top * k / 4.0, top);
        if (k == 4 && clipped) label += "+";
        drawText(im, x - textWidth(label) / 2, y + barHeight + 9, label, text);
    }
}

}  // namespace

bool writeDamageMap(const std::string& path, const game::Level& level, const std::vector<const nlohmann::ordered_json*>& runs,
                    const DamageMapOptions& options) {
    // Tiles as the game draws them (at least its smallest tile, which the camera needs to show a whole
    // map), then an integer shrink to fit maxPixels; heat bins at least kMinBinPixels wide after it.
    const int longest = std::max(level.width, level.height);
    const int ppm = std::clamp(options.maxPixels / std::max(1, longest), static_cast<int>(render::Camera::kMinTilePixels), 40);
    const int shrink = std::max(1, (longest * ppm + options.maxPixels - 1) / options.maxPixels);
    const int bin = std::max(1, (kMinBinPixels * shrink + ppm - 1) / ppm);
    const HeatBins bins = binDamage(level, runs, bin);
    const double top = options.scale > 0 ? options.scale : std::max(bins.worst, 1.0);
    std::string error;
    render::Camera camera;
    std::optional<render::Image> map = renderMap(level, bins, top, ppm, shrink, &camera, &error);
    if (!map) {
        std::fprintf(stderr, "deixis sweep: cannot render %s: %s\n", path.c_str(), error.c_str());
        return false;
    }
    int deaths = 0;
    const int crossRadius = std::clamp(static_cast<int>(camera.pixelsPerMetre * 0.35f), 4, 9);
    for (const nlohmann::ordered_json* run : runs)
        if (!(*run)["death"].is_null()) {
            const auto& at = (*run)["death"]["at"];
            const render::Point p = camera.worldToScreen({at[0].get<float>(), at[1].get<float>()});
            drawCross(*map, static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)), crossRadius);
            ++deaths;
        }
    // The picture: title lines, the map, then the scale.
    const int lineHeight = render::kLineAdvance * kTextScale;
    const int width = std::max(map->width + 2 * kMargin, kMinPictureWidth);
    const std::size_t columns = static_cast<std::size_t>((width - 2 * kMargin) / (render::kGlyphAdvance * kTextScale));
    std::vector<std::string> title = render::wrapLines(options.file + "  \"" + level.name + "\"", columns);
    for (std::string& line : render::wrapLines("damage the hero took in " + std::to_string(runs.size()) + " runs; x: where it died (" +
                                               std::to_string(deaths) + " deaths)", columns))
        title.push_back(std::move(line));
    const int titleHeight = kMargin + static_cast<int>(title.size()) * lineHeight;
    const int scaleHeight = 3 * lineHeight + 40;
    render::Image picture;
    picture.width = width;
    picture.height = titleHeight + map->height + kMargin + scaleHeight;
    picture.rgba.assign(static_cast<std::size_t>(picture.width * picture.height) * 4, 255);
    fill(picture, 0, 0, picture.width, picture.height, toRgb(render::palette::kBackground));
    for (std::size_t i = 0; i < title.size(); ++i)
        drawText(picture, kMargin, kMargin / 2 + static_cast<int>(i) * lineHeight, title[i], {255, 255, 255});
    const int mapX = (width - map->width) / 2;
    for (int y = 0; y < map->height; ++y)
        for (int x = 0; x < map->width; ++x) {
            const render::Image::Rgba p = map->at(x, y);
            put(picture, mapX + x, titleHeight + y, {p.r, p.g, p.b});
        }
    const std::string per = bin == 1 ? "cell" : std::to_string(bin) + "x" + std::to_string(bin) + " cells";
    drawScale(picture, titleHeight + map->height + kMargin, top, bins.worst > top,
              "hit points lost per " + per + ", all runs" + (options.scale > 0 ? " (--scale)" : "") +
                  (bins.worst <= 0 ? ": no damage" : ""));
    if (!render::writePng(path, picture, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return false;
    }
    return true;
}

bool writeOutcomePlot(const std::string& path, const std::string& title, const std::vector<const nlohmann::ordered_json*>& runs,
                      double timeLimitSeconds) {
    // One column per outcome, each run a point at its finishing time, spread sideways a little by run.
    const char* const outcomes[] = {"completed", "died", "time_up", "running"};
    const char* const labels[] = {"completed", "died", "time up", "running"};
    int counts[4] = {0, 0, 0, 0};
    double longest = 1;
    std::string data = "$runs << EOD\n";
    for (const nlohmann::ordered_json* run : runs) {
        int column = 0;
        while (column < 3 && (*run)["outcome"] != outcomes[column]) ++column;
        ++counts[column];
        const double spread = ((*run)["run"].get<int>() * 37 % 100) / 100.0 * 0.5 - 0.25;
        const double seconds = (*run)["ticks"].get<double>() / 60.0;
        longest = std::max(longest, seconds);
        char line[64];
        std::snprintf(line, sizeof line, "%.3f %.2f\n", column + spread, seconds);
        data += line;
    }
    data += "EOD\n";
    // Headroom above the highest point and the time limit, so neither sits under the frame.
    const double top = std::max(longest, timeLimitSeconds) * 1.08;
    std::string xtics;
    for (int c = 0; c < 4; ++c)
        xtics += (c ? ", " : "") + game::gnuplotString(std::string(labels[c]) + " (" + std::to_string(counts[c]) + ")") + " " +
                 std::to_string(c);
    char range[96];
    std::snprintf(range, sizeof range, "set xrange [-0.6:3.6]; set yrange [0:%.2f]\n", top);
    std::string script = "set terminal pngcairo size 900,540 font 'sans,11' noenhanced\n"
                         "set output " + game::gnuplotString(path) + "\n" +
                         "set title " + game::gnuplotString(title + ": finishing time by outcome (" + std::to_string(runs.size()) + " runs)") + "\n" +
                         "set ylabel 'seconds of game time'\nset xlabel 'outcome (runs)'\n" + range +
                         "set grid ytics\nset xtics (" + xtics + ")\n";
    if (timeLimitSeconds > 0) {
        char limit[320];
        std::snprintf(limit, sizeof limit,
                      "set arrow from graph 0, first %.2f to graph 1, first %.2f nohead dt 2 lw 1.5 lc rgb '#c03030' front\n"
                      "set label 'time limit %.0f s' at graph 0.99, first %.2f right offset 0,0.7 tc rgb '#c03030' front\n",
                      timeLimitSeconds, timeLimitSeconds, timeLimitSeconds, timeLimitSeconds);
        script += limit;
    }
    script += data + "plot $runs using 1:2 with points pt 7 ps 0.8 lc rgb '#3060c0' notitle\n";
    std::string error;
    if (!game::runGnuplot(script, path, &error)) {
        std::fprintf(stderr, "deixis sweep: %s\n", error.c_str());
        return false;
    }
    return true;
}

}  // namespace deixis::app
