// The arcade shell's plain parts: campaign files, the carry rule, the level catalogue, menus and arcade name entry.
#include <catch2/catch.hpp>

#include <filesystem>

#include "shell/campaign.hpp"
#include "shell/menu.hpp"

using namespace deixis::game;

TEST_CASE("campaign file: one level a line relative to the file, comments and blanks skipped", "[campaign]") {
    std::vector<deixis::ai::Diagnostic> d;
    const std::optional<Campaign> c =
        parseCampaign("# the order\n\ntutorial.lvl\n  icefield.lvl   # ice\r\n/abs/dungeon.tmx\nsub dir/a b.tmj", "levels/campaign.txt", d);
    REQUIRE(d.empty());
    REQUIRE(c);
    CHECK(c->name == "campaign");
    REQUIRE(c->levels.size() == 4);
    CHECK(c->levels[0].path == "levels/tutorial.lvl");
    CHECK(c->levels[1].path == "levels/icefield.lvl");
    CHECK(c->levels[1].entry == "icefield.lvl");
    CHECK(c->levels[1].line == 4);
    CHECK(c->levels[1].col == 3);
    CHECK(c->levels[2].path == "/abs/dungeon.tmx");
    CHECK(c->levels[3].path == "levels/sub dir/a b.tmj");
}

TEST_CASE("campaign file: each bad line is an error at its position, an empty campaign is one too", "[campaign]") {
    std::vector<deixis::ai::Diagnostic> d;
    CHECK_FALSE(parseCampaign("a.lvl\n   notes.txt\nb.lvl\x01x.lvl\n", "c.txt", d));
    REQUIRE(d.size() == 2);
    CHECK(format(d[0]) == "c.txt:2:4: error: 'notes.txt' is not a level file (one path a line: .lvl, .tmx, .tmj or .json; # starts a comment)");
    CHECK(format(d[1]) == "c.txt:3:6: error: a control character in a level path");
    d.clear();
    CHECK_FALSE(parseCampaign("# nothing here\n\n", "empty.txt", d));
    REQUIRE(d.size() == 1);
    CHECK(d[0].message.find("no levels") != std::string::npos);
}

TEST_CASE("the shipped campaign lists the three shipped levels: tutorial, ice field, dungeon", "[campaign]") {
    const CampaignLoad load = loadCampaign(std::string(DEIXIS_SOURCE_DIR) + "/levels/campaign.txt");
    REQUIRE(load.campaign);
    REQUIRE(load.campaign->levels.size() == 3);
    CHECK(load.campaign->levels[0].entry == "tutorial.lvl");
    CHECK(load.campaign->levels[1].entry == "icefield.lvl");
    CHECK(load.campaign->levels[2].entry == "dungeon.lvl");
    for (const CampaignLevel& l : load.campaign->levels) CHECK(std::filesystem::exists(l.path));
    const std::vector<CatalogueEntry> all = levelCatalogue(std::string(DEIXIS_SOURCE_DIR) + "/levels");
    REQUIRE(all.size() >= 3);
    for (const CatalogueEntry& e : all) CHECK(e.loads);
}

TEST_CASE("carried health: at least half the next level's hero_health, at most its hero_max_health", "[campaign]") {
    GameParams p;
    p.heroHealth = 100;
    p.heroMaxHealth = 200;
    CHECK(carriedStartHealth(160, p) == 160);
    CHECK(carriedStartHealth(12, p) == 50);
    CHECK(carriedStartHealth(0, p) == 50);
    CHECK(carriedStartHealth(500, p) == 200);
    p.heroHealth = 7;
    CHECK(carriedStartHealth(1, p) == 4);
}

TEST_CASE("menus wrap round, name entry takes three letters arcade-style", "[campaign][menu]") {
    Menu m("T", {"a", "b", "c"});
    CHECK(m.move(MenuKey::Up));
    CHECK(m.current() == "c");
    CHECK(m.move(MenuKey::Down));
    CHECK(m.current() == "a");
    CHECK_FALSE(m.move(MenuKey::Left));
    NameEntry n;
    CHECK_FALSE(n.key(MenuKey::Down));  // A -> Z
    CHECK_FALSE(n.key(MenuKey::Right));
    CHECK_FALSE(n.key(MenuKey::Up));    // B
    CHECK_FALSE(n.key(MenuKey::Left));
    CHECK_FALSE(n.key(MenuKey::Down));  // Z -> Y
    CHECK_FALSE(n.key(MenuKey::Select));
    CHECK_FALSE(n.key(MenuKey::Select));
    CHECK(n.cursor() == 2);
    CHECK(n.key(MenuKey::Select));
    CHECK(n.name() == "YBA");
    CHECK(n.done());
}
