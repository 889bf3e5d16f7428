// The caller's side of a SeekServer: the shared page, the pipe and socket to the indexer and runners,
// and the messages that come back.
#include "scrub/seek_server.hpp"

#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "seek_shared.hpp"

namespace deixis::scrub {

namespace {

constexpr std::size_t kMaxMessage = 8u << 20;  // receive buffer; sends fail long before (socket buffer)

std::string errnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

}  // namespace

std::unique_ptr<SeekServer> SeekServer::start(const game::Replay& replay, const game::Level& level,
                                              std::shared_ptr<const game::BrainSet> brains, const SeekOptions& options,
                                              std::string* error) {
    std::unique_ptr<SeekServer> s(new SeekServer);
    s->total_ = replay.finalTick;
    s->interval_ = std::max<std::uint32_t>(1, options.interval);
    s->sharedBytes_ = Shared::bytesFor(s->total_);
    void* page = ::mmap(nullptr, s->sharedBytes_, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (page == MAP_FAILED) {
        *error = errnoText("cannot map the seek index");
        return nullptr;
    }
    s->shared_ = new (page) Shared;
    s->shared_->total = s->total_;
    int request[2], answer[2];
    if (::pipe(request) != 0) {
        *error = errnoText("cannot make a pipe");
        return nullptr;
    }
    if (::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, answer) != 0) {
        ::close(request[0]), ::close(request[1]);
        *error = errnoText("cannot make a socket pair");
        return nullptr;
    }
    // Big frames (a large map's tiles go in chunks, but a crowd's entities in one message) need room.
    const int bytes = 4 << 20;
    ::setsockopt(answer[1], SOL_SOCKET, SO_SNDBUF, &bytes, sizeof bytes);
    ::setsockopt(answer[0], SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
    SeekOptions opts = options;
    opts.interval = s->interval_;
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setpgid(0, 0);  // one process group for the whole tree: the destructor ends it by its id
        ::close(request[1]);
        ::close(answer[0]);
        runIndexer(replay, level, std::move(brains), opts, s->shared_, request[0], answer[1]);
    }
    ::close(request[0]);
    ::close(answer[1]);
    if (pid < 0) {
        ::close(request[1]), ::close(answer[0]);
        *error = errnoText("cannot fork the indexer");
        return nullptr;
    }
    ::setpgid(pid, pid);  // also here, so the group exists whichever process runs first
    s->indexerPid_ = pid;
    s->requestFd_ = request[1];
    s->answerFd_ = answer[0];
    s->buffer_.resize(kMaxMessage);
    return s;
}

SeekServer::~SeekServer() {
    if (indexerPid_ > 0) {
        ::kill(-indexerPid_, SIGKILL);  // the indexer, its checkpoints and their runners
        ::waitpid(indexerPid_, nullptr, 0);
    }
    if (requestFd_ >= 0) ::close(requestFd_);
    if (answerFd_ >= 0) ::close(answerFd_);
    if (shared_) ::munmap(shared_, sharedBytes_);
}

std::uint32_t SeekServer::indexedTicks() const { return shared_->indexed.load(std::memory_order_acquire); }

bool SeekServer::indexDone() const { return shared_->state.load() != static_cast<std::uint32_t>(IndexState::Running); }

double SeekServer::indexSeconds() const { return static_cast<double>(shared_->indexNanos.load()) * 1e-9; }

std::optional<std::uint32_t> SeekServer::desyncTick() const {
    if (shared_->state.load() != static_cast<std::uint32_t>(IndexState::Desync)) return std::nullopt;
    return shared_->desyncTick.load();
}

bool SeekServer::waitIndexed() {
    while (!indexDone()) {
        int status = 0;
        if (::waitpid(indexerPid_, &status, WNOHANG) == indexerPid_) {
            indexerPid_ = -1;
            return false;
        }
        ::usleep(2000);
    }
    return true;
}

std::uint8_t SeekServer::markers(std::uint32_t tick) const {
    return tick <= indexedTicks() ? shared_->markers()[tick] : 0;
}

std::optional<std::uint64_t> SeekServer::linearHash(std::uint32_t tick) const {
    if (tick > indexedTicks()) return std::nullopt;
    return shared_->hashes()[tick];
}

bool SeekServer::frameVerified(const Frame& frame) const {
    const std::optional<std::uint64_t> h = linearHash(frame.tick);
    return h && *h == frame.hash;
}

std::uint32_t SeekServer::requestFrames(std::uint32_t tick, std::uint32_t count) {
    Request req;
    req.id = nextRequest_++;
    req.kind = RequestKind::Frames;
    req.tick = std::min(tick, total_);
    req.count = std::max<std::uint32_t>(1, count);
    frameRequest_ = req.id;
    tiles_.reset();
    shared_->latestFrames.store(req.id, std::memory_order_release);  // an older stream stops at its next frame
    if (::write(requestFd_, &req, sizeof req) != static_cast<ssize_t>(sizeof req)) frameRequest_ = 0;
    return req.id;
}

std::uint32_t SeekServer::requestMind(std::uint32_t tick, std::uint32_t npc, const std::string& atom, bool whyNot) {
    Request req;
    req.id = nextRequest_++;
    req.kind = RequestKind::Mind;
    req.tick = std::min(tick, total_);
    req.npc = npc;
    req.whyNot = whyNot;
    std::memcpy(req.atom, atom.data(), std::min(atom.size(), sizeof req.atom - 1));
    mindRequest_ = req.id;
    if (::write(requestFd_, &req, sizeof req) != static_cast<ssize_t>(sizeof req)) mindRequest_ = 0;
    return req.id;
}

void SeekServer::handle(std::span<const std::uint8_t> message, Received& into) {
    MessageHead head;
    if (!decodeHead(message, head)) return;
    const bool forFrames = head.request == frameRequest_, forMind = head.request == mindRequest_;
    if (!forFrames && !forMind) return;  // an answer to a request since replaced
    switch (head.type) {
        case MessageType::Tiles: {
            std::size_t total = 0, first = 0;
            std::vector<render::Instance> chunk;
            if (!decodeTiles(message, total, first, chunk)) return;
            tilesBuilding_.resize(total);
            std::copy(chunk.begin(), chunk.end(), tilesBuilding_.begin() + static_cast<std::ptrdiff_t>(first));
            if (first + chunk.size() == total) tiles_ = std::make_shared<const std::vector<render::Instance>>(tilesBuilding_);
            return;
        }
        case MessageType::Frame: {
            Frame f;
            if (!decodeFrame(message, f)) return;
            f.tiles = tiles_;
            into.frames.push_back(std::move(f));
            return;
        }
        case MessageType::Mind: {
            Mind m;
            if (decodeMind(message, m)) into.minds.push_back(std::move(m));
            return;
        }
        case MessageType::End: into.framesEnded = true; return;
        case MessageType::Error: {
            std::string text;
            if (decodeText(message, text)) into.errors.push_back(text);
            return;
        }
    }
}

bool SeekServer::pump(int timeoutMs, Received& into) {
    if (indexerPid_ <= 0) return false;
    pollfd p{answerFd_, POLLIN, 0};
    int ready = ::poll(&p, 1, timeoutMs);
    while (ready > 0) {
        const ssize_t n = ::recv(answerFd_, buffer_.data(), buffer_.size(), MSG_DONTWAIT);
        if (n <= 0) break;
        handle({buffer_.data(), static_cast<std::size_t>(n)}, into);
        ready = ::poll(&p, 1, 0);
    }
    int status = 0;
    if (::waitpid(indexerPid_, &status, WNOHANG) == indexerPid_) {
        indexerPid_ = -1;
        return false;
    }
    return true;
}

std::optional<Frame> SeekServer::frameAt(std::uint32_t tick, std::string* error) {
    requestFrames(tick, 1);
    for (Received got; pump(100, got);) {
        if (!got.errors.empty()) {
            *error = got.errors.front();
            return std::nullopt;
        }
        for (Frame& f : got.frames)
            if (f.tick == std::min(tick, total_)) return std::move(f);
        got.frames.clear();
    }
    *error = "the seek processes ended";
    return std::nullopt;
}

std::optional<Mind> SeekServer::mindAt(std::uint32_t tick, std::uint32_t npc, std::string* error, const std::string& atom,
                                       bool whyNot) {
    const std::uint32_t id = requestMind(tick, npc, atom, whyNot);
    for (Received got; pump(100, got);) {
        if (!got.errors.empty()) {
            *error = got.errors.front();
            return std::nullopt;
        }
        if (!got.minds.empty() && mindRequest_ == id) return std::move(got.minds.front());
    }
    *error = "the seek processes ended";
    return std::nullopt;
}

}  // namespace deixis::scrub
