// The GL 3.3 core renderer: one instanced-quad shader draws terrain, entities, HUD and text; a line shader
// draws the debug layer. Shapes are signed-distance functions in the fragment shader, so 10,000 monsters
// cost one draw call and one 48-byte instance each.
#include "render/renderer.hpp"
#include "hud_shapes.hpp"
#include "shaders.hpp"

#include "render/font.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace deixis::render {
namespace {

// The GLSL sources are game/render/shaders/*, embedded at build time (render/shaders.hpp).

unsigned compileShader(const GlApi& gl, GLenum type, const char* source, std::string* error) {
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
        for (char& c : log)
            if (c == '\n') c = ' ';
        if (error) *error = std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
        gl.DeleteShader(shader);
        return 0;
    }
    return shader;
}

unsigned linkProgram(const GlApi& gl, const char* vs, const char* fs, std::string* error) {
    const unsigned v = compileShader(gl, GL_VERTEX_SHADER, vs, error);
    if (!v) return 0;
    const unsigned f = compileShader(gl, GL_FRAGMENT_SHADER, fs, error);
    if (!f) {
        gl.DeleteShader(v);
        return 0;
    }
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, v);
    gl.AttachShader(program, f);
    gl.LinkProgram(program);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    GLint ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
        if (error) *error = std::string("shader link: ") + log;
        gl.DeleteProgram(program);
        return 0;
    }
    return program;
}

// Shader groups (the GROUP define of shaders::kQuadFrag).
constexpr int kGroupTerrain = 0, kGroupWalkers = 1, kGroupItems = 2, kGroupBlocks = 3, kGroupBolts = 4,
              kGroupOverlay = 5;

int shaderGroup(float shape) {
    switch (static_cast<Shape>(static_cast<int>(shape))) {
        case Shape::Floor:
        case Shape::Wall:
        case Shape::Door:
        case Shape::Exit: return kGroupTerrain;
        case Shape::Hero:
        case Shape::Grunt:
        case Shape::Ghost:
        case Shape::Thief:
        case Shape::SnoBee: return kGroupWalkers;
        case Shape::Treasure:
        case Shape::Food:
        case Shape::Key:
        case Shape::Potion:
        case Shape::Egg: return kGroupItems;
        case Shape::Generator:
        case Shape::IceBlock: return kGroupBlocks;
        case Shape::Bolt: return kGroupBolts;
        case Shape::Panel:
        case Shape::Glyph: return kGroupOverlay;
    }
    return kGroupOverlay;
}

const void* byteOffset(std::size_t bytes) { return reinterpret_cast<const void*>(bytes); }

// uScale/uOffset mapping world metres through `camera` to clip space.
void worldTransform(const Camera& cam, float scale[2], float offset[2]) {
    const float w = static_cast<float>(cam.viewportWidth), h = static_cast<float>(cam.viewportHeight);
    scale[0] = 2.0f * cam.pixelsPerMetre / w;
    scale[1] = 2.0f * cam.pixelsPerMetre / h;
    offset[0] = (cam.originX - cam.viewLeft * cam.pixelsPerMetre) * 2.0f / w - 1.0f;
    offset[1] = 1.0f - (cam.originY + cam.viewTop * cam.pixelsPerMetre) * 2.0f / h;
}

/// Text colour of a tone: green, amber, red.
Colour toneColour(Tone tone) {
    switch (tone) {
        case Tone::Good: return {0.6f, 1.0f, 0.6f, 1};
        case Tone::Warning: return {1.0f, 0.72f, 0.2f, 1};
        case Tone::Error: return {1.0f, 0.45f, 0.4f, 1};
    }
    return {1, 1, 1, 1};
}

}  // namespace

Instance panel(float x, float y, float w, float h, Colour colour) {
    Instance inst;
    inst.x = x + w * 0.5f;
    inst.y = y + h * 0.5f;
    inst.halfW = w * 0.5f;
    inst.halfH = h * 0.5f;
    inst.colour = colour;
    inst.shape = static_cast<float>(Shape::Panel);
    return inst;
}

float textWidth(std::string_view text, int scale) {
    return text.empty() ? 0.0f : static_cast<float>((static_cast<int>(text.size()) * kGlyphAdvance - 1) * scale);
}

