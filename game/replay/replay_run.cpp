// Recording a live World into a Replay, and re-simulating a Replay with hash and entity checks.
#include "replay/replay_run.hpp"

#include <box2d/box2d.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <system_error>

#include "core/hex.hpp"
#include "files/named_path.hpp"

namespace deixis::game {

namespace {

std::uint64_t mix(std::uint64_t h) {
    // A finalizer so the few low bits we keep depend on every input bit (FNV alone is weak there).
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 33;
    return h;
}

ReplayOutcome toReplayOutcome(Outcome o) {
    switch (o) {
        case Outcome::Running: return ReplayOutcome::Running;
        case Outcome::Completed: return ReplayOutcome::Completed;
        case Outcome::Died: return ReplayOutcome::Died;
        case Outcome::TimeUp: return ReplayOutcome::TimeUp;
    }
    return ReplayOutcome::Running;
}

}  // namespace

std::uint16_t entityDigest(const EntityView& v) {
    Hasher where;
    where.f32(v.position.x);
    where.f32(v.position.y);
    where.f32(v.angle);
    Hasher motion;
    motion.f32(v.velocity.x);
    motion.f32(v.velocity.y);
    Hasher rest;
    rest.u32(v.id.generation);
    rest.u32(static_cast<std::uint32_t>(v.kind));
    rest.u32(static_cast<std::uint32_t>(v.monsterKind));
    rest.f32(v.radius);
    rest.f32(v.facing.x);
    rest.f32(v.facing.y);
    rest.i32(v.health);
    rest.u32(v.flags);
    rest.i32(v.timer);
    return static_cast<std::uint16_t>((mix(where.value()) & 0x3F) | ((mix(motion.value()) & 0x1F) << 6) |
                                      ((mix(rest.value()) & 0x1F) << 11));
}

std::vector<EntityDigest> entityDigests(const World& world) {
    std::vector<EntityDigest> out;
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
        if (world.aliveAt(i)) out.push_back({i, entityDigest(world.entity(i))});
    return out;
}

std::uint16_t groupDigest(const Simulation& sim) {
    const World& world = sim.world();
    Hasher hero, monsters, rest;
    for (const EntityState& e : world.entityStates()) {
        Hasher& h = e.view.kind == EntityKind::Hero ? hero : e.view.kind == EntityKind::Monster ? monsters : rest;
        h.u32(e.view.id.index);
        h.u64(e.hash);
    }
    for (int player = 0; player < world.players(); ++player) {
        const HeroView v = world.hero(player);
        hero.i32(v.score);
        hero.i32(v.keys);
        hero.i32(v.poweredTicks);
        hero.i32(v.fireCooldown);
        hero.i32(v.health);
    }
    sim.hashMindsInto(monsters);  // monster minds (NPC working memory) count as monsters
    rest.u64(world.rng().state());
    rest.u32(static_cast<std::uint32_t>(world.outcome()));
    return static_cast<std::uint16_t>((mix(hero.value()) & 0x3F) | ((mix(monsters.value()) & 0x1F) << 6) |
                                      ((mix(rest.value()) & 0x1F) << 11));
}

std::string entityLabel(const EntityView& v) {
    if (v.kind == EntityKind::Monster) return monsterKindName(v.monsterKind);
    return entityKindName(v.kind);
}

std::vector<FileStamp> brainStamps(const std::vector<BrainSource>& brains) {
    namespace fs = std::filesystem;
    std::vector<FileStamp> stamps;
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(repoRoot(), ec);
    for (const BrainSource& b : brains) {
        // Stored relative to the repository so a replay names the same file on another checkout.
        std::string path = b.path;
        const fs::path full = fs::weakly_canonical(b.path, ec);
        if (!ec && !root.empty()) {
            const fs::path rel = full.lexically_relative(root);
            if (!rel.empty() && *rel.begin() != "..") path = rel.generic_string();
        }
        stamps.push_back({path, b.hash});
    }
    return stamps;
}

ReplayHeader makeHeader(const Simulation& sim, std::string levelPath, std::string_view levelBytes,
                        std::vector<FileStamp> brains) {
    const World& world = sim.world();
    ReplayHeader h;
    h.buildId = DEIXIS_BUILD_ID;
    h.box2dMajor = static_cast<std::uint16_t>(b2_version.major);
    h.box2dMinor = static_cast<std::uint16_t>(b2_version.minor);
    h.box2dRevision = static_cast<std::uint16_t>(b2_version.revision);
    h.levelPath = std::move(levelPath);
    h.levelHash = contentHash(levelBytes);
    h.brains = std::move(brains);
    h.seed = world.params().seed;
    h.tickRate = kTickRate;
    h.velocityIterations = static_cast<std::uint16_t>(world.params().velocityIterations);
    h.positionIterations = static_cast<std::uint16_t>(world.params().positionIterations);
    return h;
}

std::string replayLevelPath(const std::string& levelFound, const std::string& replayPath) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path level = fs::weakly_canonical(levelFound, ec);
    if (ec) return levelFound;
    auto inside = [&](const fs::path& base) -> std::optional<std::string> {
        std::error_code e;
        const fs::path rel = level.lexically_relative(fs::weakly_canonical(base, e));
        if (e || rel.empty() || *rel.begin() == "..") return std::nullopt;
        return rel.generic_string();
    };
    const fs::path dir = fs::weakly_canonical(fs::absolute(replayPath, ec).parent_path(), ec);
    if (const auto rel = inside(dir)) return *rel;
    // The project's levels/ and assets/ by their project path, which names the same file in any checkout.
    for (const std::string_view d : kNamedPathProjectDirs)
        if (inside(fs::path(repoRoot()) / d)) return *inside(repoRoot());
    // Anywhere else: relative to the replay's folder, as `replay` reads it (`../crypt.lvl`).
    const fs::path rel = level.lexically_relative(dir);
    return rel.empty() ? levelFound : rel.generic_string();
}

