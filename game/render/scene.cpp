// Turns a const World into the renderer's instance lists (tiles in row order, entities in draw layers).
#include "render/scene.hpp"

#include "world/world.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::render {
namespace {

using game::EntityKind;
using game::EntityView;

Instance tileInstance(int x, int y, Shape shape, Colour colour) {
    Instance inst;
    inst.x = static_cast<float>(x) + 0.5f;
    inst.y = static_cast<float>(y) + 0.5f;
    inst.halfW = inst.halfH = 0.5f;
    inst.colour = colour;
    inst.shape = static_cast<float>(shape);
    return inst;
}

// A monster's look is its kind's row (level/monster_kinds.hpp): the shader's shape and the body colour.
Shape monsterShape(game::MonsterKind kind) { return static_cast<Shape>(game::monsterKindDef(kind).sprite); }

Colour monsterColour(game::MonsterKind kind) { return palette::kMonster[static_cast<std::size_t>(kind)]; }

// Draw layer of an entity kind: items under blocks under walkers under bolts. Doors are drawn with the
// terrain (a closed door is a Door tile), so they get no entity instance.
int layerOf(EntityKind kind) {
    switch (kind) {
        case EntityKind::Key:
        case EntityKind::Treasure:
        case EntityKind::Food:
        case EntityKind::Potion:
        case EntityKind::Egg: return 0;
        case EntityKind::Block:
        case EntityKind::Generator: return 1;
        case EntityKind::Monster: return 2;
        case EntityKind::Hero: return 3;
        case EntityKind::Bolt: return 4;
        case EntityKind::Door: return -1;
    }
    return -1;
}

constexpr int kLayerCount = 5;

float flagsOf(const EntityView& e) {
    std::uint32_t f = 0;
    if (e.flags & game::kFlagPowered) f |= kInstPowered;
    if (e.flags & game::kFlagAfraid) f |= kInstAfraid;
    if (e.flags & game::kFlagSliding) f |= kInstSliding;
    if (e.flags & game::kFlagCarrying) f |= kInstCarrying;
    if (e.flags & game::kFlagHurt) f |= kInstHurt;
    return static_cast<float>(f);
}

Instance entityInstance(const game::World& world, const EntityView& e) {
    Instance inst;
    inst.x = e.position.x;
    inst.y = e.position.y;
    const float r = std::max(e.radius, 0.05f);
    // Squares (blocks, generators) fill their side exactly; round things get a margin for halos.
    const float half = e.square ? r : r / kBodyFraction;
    inst.halfW = inst.halfH = half;
    inst.flags = flagsOf(e);
    const game::GameParams& p = world.params();
    switch (e.kind) {
        case EntityKind::Hero:
            inst.shape = static_cast<float>(Shape::Hero);
            inst.colour = palette::heroColour(world.playerAt(e.id.index));
            inst.angle = std::atan2(e.facing.y, e.facing.x);
            break;
        case EntityKind::Monster:
            inst.shape = static_cast<float>(monsterShape(e.monsterKind));
            inst.colour = (e.flags & game::kFlagAfraid) ? palette::kAfraid : monsterColour(e.monsterKind);
            inst.angle = 0;  // monsters are drawn upright; their eyes look along `facing` (param)
            inst.param = std::atan2(e.facing.y, e.facing.x);
            break;
        case EntityKind::Generator:
            inst.shape = static_cast<float>(Shape::Generator);
            inst.colour = monsterColour(e.monsterKind);
            inst.param = p.generatorHealth > 0
                             ? std::clamp(static_cast<float>(e.health) / static_cast<float>(p.generatorHealth), 0.0f, 1.0f)
                             : 1.0f;
            break;
        case EntityKind::Bolt: {
            inst.shape = static_cast<float>(Shape::Bolt);
            inst.colour = palette::kBolt;
            const float speed2 = e.velocity.x * e.velocity.x + e.velocity.y * e.velocity.y;
            inst.angle = speed2 > 0 ? std::atan2(e.velocity.y, e.velocity.x) : std::atan2(e.facing.y, e.facing.x);
            inst.halfW = half * 1.8f;  // a streak along its flight
            break;
        }
        case EntityKind::Key:
            inst.shape = static_cast<float>(Shape::Key);
            inst.colour = palette::kKey;
            break;
        case EntityKind::Treasure:
            inst.shape = static_cast<float>(Shape::Treasure);
            inst.colour = palette::kTreasure;
            break;
        case EntityKind::Food:
            inst.shape = static_cast<float>(Shape::Food);
            inst.colour = palette::kFood;
            break;
        case EntityKind::Potion:
            inst.shape = static_cast<float>(Shape::Potion);
            inst.colour = palette::kPotion;
            break;
        case EntityKind::Block:
            inst.shape = static_cast<float>(Shape::IceBlock);
            inst.colour = palette::kIce;
            break;
        case EntityKind::Egg: {
            inst.shape = static_cast<float>(Shape::Egg);
            inst.colour = palette::kEgg;
            const float total = p.eggHatch * static_cast<float>(game::kTickRate);
            inst.param = total > 0 ? std::clamp(1.0f - static_cast<float>(e.timer) / total, 0.0f, 1.0f) : 0.0f;
            break;
        }
        case EntityKind::Door: break;
    }
    return inst;
}

}  // namespace

