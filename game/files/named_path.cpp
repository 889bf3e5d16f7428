// The one rule for paths files name for each other: relative, and inside the naming file's tree or the project's.
#include "files/named_path.hpp"

#include <filesystem>
#include <optional>
#include <system_error>
#include <vector>

namespace deixis::game {

namespace fs = std::filesystem;

namespace {

constexpr const char* kWhereAllowed = "this file's directory or the project's";

std::string allowedPlaces(std::span<const std::string_view> projectDirs) {
    std::string out = kWhereAllowed;
    for (std::size_t i = 0; i < projectDirs.size(); ++i) {
        out += i == 0 ? " " : i + 1 == projectDirs.size() ? " or " : ", ";
        out += std::string(projectDirs[i]) + "/";
    }
    return out;
}

/// The canonical form of `p` as far as it exists (symbolic links followed), lexically normal beyond.
fs::path resolved(const fs::path& p) {
    std::error_code ec;
    fs::path out = fs::weakly_canonical(p, ec);
    return ec ? fs::absolute(p, ec).lexically_normal() : out;
}

/// Whether `p` is `root` or lies under it (both canonical).
bool inside(const fs::path& p, const fs::path& root) {
    const fs::path rel = p.lexically_relative(root);
    return !rel.empty() && *rel.begin() != "..";
}

/// One place the named path was looked for.
struct Candidate {
    fs::path path;      // as the user would recognise it: base / named, lexically normal
    fs::path target;    // where it really leads
    bool exists = false;
    bool allowed = false;
    bool viaLink = false;  // the text alone stays inside, a symbolic link on the way leads out
};

}  // namespace

std::string namedPathTextError(std::string_view named) {
    if (named.empty()) return "the path is empty";
    for (char c : named)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) return "the path holds a control character";
    if (named.front() == '/' || fs::path(named).is_absolute())
        return "'" + std::string(named) + "' is an absolute path; name files by a path relative to this file";
    return {};
}

NamedPath resolveNamedPath(std::string_view named, const std::string& namingFile, const std::string& projectRoot,
                           std::span<const std::string_view> projectDirs) {
    NamedPath out;
    if (std::string why = namedPathTextError(named); !why.empty()) {
        out.error = std::move(why);
        return out;
    }
    std::error_code ec;
    const fs::path namingDir = fs::absolute(fs::path(namingFile), ec).parent_path();
    std::vector<fs::path> roots{resolved(namingDir)};
    if (!projectRoot.empty())
        for (std::string_view d : projectDirs) roots.push_back(resolved(fs::path(projectRoot) / d));

    std::vector<Candidate> candidates;
    for (const fs::path& base : {namingDir, projectRoot.empty() ? fs::path() : fs::absolute(projectRoot, ec)}) {
        if (base.empty()) continue;
        Candidate c;
        c.path = (base / fs::path(named)).lexically_normal();
        c.target = resolved(c.path);
        c.exists = fs::exists(c.target, ec);
        const fs::path lexical = (resolved(base) / fs::path(named)).lexically_normal();
        bool lexicallyInside = false;
        for (const fs::path& root : roots) {
            c.allowed = c.allowed || inside(c.target, root);
            lexicallyInside = lexicallyInside || inside(lexical, root);
        }
        c.viaLink = lexicallyInside && !c.allowed;
        candidates.push_back(std::move(c));
    }
    for (const Candidate& c : candidates)
        if (c.allowed && c.exists) {
            out.path = c.path.string();
            return out;
        }
    for (const Candidate& c : candidates)
        if (!c.allowed && c.exists) {
            // Name the real target: through a symbolic link it is not where the text seems to point.
            out.error = "'" + std::string(named) + "' leads to '" + c.target.string() + "'" +
                        (c.viaLink ? " through a symbolic link" : "") + ", outside " + allowedPlaces(projectDirs);
            return out;
        }
    for (const Candidate& c : candidates)
        if (c.allowed) {
            out.path = c.path.string();
            return out;
        }
    out.error = "'" + std::string(named) + "' leads outside " + allowedPlaces(projectDirs);
    return out;
}

}  // namespace deixis::game
