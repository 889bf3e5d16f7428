// Menus and arcade name entry as plain state (see shell/menu.hpp).
#include "shell/menu.hpp"

namespace deixis::game {

bool Menu::move(MenuKey key) {
    const int n = static_cast<int>(items_.size());
    if (n == 0 || (key != MenuKey::Up && key != MenuKey::Down)) return false;
    const int before = selected_;
    selected_ = (selected_ + (key == MenuKey::Down ? 1 : n - 1)) % n;
    return selected_ != before;
}

void Menu::select(int item) {
    if (item >= 0 && item < static_cast<int>(items_.size())) selected_ = item;
}

const std::string& Menu::current() const {
    static const std::string kNone;
    return items_.empty() ? kNone : items_[static_cast<std::size_t>(selected_)];
}

bool NameEntry::key(MenuKey key) {
    if (done_) return true;
    char& c = letters_[static_cast<std::size_t>(cursor_)];
    switch (key) {
        case MenuKey::Up: c = c == 'Z' ? 'A' : static_cast<char>(c + 1); break;
        case MenuKey::Down: c = c == 'A' ? 'Z' : static_cast<char>(c - 1); break;
        case MenuKey::Left: cursor_ = cursor_ > 0 ? cursor_ - 1 : 0; break;
        case MenuKey::Right: cursor_ = cursor_ < 2 ? cursor_ + 1 : 2; break;
        case MenuKey::Select:
            if (cursor_ == 2) done_ = true;
            else ++cursor_;
            break;
        case MenuKey::Back: cursor_ = cursor_ > 0 ? cursor_ - 1 : 0; break;
    }
    return done_;
}

}  // namespace deixis::game
