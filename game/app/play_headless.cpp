// `deixis play --headless`: the autopilot or a script drives; OSMesa renders only the frames asked for.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "command.hpp"
#include "play_loops.hpp"
#include "signals.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"

namespace deixis::app {

namespace {

constexpr int kWidth = 1280;  // frame size of a headless run
constexpr int kHeight = 720;

/// An OSMesa context and renderer, made on first use (most headless runs draw one frame or none).
class Frames {
public:
    bool write(const PlaySession& session, const std::string& path) {
        if (!renderer_ && !open()) return false;
        if (!session.writeFrame(*ctx_, *renderer_, session.options().overlay, path)) return false;
        ctx_->present();
        return true;
    }
    ~Frames() { renderer_.reset(); }  // before its context

private:
    bool open() {
        std::string error;
        ctx_ = render::createOsmesaContext(kWidth, kHeight, &error);
        if (ctx_) renderer_ = render::Renderer::create(ctx_->gl(), &error);
        if (!renderer_) std::fprintf(stderr, "deixis play: cannot render headless: %s\n", error.c_str());
        return renderer_ != nullptr;
    }
    std::unique_ptr<render::RenderContext> ctx_;
    std::unique_ptr<render::Renderer> renderer_;
};

/// Live editing without a window: one tick every 1/60 s of real time, saves applied between ticks.
void watchLoop(PlaySession& session, std::uint32_t ticks, Frames& frames) {
    using Clock = std::chrono::steady_clock;
    const auto tickLength = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(game::kTickSeconds));
    auto next = Clock::now();
    for (std::uint32_t t = 0; (ticks == 0 || t < ticks) && !stopRequested(); ++t) {
        session.pollEdits();
        if (!session.ended()) session.step({});
        if (takeScreenshotRequest()) {  // SIGUSR1: this frame, named by its tick
            const std::string path = session.shotPath();
            if (frames.write(session, path)) std::printf("screenshot %s at tick %u\n", path.c_str(), session.sim().tickCount());
            std::fflush(stdout);
        }
        next += tickLength;
        std::this_thread::sleep_until(next);
    }
}

}  // namespace

int playHeadless(PlaySession& session, std::uint32_t ticks) {
    Frames frames;
    if (session.watching()) {
        watchLoop(session, ticks, frames);
    } else {
        while (session.sim().tickCount() < ticks && !session.ended()) session.step({});
    }
    const std::string& shot = session.options().screenshotPath;
    const bool shotOk = shot.empty() || frames.write(session, shot);
    const int rc = session.finish();
    session.printSummary(session.source() == InputSource::Script ? "headless, scripted input" : "headless, autopilot");
    if (rc != kExitOk) return rc;
    return shotOk ? kExitOk : kExitUsage;
}

}  // namespace deixis::app