std::unique_ptr<Renderer> Renderer::create(const GlApi& gl, std::string* error) {
    std::unique_ptr<Renderer> r(new Renderer(gl));
    if (!r->init(error)) return nullptr;
    return r;
}

bool Renderer::init(std::string* error) {
    const GlApi& gl = gl_;
    for (int g = 0; g < kGroupCount; ++g) {
        const std::string fs = "#version 330 core\n#define GROUP " + std::to_string(g) + "\n" + shaders::kQuadFrag;
        QuadProgram& q = quad_[g];
        q.program = linkProgram(gl, shaders::kQuadVert, fs.c_str(), error);
        if (!q.program) return false;
        q.uScale = gl.GetUniformLocation(q.program, "uScale");
        q.uOffset = gl.GetUniformLocation(q.program, "uOffset");
        q.uTime = gl.GetUniformLocation(q.program, "uTime");
        q.uFont = gl.GetUniformLocation(q.program, "uFont");
    }
    lineProgram_ = linkProgram(gl, shaders::kLineVert, shaders::kLineFrag, error);
    if (!lineProgram_) return false;
    uLineScale_ = gl.GetUniformLocation(lineProgram_, "uScale");
    uLineOffset_ = gl.GetUniformLocation(lineProgram_, "uOffset");

    // The quad VAO: a 4-corner strip per instance; instance attributes point into instanceBuffer_
    // and are re-pointed per batch (tiles, entities, overlay share one buffer per frame).
    gl.GenVertexArrays(1, &quadVao_);
    gl.BindVertexArray(quadVao_);
    const float corners[8] = {-1, -1, 1, -1, -1, 1, 1, 1};
    gl.GenBuffers(1, &cornerBuffer_);
    gl.BindBuffer(GL_ARRAY_BUFFER, cornerBuffer_);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), byteOffset(0));
    gl.GenBuffers(1, &instanceBuffer_);
    gl.BindBuffer(GL_ARRAY_BUFFER, instanceBuffer_);
    for (unsigned a = 1; a <= 3; ++a) {
        gl.EnableVertexAttribArray(a);
        gl.VertexAttribDivisor(a, 1);
    }

    gl.GenVertexArrays(1, &lineVao_);
    gl.BindVertexArray(lineVao_);
    gl.GenBuffers(1, &lineBuffer_);
    gl.BindBuffer(GL_ARRAY_BUFFER, lineBuffer_);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(LineVertex), byteOffset(0));
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex), byteOffset(offsetof(LineVertex, colour)));
    gl.BindVertexArray(0);

    const std::vector<std::uint8_t> atlas = fontAtlas();
    gl.GenTextures(1, &fontTexture_);
    gl.BindTexture(GL_TEXTURE_2D, fontTexture_);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, kGlyphCount * kGlyphWidth, kGlyphHeight, 0, GL_RED, GL_UNSIGNED_BYTE,
                  atlas.data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    const GLenum err = gl.GetError();
    if (err != GL_NO_ERROR) {
        if (error) *error = std::string("renderer setup failed: ") + glErrorName(err);
        return false;
    }
    return true;
}

Renderer::~Renderer() {
    const GlApi& gl = gl_;
    if (fontTexture_) gl.DeleteTextures(1, &fontTexture_);
    if (lineBuffer_) gl.DeleteBuffers(1, &lineBuffer_);
    if (instanceBuffer_) gl.DeleteBuffers(1, &instanceBuffer_);
    if (cornerBuffer_) gl.DeleteBuffers(1, &cornerBuffer_);
    if (lineVao_) gl.DeleteVertexArrays(1, &lineVao_);
    if (quadVao_) gl.DeleteVertexArrays(1, &quadVao_);
    if (lineProgram_) gl.DeleteProgram(lineProgram_);
    for (const QuadProgram& q : quad_)
        if (q.program) gl.DeleteProgram(q.program);
}

void Renderer::addLine(Point a, Point b, Colour colour) {
    lines_.push_back({a.x, a.y, colour});
    lines_.push_back({b.x, b.y, colour});
}

void Renderer::addLabel(Point pos, std::string_view text, Colour colour) {
    labels_.push_back({pos, std::string(text), colour});
}

