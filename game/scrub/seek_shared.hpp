// What the seek processes share: the request record on the pipes, and the page the caller maps before the
// first fork (progress, per-tick hashes and markers, the latest request ids), which every child inherits.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "replay/replay.hpp"
#include "scrub/seek_server.hpp"
#include "sim/run_files.hpp"

namespace deixis::scrub {

enum class RequestKind : std::uint8_t { Frames = 1, Mind = 2 };

/// One request, written whole to a pipe (smaller than PIPE_BUF, so a write is atomic).
struct Request {
    std::uint32_t id = 0;
    RequestKind kind = RequestKind::Frames;
    std::uint8_t whyNot = 0;
    std::uint32_t tick = 0, count = 0, npc = 0;
    char atom[96] = {};
};

enum class IndexState : std::uint32_t { Running = 0, Done = 1, Desync = 2 };

struct SeekServer::Shared {
    std::atomic<std::uint32_t> indexed{0};  // the linear pass has stored ticks [0, indexed]
    std::atomic<std::uint32_t> state{0};    // IndexState
    std::atomic<std::uint32_t> desyncTick{0};
    std::atomic<std::uint32_t> latestFrames{0};  // runners of older frame requests stop streaming
    std::atomic<std::uint64_t> indexNanos{0};
    std::uint32_t total = 0;

    static std::size_t hashesOffset() { return (sizeof(Shared) + 63) / 64 * 64; }
    static std::size_t bytesFor(std::uint32_t total) { return hashesOffset() + (total + 1) * 9ull; }
    std::uint64_t* hashes() { return reinterpret_cast<std::uint64_t*>(reinterpret_cast<char*>(this) + hashesOffset()); }
    std::uint8_t* markers() { return reinterpret_cast<std::uint8_t*>(hashes() + total + 1); }
};

/// The indexer process's whole life (seek_processes.cpp); never returns.
[[noreturn]] void runIndexer(const game::Replay& replay, const game::Level& level,
                             std::shared_ptr<const game::BrainSet> brains, const SeekOptions& options,
                             SeekServer::Shared* shared, int requestFd, int answerFd);

}  // namespace deixis::scrub
