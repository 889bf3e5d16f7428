// Editing one header value of a level file's text (deixis tune's tuned.lvl): only that value changes.
#include <catch2/catch.hpp>

#include "level/level_edit.hpp"

using namespace deixis::game;

TEST_CASE("a .lvl header value is replaced in place, its comment and every other line kept", "[level][edit]") {
    const std::string text = "# A level\nname = Crypt\nmonster_speed  =  2.2   # fast enough\n\nmap:\n#####\n#@.X#\n#####\n";
    std::string error;
    const auto out = withHeaderValue(text, LevelFormat::Lvl, "monster_speed", "3.5", &error);
    REQUIRE(out);
    CHECK(*out == "# A level\nname = Crypt\nmonster_speed  =  3.5   # fast enough\n\nmap:\n#####\n#@.X#\n#####\n");
}

TEST_CASE("a key the .lvl file does not set is added after its last header line", "[level][edit]") {
    const std::string text = "name = Crypt\n# about the map\n\nmap:\n# = not a key\n#@.X#\n";
    const auto out = withHeaderValue(text, LevelFormat::Lvl, "hero_health", "40", nullptr);
    REQUIRE(out);
    CHECK(*out == "name = Crypt\nhero_health = 40\n# about the map\n\nmap:\n# = not a key\n#@.X#\n");
    // A key named in a comment or in the map is not the key.
    const auto again = withHeaderValue("# monster_speed = 1\nname = A\nmap:\n#@X#\n", LevelFormat::Lvl, "monster_speed", "2", nullptr);
    REQUIRE(again);
    CHECK(*again == "# monster_speed = 1\nname = A\nmonster_speed = 2\nmap:\n#@X#\n");
}

TEST_CASE("a TMX map property is edited or added, object properties are left alone", "[level][edit]") {
    const std::string tmx = "<map>\n <properties>\n  <property name=\"monster_speed\" type=\"float\" value=\"2\"/>\n </properties>\n"
                            " <tileset firstgid=\"1\" source=\"t.tsx\"/>\n <objectgroup><object><properties>"
                            "<property name=\"interval\" type=\"float\" value=\"1\"/></properties></object></objectgroup>\n</map>\n";
    const auto speed = withHeaderValue(tmx, LevelFormat::Tmx, "monster_speed", "2.5", nullptr);
    REQUIRE(speed);
    CHECK(speed->find("name=\"monster_speed\" type=\"float\" value=\"2.5\"") != std::string::npos);
    CHECK(speed->find("name=\"interval\" type=\"float\" value=\"1\"") != std::string::npos);
    const auto hp = withHeaderValue(tmx, LevelFormat::Tmx, "hero_health", "40", nullptr);
    REQUIRE(hp);
    CHECK(hp->find(" <properties>\n  <property name=\"hero_health\" type=\"int\" value=\"40\"/>\n") != std::string::npos);
    std::string error;
    CHECK_FALSE(withHeaderValue("{}", LevelFormat::Tmj, "hero_health", "40", &error));
    CHECK(error.find("JSON maps") != std::string::npos);
}