void Renderer::addRect(Point min, Point max, Colour colour) { rects_.push_back({min, max, colour}); }

void Renderer::addScreenPanel(float x, float y, float w, float h, Colour colour) {
    screen_.push_back(panel(x, y, w, h, colour));
}

void Renderer::addScreenText(float x, float y, int scale, std::string_view text, Colour colour) {
    pushText(screen_, x, y, scale, text, colour);
}

void Renderer::addCallout(Point centre, float bodyRadius, std::string_view text, Colour colour) {
    callouts_.push_back({centre, bodyRadius, std::string(text), colour});
}

void Renderer::pushText(std::vector<Instance>& out, float x, float y, int scale, std::string_view text,
                        Colour colour) const {
    const float s = static_cast<float>(scale);
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == ' ') continue;
        Instance g;
        g.x = x + (static_cast<float>(i) * kGlyphAdvance + kGlyphWidth * 0.5f) * s;
        g.y = y + kGlyphHeight * 0.5f * s;
        g.halfW = kGlyphWidth * 0.5f * s;
        g.halfH = kGlyphHeight * 0.5f * s;
        g.colour = colour;
        g.shape = static_cast<float>(Shape::Glyph);
        const int code = static_cast<unsigned char>(c);
        g.param = static_cast<float>((code >= kFirstGlyph && code <= kLastGlyph ? code : '?') - kFirstGlyph);
        out.push_back(g);
    }
}

void Renderer::buildHud(const Scene& scene, const FrameInfo& frame, int width, int height) {
    const int s = hudFontScale(height);
    hudLabels();  // first, so the HUD stays readable above them
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    if (frame.showHud) {
        hudBar(scene.hud, frame, w, s);
        hudStatus(scene.hud, w, h, s);
        hudProblems(scene.hud, w, h, s);
    }
    overlay_.insert(overlay_.end(), screen_.begin(), screen_.end());  // the caller's UI above the HUD
    screen_.clear();
    hudMenu(scene.hud.menu, w, h, s);  // last: a menu is over everything
}

void Renderer::hudLabels() {
    // World rectangles first (under the labels), as pixel panels through this frame's camera.
    for (const Rect& r : rects_) {
        const Point a = camera_.worldToScreen({r.min.x, r.max.y}), b = camera_.worldToScreen({r.max.x, r.min.y});
        overlay_.push_back(panel(a.x, a.y, b.x - a.x, b.y - a.y, r.colour));
    }
    // Labels at the HUD's scale when tiles are large enough to leave room for them.
    const int ls = camera_.pixelsPerMetre >= 32.0f ? hudFontScale(camera_.viewportHeight) : std::max(1, hudFontScale(camera_.viewportHeight) - 1);
    const float lfs = static_cast<float>(ls);
    std::vector<LabelBox> fixed;
    for (const Label& label : labels_) {
        const Point at = camera_.worldToScreen(label.pos);
        const float tw = textWidth(label.text, ls);
        const float x = std::floor(at.x - tw * 0.5f), y = std::floor(at.y - (kGlyphHeight + 2) * lfs);
        overlay_.push_back(panel(x - lfs, y - lfs, tw + 2 * lfs, (kGlyphHeight + 2) * lfs, Colour{0, 0, 0, 0.6f}));
        pushText(overlay_, x, y, ls, label.text, label.colour);
        fixed.push_back({x - lfs, y - lfs, x + tw + lfs, y + (kGlyphHeight + 1) * lfs});
    }
    hudCallouts(ls, std::move(fixed));
}

