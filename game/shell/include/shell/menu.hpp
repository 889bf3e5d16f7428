// Menus and arcade name entry as plain state: keys in, a selection or a name out (the window draws them).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace deixis::game {

/// What a menu understands, from the keyboard (arrows/WASD, Enter, Esc) or a controller (d-pad or
/// stick, A, B).
enum class MenuKey { Up, Down, Left, Right, Select, Back };

/// A vertical list with one item selected; moving past either end wraps round.
class Menu {
public:
    Menu() = default;
    Menu(std::string title, std::vector<std::string> items) : title_(std::move(title)), items_(std::move(items)) {}
    /// Up and Down move the selection; true when it moved.
    bool move(MenuKey key);
    int selected() const { return selected_; }
    void select(int item);
    const std::string& title() const { return title_; }
    const std::vector<std::string>& items() const { return items_; }
    const std::string& current() const;

private:
    std::string title_;
    std::vector<std::string> items_;
    int selected_ = 0;
};

/// Three letters entered as on an arcade cabinet: Up/Down change the letter under the cursor (A-Z,
/// wrapping), Left/Right move the cursor, Select moves right and on the last letter confirms.
class NameEntry {
public:
    /// true once the name is confirmed.
    bool key(MenuKey key);
    std::string name() const { return std::string(letters_.begin(), letters_.end()); }
    int cursor() const { return cursor_; }
    bool done() const { return done_; }

private:
    std::array<char, 3> letters_{'A', 'A', 'A'};
    int cursor_ = 0;
    bool done_ = false;
};

}  // namespace deixis::game
