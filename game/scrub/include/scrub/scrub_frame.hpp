// One tick of a replay as the scrub window draws it, and one monster's mind at a tick: made by a seek
// runner (which simulates) for the viewer (which does not), with their byte encoding for the socket.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "audio/mixer.hpp"
#include "render/npc_overlay.hpp"
#include "render/scene.hpp"

namespace deixis::game {
class Simulation;
}

namespace deixis::scrub {

/// Timeline marker bits of one tick (SeekServer::markers).
enum Marker : std::uint8_t {
    kMarkDeath = 1u << 0,   // the hero or a monster died (not items taken, bolts fizzling, doors opening)
    kMarkPickup = 1u << 1,  // the hero picked something up
    kMarkDamage = 1u << 2,  // the hero lost hit points to a monster (the slow drain is not marked)
    kMarkReload = 1u << 3,  // a brain was reloaded (replays do not record reloads yet: never set)
};

/// A live monster where the frame shows it, for picking with the mouse.
struct MonsterSpot {
    std::uint32_t id = 0;  // entity slot index (the id F1, --trace and `deixis why --npc` take)
    float x = 0, y = 0, radius = 0;
};

/// The state after one tick, as drawn. `tiles` are shared between frames while they do not change.
struct Frame {
    std::uint32_t tick = 0;
    std::uint64_t hash = 0;  // Simulation::lastHash after the tick: the viewer checks it against the index
    std::shared_ptr<const std::vector<render::Instance>> tiles;
    render::Scene scene;  // the runner's has the tiles; the caller's leaves scene.tiles empty (see `tiles`)
    std::vector<MonsterSpot> monsters;
    render::OverlayOps overlay;  // the F1 overlay of this tick
    std::vector<audio::Cue> cues;  // the sounds this tick made (audio::SoundCues, run along the whole pass)
};

/// One monster's mind after one tick: the inspector's dump and `deixis why`'s answer, computed by the
/// same code (NpcSystem::traceText, game::explainMonster).
struct Mind {
    std::uint32_t tick = 0, npc = 0;
    std::uint64_t hash = 0;        // of the state it was computed on
    bool ok = false;               // the monster is alive at that tick and has a mind
    std::string error;             // when !ok: one line (no live monster with that id, ...)
    std::string inspector;         // working memory, masks, goal strengths (traceText)
    std::string whyText, whyJson;  // explainMonster's text and JSON
    std::vector<render::OverlayOps::Line> memory;  // lines to what it holds in mind
};

/// Builds the frame of the simulation's current tick (tiles left null: see encodeTiles).
Frame makeFrame(const game::Simulation& sim);
/// Builds the mind of monster `npc` at the simulation's current tick; `relativeTo` as WhyQuery's.
Mind makeMind(const game::Simulation& sim, std::uint32_t npc, const std::string& atom, bool whyNot,
              const std::string& relativeTo);

/// Byte coding. A message starts with its type byte and the request id it answers.
enum class MessageType : std::uint8_t { Tiles = 1, Frame = 2, Mind = 3, End = 4, Error = 5 };
struct MessageHead {
    MessageType type = MessageType::End;
    std::uint32_t request = 0;
};
void encodeFrame(std::uint32_t request, const Frame& frame, std::vector<std::uint8_t>& out);
/// Tiles go in chunks of at most `kTilesPerChunk` so that every message stays well inside a socket buffer.
inline constexpr std::size_t kTilesPerChunk = 1024;
void encodeTiles(std::uint32_t request, const std::vector<render::Instance>& tiles, std::size_t first,
                 std::vector<std::uint8_t>& out);
void encodeMind(std::uint32_t request, const Mind& mind, std::vector<std::uint8_t>& out);
void encodeText(MessageType type, std::uint32_t request, const std::string& text, std::vector<std::uint8_t>& out);

/// Decoding: false when the bytes are not a whole message of that type.
bool decodeHead(std::span<const std::uint8_t> bytes, MessageHead& head);
bool decodeFrame(std::span<const std::uint8_t> bytes, Frame& frame);
/// A chunk of tiles: their total count, where this chunk goes, and its instances.
bool decodeTiles(std::span<const std::uint8_t> bytes, std::size_t& total, std::size_t& first,
                 std::vector<render::Instance>& chunk);
bool decodeMind(std::span<const std::uint8_t> bytes, Mind& mind);
bool decodeText(std::span<const std::uint8_t> bytes, std::string& text);

}  // namespace deixis::scrub