void Renderer::hudCallouts(int ls, std::vector<LabelBox> taken) {
    // Laid out together, so a crowd's labels never overlap: the ones added first get the room.
    calloutBoxes_.clear();
    if (callouts_.empty()) return;
    const float lfs = static_cast<float>(ls);
    std::vector<CalloutRequest> requests;
    requests.reserve(callouts_.size());
    for (const Callout& c : callouts_)
        requests.push_back({camera_.worldToScreen(c.centre), c.bodyRadius * camera_.pixelsPerMetre, textWidth(c.text, ls) + 2 * lfs,
                            (kGlyphHeight + 2) * lfs});
    const LabelBox area{0, static_cast<float>(hudHeight(camera_.viewportHeight)), static_cast<float>(camera_.viewportWidth),
                        static_cast<float>(camera_.viewportHeight)};
    const std::vector<CalloutPlacement> placed = layoutCallouts(requests, taken, area);
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const CalloutPlacement& p = placed[i];
        if (!p.placed) {
            ++stats_.calloutsDropped;
            continue;
        }
        const Callout& c = callouts_[i];
        overlay_.push_back(panel(p.box.x0, p.box.y0, p.box.x1 - p.box.x0, p.box.y1 - p.box.y0, Colour{0, 0, 0, 0.6f}));
        pushText(overlay_, p.box.x0 + lfs, p.box.y0 + lfs, ls, c.text, c.colour);
        calloutBoxes_.push_back(p.box);
        ++stats_.calloutsPlaced;
        if (!p.moved) continue;
        // A leader line from the body's edge to the nearest point of its label, drawn with the debug lines.
        const Point from = requests[i].centre;
        const Point to{std::clamp(from.x, p.box.x0, p.box.x1), std::clamp(from.y, p.box.y0, p.box.y1)};
        const Colour dim{c.colour.r, c.colour.g, c.colour.b, 0.55f};
        lines_.push_back({camera_.screenToWorld(from).x, camera_.screenToWorld(from).y, dim});
        lines_.push_back({camera_.screenToWorld(to).x, camera_.screenToWorld(to).y, dim});
        ++stats_.leaderLines;
    }
}

void Renderer::hudBar(const Hud& hud, const FrameInfo& frame, float w, int s) {
    const float fs = static_cast<float>(s);
    const float barH = static_cast<float>(hudHeight(camera_.viewportHeight));
    const float textY = std::floor((barH - kGlyphHeight * fs) * 0.5f);
    char buf[96];
    overlay_.push_back(panel(0, 0, w, barH, palette::kHudPanel));
    float x = 4.0f * fs;
    if (!hud.players.empty()) {
        x = hudPlayers(hud, textY, s);
    } else {
        std::snprintf(buf, sizeof buf, "SCORE %d", hud.score);
        pushText(overlay_, x, textY, s, buf, palette::kHudText);
        x += textWidth(buf, s) + 12.0f * fs;

        pushText(overlay_, x, textY, s, "HEALTH", palette::kHudText);
        x += textWidth("HEALTH", s) + 4.0f * fs;
        const float barW = 60.0f * fs;
        const float frac = std::clamp(static_cast<float>(hud.health) / static_cast<float>(std::max(1, hud.maxHealth)), 0.0f, 1.0f);
        overlay_.push_back(panel(x, textY, barW, kGlyphHeight * fs, Colour{0.25f, 0.25f, 0.28f, 1}));
        overlay_.push_back(panel(x, textY, std::round(barW * frac), kGlyphHeight * fs,
                                 frac < 0.25f ? palette::kHudHealthLow : palette::kHudHealth));
        x += barW + 3.0f * fs;
        std::snprintf(buf, sizeof buf, "%d", hud.health);
        pushText(overlay_, x, textY, s, buf, palette::kHudText);
        x += textWidth(buf, s) + 12.0f * fs;

        std::snprintf(buf, sizeof buf, "KEYS %d", hud.keys);
        pushText(overlay_, x, textY, s, buf, palette::kKey);
        x += textWidth(buf, s) + 12.0f * fs;
        if (hud.poweredTicks > 0) {
            std::snprintf(buf, sizeof buf, "POWER %.1fs", static_cast<double>(hud.poweredTicks) / 60.0);
            pushText(overlay_, x, textY, s, buf, Colour{1.0f, 0.85f, 0.25f, 1});
        }
    }

    // Right-aligned: level name, tick, frame rate; the name gives way when the players' part (four
    // heroes in a narrow window) would run into it.
    for (const bool named : {true, false}) {
        const char* name = named ? hud.levelName.c_str() : "";
        const char* gap = named ? "  " : "";
        if (frame.framesPerSecond > 0)
            std::snprintf(buf, sizeof buf, "%s%sTICK %u  %.0f FPS", name, gap, hud.tick, static_cast<double>(frame.framesPerSecond));
        else
            std::snprintf(buf, sizeof buf, "%s%sTICK %u", name, gap, hud.tick);
        if (!named || w - textWidth(buf, s) - 4.0f * fs >= x) break;
    }
    pushText(overlay_, w - textWidth(buf, s) - 4.0f * fs, textY, s, buf, Colour{0.7f, 0.7f, 0.78f, 1});
    if (!hud.notice.empty()) {
        const float ny = barH + 2.0f * fs;
        overlay_.push_back(panel(0, ny, textWidth(hud.notice, s) + 8.0f * fs, (kGlyphHeight + 4) * fs, Colour{0, 0, 0, 0.6f}));
        pushText(overlay_, 4.0f * fs, ny + 2.0f * fs, s, hud.notice, toneColour(hud.noticeTone));
    }
}

