// The list of fuzz targets and the checks every harness shares (positions, printable messages, CRLF).
#include "harness.hpp"

#include <array>

namespace deixis::fuzz {

namespace {

constexpr std::array kTargets = {
    Target{"level", &fuzzLevel},
    Target{"brain", &fuzzBrain},
    Target{"brain_eval", &fuzzBrainEval},
    Target{"replay", &fuzzReplay},
    Target{"input_script", &fuzzInputScript},
    Target{"level_tmx", &fuzzLevelTmx},
    Target{"level_tmj", &fuzzLevelTmj},
};

std::string show(const ai::Diagnostic& d) { return ai::format(d); }

}  // namespace

bool printableLine(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        if (b < 0x20 || b == 0x7F) return false;
        std::size_t n = b < 0x80 ? 1 : (b & 0xE0) == 0xC0 ? 2 : (b & 0xF0) == 0xE0 ? 3 : (b & 0xF8) == 0xF0 ? 4 : 0;
        if (n == 0 || s.size() - i < n) return false;
        for (std::size_t k = 1; k < n; ++k)
            if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
        i += n;
    }
    return true;
}

std::span<const Target> targets() { return kTargets; }

const Target* findTarget(std::string_view name) {
    for (const Target& t : kTargets)
        if (t.name == name) return &t;
    return nullptr;
}

void expect(bool ok, const char* what) {
    if (!ok) throw BrokenPromise(what);
}

void fail(const std::string& what) { throw BrokenPromise(what); }

std::string_view asText(std::span<const std::uint8_t> bytes) {
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

void checkDiagnostics(const std::vector<ai::Diagnostic>& diagnostics, std::string_view text, std::string_view file) {
    text = ai::withoutByteOrderMark(text);
    std::vector<std::size_t> widths;  // per line, without its '\n'
    for (std::size_t start = 0;;) {
        const std::size_t nl = text.find('\n', start);
        widths.push_back((nl == std::string_view::npos ? text.size() : nl) - start);
        if (nl == std::string_view::npos) break;
        start = nl + 1;
    }
    for (const ai::Diagnostic& d : diagnostics) {
        const std::string line = ai::format(d);
        if (d.file != file) fail("diagnostic names another file: " + line);
        if (!printableLine(line)) fail("diagnostic does not print as one clean line: " + line);
        if (d.line < 0 || d.col < 0 || (d.line == 0 && d.col != 0)) fail("bad position: " + line);
        if (d.line == 0) continue;
        if (static_cast<std::size_t>(d.line) > widths.size())
            fail("diagnostic past the last line (" + std::to_string(widths.size()) + "): " + line);
        const std::size_t width = widths[static_cast<std::size_t>(d.line - 1)];
        if (static_cast<std::size_t>(d.col) > width + 1)
            fail("diagnostic past the end of its line (" + std::to_string(width) + " bytes): " + line);
    }
}

std::string asWindowsText(std::string_view text) {
    if (text.find('\r') != std::string_view::npos || text.starts_with("\xEF\xBB\xBF")) return {};
    std::string out = "\xEF\xBB\xBF";
    for (char c : text) {
        if (c == '\n') out += '\r';
        out += c;
    }
    return out;
}

void expectSameDiagnostics(const std::vector<ai::Diagnostic>& a, const std::vector<ai::Diagnostic>& b, const char* what) {
    const std::size_t n = a.size() < b.size() ? a.size() : b.size();
    for (std::size_t i = 0; i < n; ++i) {
        const bool same = a[i].file == b[i].file && a[i].line == b[i].line && a[i].col == b[i].col &&
                          a[i].severity == b[i].severity && a[i].message == b[i].message;
        if (!same)
            fail(std::string(what) + ": diagnostic " + std::to_string(i) + " differs: '" + show(a[i]) + "' vs '" +
                 show(b[i]) + "'");
    }
    if (a.size() != b.size())
        fail(std::string(what) + ": " + std::to_string(a.size()) + " diagnostics vs " + std::to_string(b.size()));
}

}  // namespace deixis::fuzz