std::string replayLevelWarning(const std::string& levelPath, const std::string& replayPath) {
    // Relative to the replay, any path replays (outside the replay's folder, the recorded content hash
    // vouches for the file); only a name no path can hold fails.
    const std::string why = namedPathTextError(levelPath);
    if (why.empty()) return {};
    return replayPath + ": warning: the level's path cannot be stored in a replay (" + why +
           "): `deixis replay` will need --level";
}

void Recorder::nameBrainsFrom(const std::string& replayPath) {
    for (std::size_t i = 0; i < replay_.header.brains.size() && i < brainFiles_.size(); ++i)
        replay_.header.brains[i].path = replayLevelPath(brainFiles_[i], replayPath);
}

Recorder::Recorder(const Simulation& sim, const RunFiles& files, std::string levelPath, std::uint32_t checkpointInterval,
                   std::uint32_t digestInterval) {
    const World& world = sim.world();
    replay_.header = makeHeader(sim, std::move(levelPath), files.levelBytes, brainStamps(files.brainSources));
    for (const BrainSource& b : files.brainSources) brainFiles_.push_back(b.path);
    replay_.header.checkpointInterval = checkpointInterval ? checkpointInterval : kDefaultCheckpointInterval;
    // The digest interval must be a multiple of K (the format says so): round up.
    const std::uint32_t k = replay_.header.checkpointInterval;
    replay_.header.digestInterval = digestInterval ? (digestInterval + k - 1) / k * k : 0;
    replay_.initialHash = sim.lastHash();
    replay_.moreInputs.resize(static_cast<std::size_t>(sim.players() - 1));
    // The tick-0 digest is the baseline later digests are coded against (resting entities then cost nothing).
    if (replay_.header.digestInterval) replay_.snapshots.push_back({0, entityDigests(world)});
}

TickInput Recorder::push(TickInput raw) {
    PlayerInputs inputs{};
    inputs[0] = raw;
    return pushPlayers(inputs)[0];
}

