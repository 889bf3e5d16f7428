// Seeking in a replay by fork-based checkpoints: a child process re-simulates the replay once, leaving a
// paused copy of itself every K ticks; a seek forks the nearest copy into a runner that simulates the
// last few ticks and streams frames (or one monster's mind) back. The caller never simulates.
#pragma once

// Processes (all started by start(), all ended by the destructor through their process group):
//
//   caller (viewer, bench, test)            owns the shared page: progress, per-tick hashes, markers
//     '- indexer: one linear ReplayRunner pass, every tick's hash checked against the replay's
//          |       checkpoints, forwarding each request to the checkpoint at or before its tick
//          '- checkpoint at tick 0, K, 2K, ... : paused, waiting on its pipe
//                '- runner (one per request): simulates to the tick, sends, exits
//
// Box2D 2.4.1 cannot copy a world, but fork copies the whole process bit for bit, so a checkpoint is
// exactly the indexer's state at its tick and a runner computes exactly what the linear pass did. The
// caller still checks every frame: its hash must equal the indexer's hash of that tick, which the
// indexer compared with the replay's recorded checkpoint hashes (frameVerified).
//
// Call start() before opening a window or starting threads: the children must not inherit either.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "replay/replay.hpp"
#include "scrub/scrub_frame.hpp"
#include "sim/run_files.hpp"

namespace deixis::scrub {

struct SeekOptions {
    std::uint32_t interval = 300;  // K: ticks between checkpoints (a seek simulates fewer than K ticks)
    std::string relativeTo;        // brain file names in `why` text are relative to this directory
};

class SeekServer {
public:
    /// Forks the indexer. Null with a one-line *error when the processes cannot be made.
    static std::unique_ptr<SeekServer> start(const game::Replay& replay, const game::Level& level,
                                             std::shared_ptr<const game::BrainSet> brains, const SeekOptions& options,
                                             std::string* error);
    ~SeekServer();
    SeekServer(const SeekServer&) = delete;
    SeekServer& operator=(const SeekServer&) = delete;

    std::uint32_t totalTicks() const { return total_; }
    std::uint32_t interval() const { return interval_; }
    /// Ticks the linear pass has simulated and checked so far; seeks up to here are served at once.
    std::uint32_t indexedTicks() const;
    bool indexDone() const;
    /// Seconds the linear pass took (0 until done).
    double indexSeconds() const;
    /// When the re-simulation disagrees with the recording: the first tick whose hash differs. The
    /// index (and every seek) stops there.
    std::optional<std::uint32_t> desyncTick() const;
    /// Blocks until the linear pass is over (or failed); false when the indexer died.
    bool waitIndexed();
    /// Timeline markers (Marker bits) of a tick up to indexedTicks().
    std::uint8_t markers(std::uint32_t tick) const;
    /// The linear pass's state hash after `tick`, once indexed.
    std::optional<std::uint64_t> linearHash(std::uint32_t tick) const;
    /// True when the frame's hash is the linear pass's at its tick (false also while not yet indexed).
    bool frameVerified(const Frame& frame) const;

    /// Asks for the frames of ticks [tick, tick + count) (clamped to the replay's end); cancels the
    /// stream of an earlier frame request. Returns the request's id.
    std::uint32_t requestFrames(std::uint32_t tick, std::uint32_t count);
    /// Asks for monster `npc`'s mind after `tick`, optionally `why` about `atom` / `whyNot`.
    std::uint32_t requestMind(std::uint32_t tick, std::uint32_t npc, const std::string& atom = {}, bool whyNot = false);
    /// The id of the last frame request (its frames are the ones pump keeps).
    std::uint32_t currentFrameRequest() const { return frameRequest_; }

    /// What pump received.
    struct Received {
        std::vector<Frame> frames;      // of the current frame request, in tick order
        std::vector<Mind> minds;        // of the last mind request
        std::vector<std::string> errors;  // one line each (a runner that could not answer)
        bool framesEnded = false;       // the current frame request's stream is complete
    };
    /// Reads what has arrived, waiting at most timeoutMs for the first message (0: never waits).
    /// False when the indexer is gone (its processes died): nothing more will come.
    bool pump(int timeoutMs, Received& into);

    /// Blocking conveniences (tests, bench, the CLI): the frame at `tick` / the mind; nullopt with *error.
    std::optional<Frame> frameAt(std::uint32_t tick, std::string* error);
    std::optional<Mind> mindAt(std::uint32_t tick, std::uint32_t npc, std::string* error, const std::string& atom = {},
                               bool whyNot = false);

    struct Shared;  // the page shared with the indexer (seek_processes.cpp)

private:
    SeekServer() = default;
    void handle(std::span<const std::uint8_t> message, Received& into);

    Shared* shared_ = nullptr;
    std::size_t sharedBytes_ = 0;
    int indexerPid_ = -1;
    int requestFd_ = -1;   // caller -> indexer
    int answerFd_ = -1;    // runners -> caller (a SOCK_SEQPACKET socket: one message per send)
    std::uint32_t total_ = 0, interval_ = 0;
    std::uint32_t nextRequest_ = 1, frameRequest_ = 0, mindRequest_ = 0;
    std::shared_ptr<const std::vector<render::Instance>> tiles_;  // of the current frame stream
    std::vector<render::Instance> tilesBuilding_;
    std::vector<std::uint8_t> buffer_;
};

}  // namespace deixis::scrub
