// The child processes of a SeekServer: the indexer's linear pass, its paused checkpoints, and the runners
// they fork per request. Everything here runs outside the caller's process.
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <optional>
#include <vector>

#include "audio/sound_cues.hpp"
#include "replay/replay_run.hpp"
#include "seek_shared.hpp"

namespace deixis::scrub {

namespace {

/// What a checkpoint copies: the re-simulation and the sound cues' little state across ticks.
struct Pass {
    game::ReplayRunner run;
    audio::SoundCues sounds;
    std::vector<audio::Cue> cues;  // of the last tick
    Pass(const game::Replay& replay, const game::Level& level, std::shared_ptr<const game::BrainSet> brains,
         game::NpcOptions options)
        : run(replay, level, std::move(brains), options, /*stopAtMismatch=*/true) {}
    void step() {
        run.step();
        cues.clear();
        sounds.map(run.world(), cues);
    }
};

/// Sends one message; a runner whose caller is gone has nothing left to do.
void sendMessage(int fd, const std::vector<std::uint8_t>& bytes) {
    while (::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL) < 0) {
        if (errno == EINTR) continue;
        if (errno == EMSGSIZE) {  // a frame larger than the socket buffer: say so instead of hanging
            std::vector<std::uint8_t> error;
            MessageHead head;
            decodeHead(bytes, head);
            encodeText(MessageType::Error, head.request,
                       "a frame of " + std::to_string(bytes.size()) + " bytes does not fit the socket buffer", error);
            if (::send(fd, error.data(), error.size(), MSG_NOSIGNAL) >= 0) return;
        }
        ::_exit(0);
    }
}

void sendText(int fd, MessageType type, std::uint32_t request, const std::string& text) {
    std::vector<std::uint8_t> bytes;
    encodeText(type, request, text, bytes);
    sendMessage(fd, bytes);
}

/// Simulates to `tick`; false (an Error sent) when the replay desyncs on the way.
bool runTo(Pass& pass, std::uint32_t tick, std::uint32_t request, int fd) {
    const game::ReplayRunner& run = pass.run;
    while (!run.done() && run.report().ticks < tick) pass.step();
    if (run.report().ok) return true;
    sendText(fd, MessageType::Error, request,
             "desync at tick " + std::to_string(run.report().mismatchTick) + ": this build does not reproduce the replay");
    return false;
}

void sendTiles(int fd, std::uint32_t request, const std::vector<render::Instance>& tiles) {
    std::vector<std::uint8_t> bytes;
    std::size_t first = 0;
    do {
        encodeTiles(request, tiles, first, bytes);
        sendMessage(fd, bytes);
        first += kTilesPerChunk;
    } while (first < tiles.size());
}

bool sameTiles(const std::vector<render::Instance>& a, const std::vector<render::Instance>& b) {
    return a.size() == b.size() && (a.empty() || !std::memcmp(a.data(), b.data(), a.size() * sizeof a[0]));
}

/// A runner's work: frames from req.tick on while it is the latest frame request, or one mind.
void answer(Pass& pass, const Request& req, SeekServer::Shared* shared, int fd, const SeekOptions& options) {
    const game::ReplayRunner& run = pass.run;
    if (!runTo(pass, req.tick, req.id, fd)) return;
    std::vector<std::uint8_t> bytes;
    if (req.kind == RequestKind::Mind) {
        const std::string atom(req.atom, strnlen(req.atom, sizeof req.atom));
        encodeMind(req.id, makeMind(run.sim(), req.npc, atom, req.whyNot != 0, options.relativeTo), bytes);
        sendMessage(fd, bytes);
        return;
    }
    std::vector<render::Instance> sentTiles;
    for (std::uint32_t n = 0; n < req.count; ++n) {
        if (n > 0) {
            if (run.done() || shared->latestFrames.load(std::memory_order_acquire) != req.id) break;
            pass.step();
            if (!run.report().ok) {
                sendText(fd, MessageType::Error, req.id, "desync at tick " + std::to_string(run.report().mismatchTick));
                return;
            }
        }
        Frame frame = makeFrame(run.sim());
        if (run.report().ticks > 0) frame.cues = pass.cues;
        if (n == 0 || !sameTiles(frame.scene.tiles, sentTiles)) {
            sentTiles = frame.scene.tiles;
            sendTiles(fd, req.id, sentTiles);
        }
        encodeFrame(req.id, frame, bytes);
        sendMessage(fd, bytes);
    }
    sendText(fd, MessageType::End, req.id, {});
}

/// A paused copy of the indexer at one tick: forks a runner per request, until its pipe closes.
[[noreturn]] void runCheckpoint(Pass& run, int readFd, SeekServer::Shared* shared, int answerFd,
                                const SeekOptions& options) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the indexer gone: nobody can ask any more
    std::signal(SIGCHLD, SIG_IGN);        // runners are reaped by the kernel
    for (;;) {
        Request req;
        const ssize_t n = ::read(readFd, &req, sizeof req);
        if (n < 0 && errno == EINTR) continue;
        if (n != static_cast<ssize_t>(sizeof req)) ::_exit(0);
        const pid_t pid = ::fork();
        if (pid == 0) {
            ::prctl(PR_SET_PDEATHSIG, SIGKILL);
            answer(run, req, shared, answerFd, options);
            ::_exit(0);
        }
        if (pid < 0) sendText(answerFd, MessageType::Error, req.id, std::string("cannot fork a runner: ") + std::strerror(errno));
    }
}