PlayerInputs Recorder::pushPlayers(const PlayerInputs& raw) {
    PlayerInputs q{};
    for (int player = 0; player < replay_.players(); ++player) {
        q[static_cast<std::size_t>(player)] = quantize(raw[static_cast<std::size_t>(player)]);
        appendInput(player == 0 ? replay_.inputs : replay_.moreInputs[static_cast<std::size_t>(player - 1)],
                    q[static_cast<std::size_t>(player)]);
    }
    ++replay_.finalTick;
    return q;
}

std::int64_t totalScore(const World& world) {
    std::int64_t score = 0;
    for (int player = 0; player < world.players(); ++player) score += world.hero(player).score;
    return score;
}

bool Recorder::playerJoined(const Simulation& sim) {
    if (sim.players() != replay_.players() + 1 || replay_.finalTick == 0) return false;
    // Absent until now: the replay re-simulates the join just before the join's first recorded tick.
    replay_.moreInputs.push_back({{TickInput{kAbsentMove, 0}, replay_.finalTick}});
    return true;
}

void Recorder::afterTick(const Simulation& sim) {
    const World& world = sim.world();
    const std::uint32_t t = replay_.finalTick;
    if (t % replay_.header.checkpointInterval == 0) replay_.checkpoints.push_back({sim.lastHash(), groupDigest(sim)});
    if (replay_.header.digestInterval && t % replay_.header.digestInterval == 0) {
        EntitySnapshot s{t, entityDigests(world)};
        const std::size_t size = encodedSnapshotSize(&replay_.snapshots.back(), s);
        if (static_cast<double>(digestBytes_ + size) <= kDigestBudget * t) {
            digestBytes_ += size;
            replay_.snapshots.push_back(std::move(s));
        }
    }
}

std::vector<std::uint8_t> Recorder::finish(const Simulation& sim) {
    const World& world = sim.world();
    const std::uint32_t t = replay_.finalTick;
    if (replay_.snapshots.empty() || replay_.snapshots.back().tick != t)
        replay_.snapshots.push_back({t, entityDigests(world)});
    replay_.finalHash = t == 0 ? replay_.initialHash : sim.lastHash();
    replay_.outcome = toReplayOutcome(world.outcome());
    replay_.score = totalScore(world);
    return encodeReplay(replay_);
}

std::vector<EntityDifference> diffEntities(const EntitySnapshot& recorded, const World& world) {
    const std::vector<EntityDigest> now = entityDigests(world);
    std::vector<EntityDifference> out;
    // Both lists are sorted by id: merge them.
    std::size_t a = 0, b = 0;
    while (a < recorded.entities.size() || b < now.size()) {
        EntityDifference d;
        if (b == now.size() || (a < recorded.entities.size() && recorded.entities[a].id < now[b].id)) {
            d.id = recorded.entities[a++].id;
            d.missing = true;
            out.push_back(d);
            continue;
        }
        if (a == recorded.entities.size() || now[b].id < recorded.entities[a].id) {
            d.id = now[b].id;
            d.extra = true;
            d.now = world.entity(now[b++].id);
            out.push_back(d);
            continue;
        }
        const std::uint16_t x = recorded.entities[a++].digest ^ now[b].digest;
        if (x) {
            d.id = now[b].id;
            d.position = (x & 0x3F) != 0;
            d.velocity = (x & (0x1F << 6)) != 0;
            d.other = (x & (0x1F << 11)) != 0;
            d.now = world.entity(now[b].id);
            out.push_back(d);
        }
        ++b;
    }
    return out;
}

