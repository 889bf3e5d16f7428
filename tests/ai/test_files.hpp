// Test helper: a file's bytes as a string (the AI tests read shipped brains; the library has no file I/O).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace deixis::test {

/// The whole file, byte for byte; empty when it cannot be read (the test's own checks then fail).
inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream text;
    text << f.rdbuf();
    return text.str();
}

}  // namespace deixis::test
