// Parser of the `--input` script format (see input_script.hpp).
#include "input/input_script.hpp"

#include "level/level_schema.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <limits>
#include <optional>
#include <string>

namespace deixis::game {

namespace {

constexpr std::uint64_t kMaxCount = 10'000'000;
constexpr std::uint32_t kMaxRunTicks = std::numeric_limits<std::uint32_t>::max();  // InputRun::count
constexpr std::array<std::string_view, 9> kDirections = {"-", "e", "ne", "n", "nw", "w", "sw", "s", "se"};

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool isDigits(std::string_view s) {
    if (s.empty()) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return true;
}

/// `p` or `P` and digits: a player prefix (p1..p4; other numbers are reported as unknown players).
bool isPlayerWord(std::string_view s) { return s.size() >= 2 && (s[0] == 'p' || s[0] == 'P') && isDigits(s.substr(1)); }

/// One word of a line with its 1-based column.
struct Word {
    std::string_view text;
    int col;
};

std::vector<Word> splitWords(std::string_view line) {
    std::vector<Word> words;
    for (std::size_t i = 0; i < line.size();) {
        if (std::isspace(static_cast<unsigned char>(line[i]))) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
        words.push_back({line.substr(i, j - i), static_cast<int>(i) + 1});
        i = j;
    }
    return words;
}

/// Parses the words of one non-blank line into a run; errors go through `error(col, message)`.
template <class Error>
std::optional<InputRun> parseLine(const std::vector<Word>& words, int lineWidth, Error&& error) {
    std::size_t w = 0;
    std::uint64_t count = 1;
    bool ok = true;
    if (isDigits(words[0].text)) {
        count = 0;
        for (char c : words[0].text) {
            count = count * 10 + static_cast<std::uint64_t>(c - '0');
            if (count > kMaxCount) break;
        }
        if (count == 0 || count > kMaxCount) {
            error(words[0].col, "tick count must be 1.." + std::to_string(kMaxCount));
            ok = false;
        }
        ++w;
    }
    if (w >= words.size()) {
        error(lineWidth + 1, "expected a direction (- E NE N NW W SW S SE)");
        return std::nullopt;
    }
    TickInput input;
    const std::string dir = lower(words[w].text);
    std::size_t d = 0;
    while (d < kDirections.size() && kDirections[d] != dir) ++d;
    if (d == kDirections.size()) {
        error(words[w].col, "unknown direction " + quoteToken(words[w].text) + ", expected one of - E NE N NW W SW S SE");
        ok = false;
    }
    input.move = static_cast<std::uint8_t>(d);
    for (++w; w < words.size(); ++w) {
        const std::string b = lower(words[w].text);
        if (b == "fire") {
            input.buttons |= TickInput::kFire;
        } else if (b == "use") {
            input.buttons |= TickInput::kUse;
        } else {
            error(words[w].col, "unknown button " + quoteToken(words[w].text) + ", expected fire or use");
            ok = false;
        }
    }
    if (!ok) return std::nullopt;
    return InputRun{input, static_cast<std::uint32_t>(count)};
}

}  // namespace

std::uint64_t InputScript::ticks() const {
    std::uint64_t most = 0;
    for (int player = 0; player < kMaxPlayers; ++player) {
        std::uint64_t n = 0;
        for (const InputRun& r : runsOf(player)) n += r.count;
        most = std::max(most, n);
    }
    return most;
}

int InputScript::players() const {
    int highest = 1;
    for (int player = 0; player < kMaxPlayers; ++player)
        if (firstLine[static_cast<std::size_t>(player)] > 0) highest = player + 1;
    return highest;
}

InputScript parseInputScript(std::string_view text, std::string_view file) {
    InputScript script;
    text = ai::withoutByteOrderMark(text);  // not a column of the first line
    int lineNo = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        const std::size_t eol = std::min(text.find('\n', pos), text.size());
        std::string_view line = text.substr(pos, eol - pos);
        ++lineNo;
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF line ending
        const std::vector<Word> words = splitWords(line);
        auto error = [&](int col, std::string message) {
            script.errors.push_back({std::string(file), lineNo, col, ai::Severity::Error, std::move(message)});
        };
        std::vector<Word> rest = words;
        int player = 0;
        if (!rest.empty() && isPlayerWord(rest[0].text)) {
            const std::string_view digits = rest[0].text.substr(1);
            player = digits.size() == 1 ? digits[0] - '1' : -1;
            if (player < 0 || player >= kMaxPlayers) {
                error(rest[0].col, "unknown player " + quoteToken(rest[0].text) + ", expected p1 to p" + std::to_string(kMaxPlayers));
                rest.clear();
            } else {
                rest.erase(rest.begin());
                if (rest.empty()) error(static_cast<int>(line.size()) + 1, "expected a tick count or a direction after the player");
            }
        }
        if (!rest.empty()) {
            if (const std::optional<InputRun> run = parseLine(rest, static_cast<int>(line.size()), error)) {
                int& first = script.firstLine[static_cast<std::size_t>(player)];
                if (first == 0) first = lineNo;
                // Consecutive identical lines merge, so the run list is canonical, up to what one run holds.
                std::vector<InputRun>& runs = player == 0 ? script.runs : script.more[static_cast<std::size_t>(player - 1)];
                InputRun* last = runs.empty() ? nullptr : &runs.back();
                if (last && last->input == run->input && last->count <= kMaxRunTicks - run->count)
                    last->count += run->count;
                else
                    runs.push_back(*run);
            }
        }
        if (eol == text.size()) break;
        pos = eol + 1;
    }
    if (!script.errors.empty()) {
        script.runs.clear();
        for (std::vector<InputRun>& r : script.more) r.clear();
        script.firstLine = {};
    }
    return script;
}

}  // namespace deixis::game