std::string describe(const EntityDifference& d) {
    const std::string name = "entity " + std::to_string(d.id);
    if (d.missing) return name + " exists in the recording but not in the re-simulation";
    const EntityView& v = d.now;
    char state[160];
    std::snprintf(state, sizeof state, "now at (%.3f, %.3f) moving (%.3f, %.3f), health %d, flags 0x%x",
                  static_cast<double>(v.position.x), static_cast<double>(v.position.y),
                  static_cast<double>(v.velocity.x), static_cast<double>(v.velocity.y), v.health, v.flags);
    const std::string label = name + " (" + entityLabel(v) + ")";
    if (d.extra) return label + " exists only in the re-simulation: " + state;
    std::string parts;
    auto add = [&](bool on, const char* part) {
        if (!on) return;
        if (!parts.empty()) parts += ", ";
        parts += part;
    };
    add(d.position, "position");
    add(d.velocity, "velocity");
    add(d.other, "state");
    return label + " " + parts + " differ" + (parts.find(',') == std::string::npos ? "s" : "") + ": " + state;
}

ReplayRunner::ReplayRunner(const Replay& replay, const Level& level, std::shared_ptr<const BrainSet> brains,
                           NpcOptions options, bool stopAtMismatch)
    : replay_(&replay), level_(level), stopAtMismatch_(stopAtMismatch) {
    level_.params.seed = replay.header.seed;
    for (int player = 0; player < replay.players(); ++player) cursors_.emplace_back(replay.inputsOf(player));
    options.mindHash = replay.formatVersion >= 3 ? MindHash::PerNpc : MindHash::Chained;  // as it was recorded
    sim_ = std::make_unique<Simulation>(level_, std::move(brains), options, replay.startingPlayers());
    report_.finalHash = sim_->lastHash();
    if (report_.finalHash != replay.initialHash)
        mismatch(0, replay.initialHash, report_.finalHash, "initial state hash");
    if (!replay.snapshots.empty() && replay.snapshots.front().tick == 0) {
        compareSnapshot(replay.snapshots.front());
        nextSnapshot_ = 1;
    }
    if (replay.finalTick == 0) done_ = true;
}

ReplayRunner::~ReplayRunner() = default;

void ReplayRunner::mismatch(std::uint32_t tick, std::uint64_t expected, std::uint64_t actual, std::string what) {
    if (!report_.ok) return;
    report_.ok = false;
    report_.mismatchTick = tick;
    report_.expected = expected;
    report_.actual = actual;
    report_.what = std::move(what);
    // If a digest exists for this very tick, the comparison happens right away in step().
}

void ReplayRunner::compareSnapshot(const EntitySnapshot& s) {
    if (report_.ok || report_.diffed) return;
    report_.diffed = true;
    report_.diffTick = s.tick;
    report_.differences = diffEntities(s, sim_->world());
    if (stopAtMismatch_) done_ = true;
}

void ReplayRunner::step() {
    if (done_) return;
    const Replay& r = *replay_;
    PlayerInputs inputs{};
    for (std::size_t player = 0; player < cursors_.size(); ++player) inputs[player] = cursors_[player].next();
    // A player who joined mid-level joins again just before its first recorded tick, as it did live.
    for (int player = sim_->players(); player < static_cast<int>(cursors_.size()); ++player) {
        if (inputs[static_cast<std::size_t>(player)].move == kAbsentMove) break;
        if (sim_->joinPlayer() != player) {
            mismatch(report_.ticks + 1, static_cast<std::uint64_t>(player), static_cast<std::uint64_t>(sim_->players()), "join");
            if (stopAtMismatch_) {
                done_ = true;
                return;
            }
            break;
        }
    }
    for (TickInput& in : inputs)
        if (in.move == kAbsentMove) in = {};
    sim_->tickPlayers(inputs);
    const std::uint32_t t = ++report_.ticks;
    report_.finalHash = sim_->lastHash();
    const std::uint32_t k = r.header.checkpointInterval;
    if (t % k == 0 && t / k <= r.checkpoints.size()) {
        const Checkpoint& expected = r.checkpoints[t / k - 1];
        if (expected.hash == report_.finalHash) {
            if (report_.ok) {
                ++report_.checkpoints;
                report_.lastMatchTick = t;
            }
        } else if (report_.ok) {
            mismatch(t, expected.hash, report_.finalHash, "state hash");
            const std::uint16_t x = expected.groups ^ groupDigest(*sim_);
            report_.groupsCompared = true;
            report_.heroDiffers = (x & 0x3F) != 0;
            report_.monstersDiffer = (x & (0x1F << 6)) != 0;
            report_.restDiffers = (x & (0x1F << 11)) != 0;
        }
    }
    if (t == r.finalTick) {
        if (r.finalHash != report_.finalHash) mismatch(t, r.finalHash, report_.finalHash, "final hash");
        const ReplayOutcome o = toReplayOutcome(sim_->outcome());
        if (o != r.outcome) mismatch(t, static_cast<std::uint64_t>(r.outcome), static_cast<std::uint64_t>(o), "outcome");
        const std::int64_t score = totalScore(sim_->world());
        if (score != r.score)
            mismatch(t, static_cast<std::uint64_t>(r.score), static_cast<std::uint64_t>(score), "score");
    }
    while (nextSnapshot_ < r.snapshots.size() && r.snapshots[nextSnapshot_].tick <= t) {
        if (r.snapshots[nextSnapshot_].tick == t) compareSnapshot(r.snapshots[nextSnapshot_]);
        ++nextSnapshot_;
    }
    if (t >= r.finalTick) done_ = true;
}