float Renderer::hudPlayers(const Hud& hud, float textY, int s) {
    // Co-op: per player, in its hero's colour, "P1 120" then a short health bar and its keys.
    const float fs = static_cast<float>(s);
    char buf[48];
    float x = 4.0f * fs;
    for (std::size_t p = 0; p < hud.players.size(); ++p) {
        const HudPlayer& pl = hud.players[p];
        std::snprintf(buf, sizeof buf, "P%zu %d", p + 1, pl.score);
        const Colour c = pl.alive ? pl.colour : Colour{0.5f, 0.5f, 0.55f, 1};
        pushText(overlay_, x, textY, s, buf, c);
        x += textWidth(buf, s) + 4.0f * fs;
        const float barW = 30.0f * fs;
        const float frac = std::clamp(static_cast<float>(pl.health) / static_cast<float>(std::max(1, hud.maxHealth)), 0.0f, 1.0f);
        overlay_.push_back(panel(x, textY, barW, kGlyphHeight * fs, Colour{0.25f, 0.25f, 0.28f, 1}));
        overlay_.push_back(panel(x, textY, std::round(barW * frac), kGlyphHeight * fs,
                                 pl.poweredTicks > 0 ? Colour{1.0f, 0.85f, 0.25f, 1}
                                 : frac < 0.25f      ? palette::kHudHealthLow
                                                     : palette::kHudHealth));
        x += barW + 3.0f * fs;
        if (pl.alive) std::snprintf(buf, sizeof buf, "%d K%d", pl.health, pl.keys);
        else std::snprintf(buf, sizeof buf, "DEAD");
        pushText(overlay_, x, textY, s, buf, pl.alive ? palette::kHudText : c);
        x += textWidth(buf, s) + 12.0f * fs;
    }
    return x;
}

void Renderer::hudStatus(const Hud& hud, float w, float h, int s) {
    if (hud.status.empty()) return;
    const float fs = static_cast<float>(s);
    const int big = s * 3;
    const float tw = textWidth(hud.status, big);
    const float bx = std::floor((w - tw) * 0.5f);
    const float by = std::floor((h - kGlyphHeight * big) * 0.5f);
    overlay_.push_back(panel(bx - 8.0f * fs, by - 8.0f * fs, tw + 16.0f * fs, kGlyphHeight * big + 16.0f * fs,
                             Colour{0, 0, 0, 0.75f}));
    pushText(overlay_, bx, by, big, hud.status, Colour{1.0f, 0.9f, 0.4f, 1});
}