void Scene::clear() {
    mapWidth = mapHeight = 0;
    tiles.clear();
    entities.clear();
    hasHero = false;
    hero = {};
    heroes.clear();
    hud = {};
}

void buildScene(const game::World& world, Scene& scene) {
    scene.clear();
    scene.mapWidth = world.width();
    scene.mapHeight = world.height();
    scene.tiles.reserve(static_cast<std::size_t>(scene.mapWidth) * static_cast<std::size_t>(scene.mapHeight));
    for (int y = 0; y < scene.mapHeight; ++y)
        for (int x = 0; x < scene.mapWidth; ++x) {
            switch (world.tile(x, y)) {
                case game::Tile::Floor:
                    scene.tiles.push_back(tileInstance(x, y, Shape::Floor, ((x + y) & 1) ? palette::kFloorAlt : palette::kFloor));
                    break;
                case game::Tile::Wall: scene.tiles.push_back(tileInstance(x, y, Shape::Wall, palette::kWall)); break;
                case game::Tile::Door: scene.tiles.push_back(tileInstance(x, y, Shape::Door, palette::kDoor)); break;
                case game::Tile::Exit: scene.tiles.push_back(tileInstance(x, y, Shape::Exit, palette::kExit)); break;
            }
        }

    // One pass per layer keeps slot order inside a layer (deterministic pictures) without sorting.
    const std::uint32_t capacity = world.entityCapacity();
    for (int layer = 0; layer < kLayerCount; ++layer)
        for (std::uint32_t i = 0; i < capacity; ++i) {
            if (!world.aliveAt(i) || layerOf(world.kindAt(i)) != layer) continue;
            scene.entities.push_back(entityInstance(world, world.entity(i)));
        }

    const game::HeroView hero = world.hero();
    scene.hasHero = hero.alive;
    scene.hero = {hero.position.x, hero.position.y};
    scene.heroes.clear();
    for (int player = 0; player < world.players(); ++player)
        if (const game::HeroView h = world.hero(player); h.alive) scene.heroes.push_back({h.position.x, h.position.y});
    if (world.players() > 1) {
        // The camera follows the living heroes' centre (the last one's place once all are dead).
        float sx = 0, sy = 0;
        int alive = 0;
        for (int player = 0; player < world.players(); ++player) {
            const game::HeroView h = world.hero(player);
            if (!h.alive) continue;
            sx += h.position.x;
            sy += h.position.y;
            ++alive;
        }
        scene.hasHero = alive > 0;
        if (alive > 0) scene.hero = {sx / static_cast<float>(alive), sy / static_cast<float>(alive)};
    }
    Hud& hud = scene.hud;
    hud.levelName = world.level().name;
    hud.score = hero.score;
    hud.health = hero.health;
    hud.maxHealth = std::max(1, world.params().heroMaxHealth);
    hud.keys = hero.keys;
    hud.tick = world.tickCount();
    hud.poweredTicks = hero.poweredTicks;
    hud.players.clear();
    if (world.players() > 1)
        for (int player = 0; player < world.players(); ++player) {
            const game::HeroView h = world.hero(player);
            hud.players.push_back({h.score, h.alive ? h.health : 0, h.keys, h.poweredTicks, h.alive, palette::heroColour(player)});
        }
    switch (world.outcome()) {
        case game::Outcome::Running: break;
        case game::Outcome::Completed: hud.status = "LEVEL COMPLETE"; break;
        case game::Outcome::Died: hud.status = world.players() > 1 ? "ALL HEROES DIED" : "YOU DIED"; break;
        case game::Outcome::TimeUp: hud.status = "TIME UP"; break;
    }
}

}  // namespace deixis::render