void ReplayRunner::run() {
    while (!done_) step();
}

std::string comparableBuildId(std::string_view buildId) {
    std::string id(buildId);
    // Sanitizers instrument memory accesses, not arithmetic: a Release recording must verify under them.
    for (std::size_t at; (at = id.find("+san")) != std::string::npos;) id.erase(at, 4);
    return id;
}

Compatibility checkCompatibility(const ReplayHeader& h, std::string_view levelBytes, int velocityIterations,
                                 int positionIterations) {
    Compatibility c;
    auto refuse = [&](bool forcible, std::string message) {
        if (!c.ok) return;
        c.ok = false;
        c.forcible = forcible;
        c.message = std::move(message);
    };
    if (comparableBuildId(h.buildId) != comparableBuildId(DEIXIS_BUILD_ID))
        refuse(true, "recorded by build '" + ai::printable(h.buildId) + "', this is '" + DEIXIS_BUILD_ID + "'");
    if (h.box2dMajor != b2_version.major || h.box2dMinor != b2_version.minor || h.box2dRevision != b2_version.revision)
        refuse(true, "recorded with Box2D " + std::to_string(h.box2dMajor) + "." + std::to_string(h.box2dMinor) + "." +
                         std::to_string(h.box2dRevision) + ", this build uses " + std::to_string(b2_version.major) +
                         "." + std::to_string(b2_version.minor) + "." + std::to_string(b2_version.revision));
    if (h.tickRate != kTickRate || h.velocityIterations != velocityIterations || h.positionIterations != positionIterations)
        refuse(false, "recorded at " + std::to_string(h.tickRate) + " Hz with " + std::to_string(h.velocityIterations) +
                          "/" + std::to_string(h.positionIterations) + " solver iterations, this build runs " +
                          std::to_string(kTickRate) + " Hz with " + std::to_string(velocityIterations) + "/" +
                          std::to_string(positionIterations));
    if (const std::uint64_t now = contentHash(levelBytes); now != h.levelHash)
        refuse(true, "level " + ai::printable(h.levelPath) + " has changed since recording (content hash " + hashHex(now) +
                         ", recorded " + hashHex(h.levelHash) + ")");
    return c;
}

Compatibility checkBrains(const ReplayHeader& h, const std::vector<BrainSource>& brains) {
    Compatibility c;
    const std::vector<FileStamp> now = brainStamps(brains);
    for (std::size_t i = 0; i < std::max(now.size(), h.brains.size()); ++i) {
        const bool same = i < now.size() && i < h.brains.size() && now[i].hash == h.brains[i].hash;
        if (same) continue;
        c.ok = false;
        c.forcible = true;
        c.message = "brain file " + (i < h.brains.size() ? h.brains[i].path : now[i].path) + " has changed since recording";
        break;
    }
    return c;
}

}  // namespace deixis::game