void Renderer::hudProblems(const Hud& hud, float w, float h, int s) {
    // The live-editing panel along the bottom: red with an error among the problems, amber with warnings
    // only; each problem wrapped to the window's width, in its tone. At most 40% of the window high.
    if (hud.problems.empty()) return;
    const float fs = static_cast<float>(s);
    const float lineH = (kGlyphHeight + 3) * fs;
    const std::size_t columns = static_cast<std::size_t>(std::max(8.0f, (w - 8.0f * fs) / (kGlyphAdvance * fs)));
    const bool errors = std::any_of(hud.problems.begin(), hud.problems.end(), [](const HudProblem& p) { return p.tone == Tone::Error; });
    std::vector<std::pair<std::string, Tone>> lines;
    for (const HudProblem& p : hud.problems)
        for (std::string& l : wrapLines(p.text, columns)) lines.emplace_back(std::move(l), p.tone);
    const std::size_t room = static_cast<std::size_t>(std::max(2.0f, std::floor(h * 0.4f / lineH) - 1));
    if (lines.size() > room) {
        const std::size_t cut = lines.size() - (room - 1);
        lines.resize(room - 1);
        lines.emplace_back("... " + std::to_string(cut) + " more line" + (cut == 1 ? "" : "s") + " (all of them are on the terminal)",
                           Tone::Good);
    }
    const float top = h - lineH * static_cast<float>(lines.size() + 1) - 6.0f * fs;
    overlay_.push_back(panel(0, top, w, h - top, errors ? Colour{0.45f, 0.05f, 0.05f, 0.92f} : Colour{0.36f, 0.22f, 0.02f, 0.92f}));
    float y = top + 3.0f * fs;
    const std::string title = !hud.problemsTitle.empty() ? hud.problemsTitle
                              : errors                   ? "LIVE EDIT: KEEPING THE LAST GOOD VERSION"
                                                         : "LIVE EDIT: RUNNING, WITH WARNINGS";
    pushText(overlay_, 4.0f * fs, y, s, title, Colour{1.0f, 0.85f, 0.4f, 1});
    for (const auto& [line, tone] : lines) {
        y += lineH;
        pushText(overlay_, 4.0f * fs, y, s, line, tone == Tone::Warning ? toneColour(Tone::Warning) : Colour{1, 1, 1, 1});
    }
}

std::vector<std::string> wrapLines(std::string_view text, std::size_t columns) {
    std::vector<std::string> out;
    columns = std::max<std::size_t>(columns, 8);
    std::string_view rest = text;
    while (!rest.empty()) {
        const std::size_t width = out.empty() ? columns : columns - 2;
        std::size_t take = rest.size();
        if (take > width) {
            const std::size_t space = rest.rfind(' ', width);
            take = space != std::string_view::npos && space > width / 3 ? space : width;
        }
        out.push_back((out.empty() ? "" : "  ") + std::string(rest.substr(0, take)));
        rest.remove_prefix(take);
        while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
    }
    if (out.empty()) out.emplace_back();
    return out;
}

void Renderer::draw(const game::World& world, int width, int height, const FrameInfo& frame) {
    buildScene(world, scene_);
    draw(scene_, width, height, frame);
}

void Renderer::draw(const Scene& scene, int width, int height, const FrameInfo& frame) {
    stats_ = {};
    camera_ = cameraFor(scene, width, height);
    overlay_.clear();
    stats_.lineVertices = lines_.size();  // before the callouts' leader lines join them
    buildHud(scene, frame, camera_.viewportWidth, camera_.viewportHeight);
    clearFrame();
    Batch batches[kBatchCount];
    groupBatches(scene, batches);
    uploadBatches(batches);

    const GlApi& gl = gl_;
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, fontTexture_);
    const float seconds = frame.animationSeconds >= 0 ? frame.animationSeconds
                                                      : static_cast<float>(scene.hud.tick) / 60.0f;
    float scale[2], offset[2];
    worldTransform(camera_, scale, offset);
    for (int b = 0; b < kBatchCount - 1; ++b) {  // the world, in world coordinates
        drawBatch(batches[b], scale, offset, seconds);
        if (b > 0 && batches[b].count) ++stats_.entityDrawCalls;
    }
    drawLines(scale, offset);
    // The overlay last, in pixels, y down.
    const float pixelScale[2] = {2.0f / static_cast<float>(camera_.viewportWidth),
                                 -2.0f / static_cast<float>(camera_.viewportHeight)};
    const float pixelOffset[2] = {-1.0f, 1.0f};
    drawBatch(batches[kBatchCount - 1], pixelScale, pixelOffset, seconds);

    gl.BindVertexArray(0);
    stats_.tileInstances = scene.tiles.size();
    stats_.entityInstances = scene.entities.size();
    stats_.overlayInstances = overlay_.size();
    stats_.glError = gl.GetError();
    lines_.clear();
    labels_.clear();
    callouts_.clear();
    rects_.clear();
}

