// Signals the long-running commands answer: SIGINT/SIGTERM stop cleanly, SIGUSR1 asks for a screenshot.
#pragma once

namespace deixis::app {

/// Installs the handlers (once). After this, Ctrl-C or `kill` ends a watch loop or a window session
/// the same way Esc does: outputs written, exit 0.
void installStopSignals();
/// A stop was asked for (SIGINT or SIGTERM).
bool stopRequested();
/// A screenshot was asked for (SIGUSR1) since the last call; clears the request.
bool takeScreenshotRequest();

}  // namespace deixis::app
