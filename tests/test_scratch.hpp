// A test's own empty directory under the build tree's test-out/, shared by every suite.
#pragma once

#include <filesystem>
#include <string>

namespace deixis::testing {

/// BUILD/test-out/NAME, emptied and made afresh: what a test writes stays beside the build, apart from others'.
inline std::filesystem::path scratch(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(DEIXIS_BINARY_DIR) / "test-out" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace deixis::testing