std::uint8_t markersOf(const game::World& world) {
    std::uint8_t bits = 0;
    for (const game::WorldEvent& e : world.events()) {
        const bool walker = e.subjectKind == game::EntityKind::Hero || e.subjectKind == game::EntityKind::Monster;
        if (e.kind == game::EventKind::Died && walker) bits |= kMarkDeath;
        if (e.kind == game::EventKind::Died && e.cause == game::Cause::PickedUp) bits |= kMarkPickup;
        if (e.kind == game::EventKind::DamageDealt && e.subjectKind == game::EntityKind::Hero && e.cause != game::Cause::Drain)
            bits |= kMarkDamage;
    }
    return bits;
}

/// The indexer: the linear pass and the dispatch of requests to checkpoints.
struct Indexer {
    Pass& pass;
    game::ReplayRunner& run;
    SeekServer::Shared* shared;
    int requestFd, answerFd;
    const SeekOptions& options;
    std::vector<int> checkpoints;  // write ends of the checkpoints' pipes, checkpoint i at tick i*K
    std::optional<Request> waitingFrames, waitingMind;  // asked past what is indexed

    void fork() {
        int fds[2];
        if (::pipe(fds) != 0) return;  // no checkpoint here: seeks use the one before
        const pid_t pid = ::fork();
        if (pid == 0) {
            ::close(fds[1]);
            ::close(requestFd);
            for (const int fd : checkpoints) ::close(fd);
            runCheckpoint(pass, fds[0], shared, answerFd, options);
        }
        ::close(fds[0]);
        if (pid < 0) {
            ::close(fds[1]);
            return;
        }
        checkpoints.resize(run.report().ticks / options.interval, -1);
        checkpoints.push_back(fds[1]);
    }
    void dispatch(const Request& req) {
        const std::uint32_t indexed = shared->indexed.load(std::memory_order_acquire);
        if (req.tick > indexed) {
            if (shared->state.load() == static_cast<std::uint32_t>(IndexState::Running)) {
                (req.kind == RequestKind::Frames ? waitingFrames : waitingMind) = req;
                return;
            }
            sendText(answerFd, MessageType::Error, req.id,
                     "tick " + std::to_string(req.tick) + " is past the desync at tick " +
                         std::to_string(shared->desyncTick.load()));
            return;
        }
        std::size_t c = std::min<std::size_t>(req.tick / options.interval, checkpoints.size() - 1);
        while (c > 0 && checkpoints[c] < 0) --c;
        if (::write(checkpoints[c], &req, sizeof req) != static_cast<ssize_t>(sizeof req))
            sendText(answerFd, MessageType::Error, req.id, "the checkpoint process is gone");
    }
    /// Reads the requests there are (waiting up to timeoutMs); false at the caller's end.
    bool serve(int timeoutMs) {
        pollfd p{requestFd, POLLIN, 0};
        while (::poll(&p, 1, timeoutMs) > 0) {
            Request req;
            const ssize_t n = ::read(requestFd, &req, sizeof req);
            if (n != static_cast<ssize_t>(sizeof req)) return false;
            dispatch(req);
            timeoutMs = 0;
        }
        return true;
    }
    void serveWaiting() {
        const std::uint32_t indexed = shared->indexed.load(std::memory_order_acquire);
        for (std::optional<Request>* w : {&waitingFrames, &waitingMind})
            if (*w && ((*w)->tick <= indexed || shared->state.load() != static_cast<std::uint32_t>(IndexState::Running))) {
                const Request req = **w;
                w->reset();
                dispatch(req);
            }
    }
    void store() {
        const std::uint32_t t = run.report().ticks;
        shared->hashes()[t] = run.sim().lastHash();
        shared->markers()[t] = t ? markersOf(run.world()) : 0;
        shared->indexed.store(t, std::memory_order_release);
    }
    /// The linear pass: a checkpoint every K ticks, every tick stored, requests served between ticks.
    void index() {
        const auto start = std::chrono::steady_clock::now();
        store();
        while (true) {
            if (run.report().ticks % options.interval == 0) fork();
            if (!serve(0)) ::_exit(0);
            serveWaiting();
            if (run.done()) break;
            pass.step();
            if (!run.report().ok) {
                shared->desyncTick.store(run.report().mismatchTick);
                shared->state.store(static_cast<std::uint32_t>(IndexState::Desync));
                break;
            }
            store();
        }
        shared->indexNanos.store(static_cast<std::uint64_t>(
            std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count()));
        if (shared->state.load() == static_cast<std::uint32_t>(IndexState::Running))
            shared->state.store(static_cast<std::uint32_t>(IndexState::Done));
        serveWaiting();
        while (serve(-1)) {
        }
        ::_exit(0);
    }
};

}  // namespace

void runIndexer(const game::Replay& replay, const game::Level& level, std::shared_ptr<const game::BrainSet> brains,
                const SeekOptions& options, SeekServer::Shared* shared, int requestFd, int answerFd) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the caller gone: end the whole tree
    game::NpcOptions npc;
    npc.threads = 1;  // a forked copy has no worker threads: run on this one
    Pass pass(replay, level, std::move(brains), npc);
    Indexer indexer{pass, pass.run, shared, requestFd, answerFd, options, {}, {}, {}};
    indexer.index();
    ::_exit(0);  // index() ends the process itself; this only says so to the compiler
}

}  // namespace deixis::scrub