void Renderer::clearFrame() {
    const GlApi& gl = gl_;
    gl.Viewport(0, 0, camera_.viewportWidth, camera_.viewportHeight);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ClearColor(palette::kBackground.r, palette::kBackground.g, palette::kBackground.b, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // shaders output premultiplied alpha
}

void Renderer::groupBatches(const Scene& scene, Batch (&batches)[kBatchCount]) {
    // Entities regrouped by shader group, in draw order items < blocks < walkers < bolts, keeping the
    // scene's order inside a group (deterministic pictures). 10,000 monsters are one walker batch.
    constexpr int kEntityGroups[4] = {kGroupItems, kGroupBlocks, kGroupWalkers, kGroupBolts};
    sortedEntities_.clear();
    sortedEntities_.reserve(scene.entities.size());
    std::size_t groupCount[4] = {};
    for (int i = 0; i < 4; ++i) {
        const std::size_t before = sortedEntities_.size();
        for (const Instance& inst : scene.entities)
            if (shaderGroup(inst.shape) == kEntityGroups[i]) sortedEntities_.push_back(inst);
        groupCount[i] = sortedEntities_.size() - before;
    }
    batches[0] = {scene.tiles.data(), scene.tiles.size(), kGroupTerrain, 0};
    std::size_t first = 0;
    for (int i = 0; i < 4; ++i) {
        batches[1 + i] = {sortedEntities_.data() + first, groupCount[i], kEntityGroups[i], 0};
        first += groupCount[i];
    }
    batches[5] = {overlay_.data(), overlay_.size(), kGroupOverlay, 0};
}

void Renderer::uploadBatches(Batch (&batches)[kBatchCount]) {
    // One upload of every instance of the frame (orphaning the buffer), then one draw per batch.
    const GlApi& gl = gl_;
    std::size_t total = 0;
    for (const Batch& batch : batches) total += batch.count;
    gl.BindVertexArray(quadVao_);
    gl.BindBuffer(GL_ARRAY_BUFFER, instanceBuffer_);
    if (total > instanceCapacity_) instanceCapacity_ = std::max<std::size_t>(total, instanceCapacity_ * 2);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instanceCapacity_ * sizeof(Instance)), nullptr, GL_STREAM_DRAW);
    std::size_t at = 0;
    for (Batch& batch : batches) {
        batch.start = at;
        if (batch.count)
            gl.BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(at * sizeof(Instance)),
                             static_cast<GLsizeiptr>(batch.count * sizeof(Instance)), batch.data);
        at += batch.count;
    }
}

void Renderer::drawBatch(const Batch& batch, const float* scale, const float* offset, float seconds) {
    // Each batch is drawn by its shader group's program, in world or pixel coordinates.
    const std::size_t n = batch.count;
    if (n == 0) return;
    const GlApi& gl = gl_;
    const QuadProgram& q = quad_[batch.group];
    gl.UseProgram(q.program);
    gl.Uniform1i(q.uFont, 0);
    gl.Uniform1f(q.uTime, seconds);
    gl.Uniform2f(q.uScale, scale[0], scale[1]);
    gl.Uniform2f(q.uOffset, offset[0], offset[1]);
    const std::size_t base = batch.start * sizeof(Instance);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), byteOffset(base + offsetof(Instance, x)));
    gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), byteOffset(base + offsetof(Instance, colour)));
    gl.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), byteOffset(base + offsetof(Instance, shape)));
    gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(n));
    ++stats_.drawCalls;
}

void Renderer::drawLines(const float* scale, const float* offset) {
    if (lines_.empty()) return;
    const GlApi& gl = gl_;
    gl.UseProgram(lineProgram_);
    gl.Uniform2f(uLineScale_, scale[0], scale[1]);
    gl.Uniform2f(uLineOffset_, offset[0], offset[1]);
    gl.BindVertexArray(lineVao_);
    gl.BindBuffer(GL_ARRAY_BUFFER, lineBuffer_);
    if (lines_.size() > lineCapacity_) lineCapacity_ = std::max(lines_.size(), lineCapacity_ * 2);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lineCapacity_ * sizeof(LineVertex)), nullptr, GL_STREAM_DRAW);
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(lines_.size() * sizeof(LineVertex)), lines_.data());
    gl.DrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines_.size()));
    ++stats_.drawCalls;
    gl.BindVertexArray(quadVao_);
    gl.BindBuffer(GL_ARRAY_BUFFER, instanceBuffer_);
}

}  // namespace deixis::render
