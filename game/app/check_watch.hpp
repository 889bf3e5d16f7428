// `level check --watch` and `brain check --watch`: check every file, then again on every save.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace deixis::app {

/// Runs `check` on every file, then, until SIGINT or SIGTERM, again on each file saved (debounced,
/// whichever way the editor saves). Each check prints its own result. Returns 0 on a clean stop.
int recheckOnSave(const std::vector<std::string>& files, const std::function<int(const std::string&)>& check);

}  // namespace deixis::app
