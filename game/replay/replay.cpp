// Encoding and bounds-checked decoding of the *.replay format described in replay.hpp.
#include "replay/replay.hpp"

#include <algorithm>
#include <cstring>
#include <optional>

namespace deixis::game {

namespace {

constexpr std::size_t kPreambleSize = 16;  // magic, version, flags, payload length
constexpr std::size_t kChecksumSize = 8;
constexpr std::uint8_t kMaxMove = TickInput::kMaxMove;
constexpr std::uint8_t kButtonMask = TickInput::kButtonMask;

std::uint64_t fnv1a(const std::uint8_t* data, std::size_t size) {
    std::uint64_t h = 14695981039346656037ull;
    for (std::size_t i = 0; i < size; ++i) {
        h ^= data[i];
        h *= 1099511628211ull;
    }
    return h;
}

class Writer {
public:
    void u8(std::uint8_t v) { out.push_back(v); }
    void u16(std::uint16_t v) { le(v, 2); }
    void u32(std::uint32_t v) { le(v, 4); }
    void u64(std::uint64_t v) { le(v, 8); }
    void var(std::uint64_t v) {
        while (v >= 0x80) {
            out.push_back(static_cast<std::uint8_t>(v | 0x80));
            v >>= 7;
        }
        out.push_back(static_cast<std::uint8_t>(v));
    }
    void str(const std::string& s) {
        // Longer strings cannot come from a path a user typed; clip rather than write a lie.
        const std::size_t n = s.size() < 0xFFFF ? s.size() : 0xFFFF;
        u16(static_cast<std::uint16_t>(n));
        out.insert(out.end(), s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
    }
    void bytes(const std::vector<std::uint8_t>& b) { out.insert(out.end(), b.begin(), b.end()); }

    std::vector<std::uint8_t> out;

private:
    void le(std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
};

// Reads the payload; the first failure sticks and names the field and the byte offset.
class Reader {
public:
    Reader(std::span<const std::uint8_t> data, std::size_t base) : data_(data), base_(base) {}

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    std::size_t offset() const { return base_ + pos_; }
    bool atEnd() const { return pos_ == data_.size(); }

    std::uint8_t u8(const char* what) { return static_cast<std::uint8_t>(le(1, what)); }
    std::uint16_t u16(const char* what) { return static_cast<std::uint16_t>(le(2, what)); }
    std::uint32_t u32(const char* what) { return static_cast<std::uint32_t>(le(4, what)); }
    std::uint64_t u64(const char* what) { return le(8, what); }
    std::uint64_t var(const char* what) {
        std::uint64_t v = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            const std::uint8_t b = u8(what);
            if (!ok()) return 0;
            v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
            if (!(b & 0x80)) return v;
        }
        fail(what, "variable-length number too long");
        return 0;
    }
    std::string str(const char* what) {
        const std::uint16_t n = u16(what);
        if (!need(n, what)) return {};
        std::string s(reinterpret_cast<const char*>(data_.data() + pos_), n);
        pos_ += n;
        return s;
    }
    std::span<const std::uint8_t> take(std::size_t n, const char* what) {
        if (!need(n, what)) return {};
        auto s = data_.subspan(pos_, n);
        pos_ += n;
        return s;
    }
    /// A count whose elements take at least minBytes each must fit in what is left (no huge allocations).
    bool plausibleCount(std::uint64_t count, std::size_t minBytes, const char* what) {
        if (!ok()) return false;
        if (count > (data_.size() - pos_) / (minBytes ? minBytes : 1)) {
            fail(what, "count " + std::to_string(count) + " exceeds the remaining bytes");
            return false;
        }
        return true;
    }
    void fail(const char* what, const std::string& why) {
        if (error_.empty()) error_ = std::string(what) + ": " + why + " at byte " + std::to_string(offset());
    }

private:
    bool need(std::size_t n, const char* what) {
        if (!ok()) return false;
        if (data_.size() - pos_ < n) {
            fail(what, "ends early");
            return false;
        }
        return true;
    }
    std::uint64_t le(int n, const char* what) {
        if (!need(static_cast<std::size_t>(n), what)) return 0;
        std::uint64_t v = 0;
        for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(data_[pos_ + i]) << (8 * i);
        pos_ += static_cast<std::size_t>(n);
        return v;
    }

    std::span<const std::uint8_t> data_;
    std::size_t base_;
    std::size_t pos_ = 0;
    std::string error_;
};

// Each snapshot stores only what changed since the previous one: items, ice and resting entities
// cost nothing after their first appearance.
void writeSnapshot(Writer& p, const EntitySnapshot* previous, const EntitySnapshot& s) {
    static const std::vector<EntityDigest> none;
    const std::vector<EntityDigest>& before = previous ? previous->entities : none;
    const std::vector<EntityDigest>& now = s.entities;
    std::vector<EntityDigest> changed;
    std::vector<std::uint32_t> removed;
    std::size_t a = 0, b = 0;
    while (a < before.size() || b < now.size()) {
        if (b == now.size() || (a < before.size() && before[a].id < now[b].id)) {
            removed.push_back(before[a++].id);
        } else if (a == before.size() || now[b].id < before[a].id) {
            changed.push_back(now[b++]);
        } else {
            if (before[a].digest != now[b].digest) changed.push_back(now[b]);
            ++a;
            ++b;
        }
    }
    p.u32(s.tick);
    p.var(changed.size());
    std::uint32_t prev = 0;
    for (const EntityDigest& e : changed) {
        p.var(e.id - prev);  // ids are sorted, so deltas are small and positive after the first
        p.u16(e.digest);
        prev = e.id;
    }
    p.var(removed.size());
    prev = 0;
    for (std::uint32_t id : removed) {
        p.var(id - prev);
        prev = id;
    }
}

ReplayParse failure(ReplayError kind, std::string_view fileName, std::string message) {
    ReplayParse r;
    r.kind = kind;
    r.error.file = std::string(fileName);
    r.error.message = std::move(message);
    return r;
}

std::uint64_t readLe(std::span<const std::uint8_t> b, std::size_t at, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b[at + static_cast<std::size_t>(i)]) << (8 * i);
    return v;
}

// Decodes the input stream into runs; false (with reader error) on any invalid record.
// `mayJoin`: a later player's stream, which may open with kAbsentMove records (joined mid-level).
bool decodeInputs(std::span<const std::uint8_t> stream, std::size_t base, std::uint32_t finalTick,
                  std::vector<InputRun>& runs, Reader& outer, bool mayJoin) {
    Reader r(stream, base);
    std::uint64_t total = 0;
    while (!r.atEnd() && r.ok()) {
        const std::uint8_t b = r.u8("input record");
        const std::uint8_t move = b & 0x0F;
        const bool absent = move == kAbsentMove && mayJoin;
        if (absent && (((b >> 4) & kButtonMask) != 0 || !runs.empty())) {
            r.fail("input record", "a player not yet joined holds buttons, or is absent after having joined");
            break;
        }
        if (move > kMaxMove && !absent) {
            r.fail("input record", "move direction " + std::to_string(move) + " out of range 0..8");
            break;
        }
        std::uint64_t count = b >> 6;
        if (count == 0) {
            count = r.var("input run length");
            if (r.ok() && count < 4) r.fail("input run length", "long run shorter than 4");
        }
        if (!r.ok()) break;
        if (count > finalTick - total) {  // compared before adding: a 64-bit run length must not wrap the total
            r.fail("input record", "runs exceed the final tick " + std::to_string(finalTick));
            break;
        }
        total += count;
        runs.push_back({TickInput{move, static_cast<std::uint8_t>((b >> 4) & kButtonMask)},
                        static_cast<std::uint32_t>(count)});
    }
    if (r.ok() && total != finalTick)
        r.fail("input stream", "holds " + std::to_string(total) + " ticks, final tick is " + std::to_string(finalTick));
    if (!r.ok()) {
        outer.fail("input stream", r.error());
        return false;
    }
    return true;
}

}  // namespace

std::uint64_t contentHash(std::span<const std::uint8_t> bytes) { return fnv1a(bytes.data(), bytes.size()); }
std::uint64_t contentHash(std::string_view bytes) {
    return fnv1a(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

const char* outcomeName(ReplayOutcome outcome) {
    switch (outcome) {
        case ReplayOutcome::Running: return "running";
        case ReplayOutcome::Completed: return "completed";
        case ReplayOutcome::Died: return "died";
        case ReplayOutcome::TimeUp: return "time up";
    }
    return "unknown";
}

std::vector<std::uint8_t> encodeInputs(const std::vector<InputRun>& runs) {
    Writer w;
    for (const InputRun& run : runs) {
        if (run.count == 0) continue;
        // A not-yet-joined player's record keeps its marker (quantize would make it "stand still").
        const TickInput q = run.input.move == kAbsentMove ? TickInput{kAbsentMove, 0} : quantize(run.input);
        const auto head = static_cast<std::uint8_t>(q.move | (q.buttons << 4));
        if (run.count <= 3) {
            w.u8(static_cast<std::uint8_t>(head | (run.count << 6)));
        } else {
            w.u8(head);
            w.var(run.count);
        }
    }
    return std::move(w.out);
}

std::size_t encodedSnapshotSize(const EntitySnapshot* previous, const EntitySnapshot& now) {
    Writer w;
    writeSnapshot(w, previous, now);
    return w.out.size();
}

std::vector<std::uint8_t> encodeReplay(const Replay& replay) {
    const ReplayHeader& h = replay.header;
    Writer p;
    p.str(h.buildId);
    p.u16(h.box2dMajor);
    p.u16(h.box2dMinor);
    p.u16(h.box2dRevision);
    p.str(h.levelPath);
    p.u64(h.levelHash);
    p.u16(static_cast<std::uint16_t>(h.brains.size()));
    for (const FileStamp& b : h.brains) {
        p.str(b.path);
        p.u64(b.hash);
    }
    p.u64(h.seed);
    p.u16(h.tickRate);
    p.u16(h.velocityIterations);
    p.u16(h.positionIterations);
    p.u32(h.checkpointInterval);
    p.u32(h.digestInterval);
    p.u64(replay.initialHash);
    p.u32(replay.finalTick);
    p.u8(static_cast<std::uint8_t>(replay.players()));
    for (int player = 0; player < replay.players(); ++player) {
        const std::vector<std::uint8_t> stream = encodeInputs(replay.inputsOf(player));
        p.u32(static_cast<std::uint32_t>(stream.size()));
        p.bytes(stream);
    }
    p.u32(static_cast<std::uint32_t>(replay.checkpoints.size()));
    for (const Checkpoint& c : replay.checkpoints) {
        p.u64(c.hash);
        p.u16(c.groups);
    }
    p.u32(static_cast<std::uint32_t>(replay.snapshots.size()));
    const EntitySnapshot* before = nullptr;
    for (const EntitySnapshot& s : replay.snapshots) {
        writeSnapshot(p, before, s);
        before = &s;
    }
    p.u64(replay.finalHash);
    p.u8(static_cast<std::uint8_t>(replay.outcome));
    p.u64(static_cast<std::uint64_t>(replay.score));

    Writer out;
    out.out.assign(kReplayMagic, kReplayMagic + sizeof kReplayMagic);
    // Versions 2 and 3 share the layout and differ in the hashes they hold: a replay read from an older
    // file keeps its version, so its hashes are verified the way they were made (version 1 is written
    // as 2: the same run, with its player count).
    out.u16(replay.formatVersion >= 3 ? kReplayFormatVersion : std::uint16_t{2});
    out.u16(0);
    out.u32(static_cast<std::uint32_t>(p.out.size()));
    out.bytes(p.out);
    out.u64(fnv1a(out.out.data(), out.out.size()));
    return std::move(out.out);
}

namespace {

/// The preamble and the seal: magic, version, payload length against the file size, checksum. On success
/// *payloadSize is the payload length; otherwise the failure to return.
std::optional<ReplayParse> checkSeal(std::span<const std::uint8_t> bytes, std::string_view fileName,
                                     std::size_t* payloadSize) {
    if (bytes.size() < sizeof kReplayMagic || std::memcmp(bytes.data(), kReplayMagic, sizeof kReplayMagic) != 0)
        return failure(ReplayError::NotAReplay, fileName, "not a Deixis replay (bad magic)");
    if (bytes.size() < kPreambleSize)
        return failure(ReplayError::Truncated, fileName,
                       "truncated replay: " + std::to_string(bytes.size()) + " bytes, shorter than the header");
    const auto version = static_cast<std::uint16_t>(readLe(bytes, 8, 2));
    if (version < kOldestReplayFormatVersion || version > kReplayFormatVersion)
        return failure(ReplayError::Version, fileName,
                       "replay format version " + std::to_string(version) + ", this build reads versions " +
                           std::to_string(kOldestReplayFormatVersion) + " to " + std::to_string(kReplayFormatVersion) +
                           " (re-record it)");
    const std::uint64_t size = readLe(bytes, 12, 4);
    const std::uint64_t expected = kPreambleSize + size + kChecksumSize;
    if (bytes.size() < expected)
        return failure(ReplayError::Truncated, fileName,
                       "truncated replay: " + std::to_string(bytes.size()) + " bytes, the header says " +
                           std::to_string(expected));
    if (bytes.size() > expected)
        return failure(ReplayError::Corrupt, fileName,
                       "corrupt replay: " + std::to_string(bytes.size() - expected) + " trailing bytes after the checksum");
    const std::size_t sealed = kPreambleSize + static_cast<std::size_t>(size);
    if (fnv1a(bytes.data(), sealed) != readLe(bytes, sealed, 8))
        return failure(ReplayError::Corrupt, fileName, "corrupt replay: checksum mismatch (the file was modified or damaged)");
    *payloadSize = static_cast<std::size_t>(size);
    return std::nullopt;
}

void readHeader(Reader& r, ReplayHeader& h) {
    h.buildId = r.str("build id");
    h.box2dMajor = r.u16("Box2D version");
    h.box2dMinor = r.u16("Box2D version");
    h.box2dRevision = r.u16("Box2D version");
    h.levelPath = r.str("level path");
    h.levelHash = r.u64("level hash");
    const std::uint16_t brains = r.u16("brain count");
    if (r.plausibleCount(brains, 10, "brain list"))
        for (std::uint16_t i = 0; i < brains && r.ok(); ++i) {
            FileStamp f;
            f.path = r.str("brain path");
            f.hash = r.u64("brain hash");
            h.brains.push_back(std::move(f));
        }
    h.seed = r.u64("seed");
    h.tickRate = r.u16("tick rate");
    h.velocityIterations = r.u16("velocity iterations");
    h.positionIterations = r.u16("position iterations");
    h.checkpointInterval = r.u32("checkpoint interval");
    h.digestInterval = r.u32("digest interval");
    if (r.ok() && (h.tickRate == 0 || h.checkpointInterval == 0))
        r.fail("header", "tick rate and checkpoint interval must be positive");
    if (r.ok() && h.digestInterval % h.checkpointInterval != 0)
        r.fail("header", "digest interval is not a multiple of the checkpoint interval");
}

void readCheckpoints(Reader& r, Replay& rp) {
    const std::uint32_t checkpoints = r.u32("checkpoint count");
    if (r.ok() && checkpoints != rp.finalTick / rp.header.checkpointInterval)
        r.fail("checkpoint count", std::to_string(checkpoints) + " does not match final tick / interval");
    if (r.plausibleCount(checkpoints, 10, "checkpoints"))
        for (std::uint32_t i = 0; i < checkpoints && r.ok(); ++i) {
            Checkpoint c;
            c.hash = r.u64("checkpoint hash");
            c.groups = r.u16("checkpoint group digest");
            rp.checkpoints.push_back(c);
        }
}

/// `count` (already read) sorted ids coded as deltas; false (reader failed) when they are not strictly
/// increasing 32-bit ids.
bool readIdDeltas(Reader& r, std::uint64_t count, const char* what, std::vector<EntityDigest>* digests,
                  std::vector<std::uint32_t>* ids) {
    std::uint64_t id = 0;
    for (std::uint64_t e = 0; e < count && r.ok(); ++e) {
        const std::uint64_t delta = r.var(what);
        if (r.ok() && e > 0 && delta == 0) r.fail(what, "ids not strictly increasing");
        if (r.ok() && delta > 0xFFFFFFFFu - id) r.fail(what, "out of range");  // before adding: no wrap-around
        id += delta;
        if (digests) digests->push_back({static_cast<std::uint32_t>(id), r.u16("entity digest")});
        if (ids) ids->push_back(static_cast<std::uint32_t>(id));
    }
    return r.ok();
}

/// One digest: changed or new entities, then removed ones, both as sorted id deltas against `before`.
bool readSnapshot(Reader& r, const std::vector<EntityDigest>& before, EntitySnapshot& s) {
    const std::uint64_t n = r.var("digest entity count");
    if (!r.plausibleCount(n, 3, "digest entities")) return false;
    std::vector<EntityDigest> changed;
    if (!readIdDeltas(r, n, "entity id", &changed, nullptr)) return false;
    const std::uint64_t nRemoved = r.var("digest removal count");
    if (!r.plausibleCount(nRemoved, 1, "digest removals")) return false;
    std::vector<std::uint32_t> removed;
    if (!readIdDeltas(r, nRemoved, "removed entity id", nullptr, &removed)) return false;
    std::size_t a = 0, c = 0, x = 0;
    while (a < before.size() || c < changed.size()) {
        if (c == changed.size() || (a < before.size() && before[a].id < changed[c].id)) {
            if (x < removed.size() && removed[x] == before[a].id)
                ++x;
            else
                s.entities.push_back(before[a]);
            ++a;
        } else {
            if (a < before.size() && before[a].id == changed[c].id) ++a;
            s.entities.push_back(changed[c++]);
        }
    }
    if (x != removed.size()) {
        r.fail("digest removals", "names an entity the previous digest does not hold");
        return false;
    }
    return true;
}

void readSnapshots(Reader& r, Replay& rp) {
    const std::uint32_t snapshots = r.u32("digest count");
    if (!r.plausibleCount(snapshots, 5, "digests")) return;
    static const std::vector<EntityDigest> none;
    for (std::uint32_t i = 0; i < snapshots && r.ok(); ++i) {
        EntitySnapshot s;
        s.tick = r.u32("digest tick");
        if (r.ok() && (s.tick > rp.finalTick || (!rp.snapshots.empty() && s.tick <= rp.snapshots.back().tick)))
            r.fail("digest tick", std::to_string(s.tick) + " out of order or past the final tick");
        if (!readSnapshot(r, rp.snapshots.empty() ? none : rp.snapshots.back().entities, s)) return;
        rp.snapshots.push_back(std::move(s));
    }
}

}  // namespace

ReplayParse parseReplay(std::span<const std::uint8_t> bytes, std::string_view fileName) {
    std::size_t payloadSize = 0;
    if (std::optional<ReplayParse> refused = checkSeal(bytes, fileName, &payloadSize)) return std::move(*refused);
    Replay rp;
    Reader r(bytes.subspan(kPreambleSize, payloadSize), kPreambleSize);
    readHeader(r, rp.header);
    rp.initialHash = r.u64("initial hash");
    rp.finalTick = r.u32("final tick");
    const auto version = static_cast<std::uint16_t>(readLe(bytes, 8, 2));
    rp.formatVersion = std::max<std::uint16_t>(version, 2);  // 1 is 2 with one player implied
    const std::uint8_t players = version >= 2 ? r.u8("player count") : 1;
    if (r.ok() && (players < 1 || players > kMaxPlayers))
        r.fail("player count", "declares " + std::to_string(players) + " players, expected 1 to " + std::to_string(kMaxPlayers));
    for (int player = 0; player < players && r.ok(); ++player) {
        const std::uint32_t streamSize = r.u32("input stream length");
        const std::size_t streamBase = r.offset();
        const auto stream = r.take(streamSize, "input stream");
        if (player > 0) rp.moreInputs.emplace_back();
        if (r.ok()) decodeInputs(stream, streamBase, rp.finalTick, player == 0 ? rp.inputs : rp.moreInputs.back(), r, player > 0);
        // Players join in order: a later one never before an earlier one.
        if (r.ok() && player > 1 && rp.joinTick(player) < rp.joinTick(player - 1))
            r.fail("input stream", "player " + std::to_string(player + 1) + " joins before player " + std::to_string(player));
    }
    readCheckpoints(r, rp);
    readSnapshots(r, rp);
    rp.finalHash = r.u64("final hash");
    const std::uint8_t outcome = r.u8("outcome");
    if (r.ok() && outcome > static_cast<std::uint8_t>(ReplayOutcome::TimeUp))
        r.fail("outcome", "unknown value " + std::to_string(outcome));
    rp.outcome = static_cast<ReplayOutcome>(outcome);
    rp.score = static_cast<std::int64_t>(r.u64("score"));
    if (r.ok() && !r.atEnd()) r.fail("payload", "unexpected bytes after the score");
    if (!r.ok()) return failure(ReplayError::Corrupt, fileName, "corrupt replay: " + r.error());

    ReplayParse result;
    result.replay = std::move(rp);
    return result;
}

}  // namespace deixis::game
