// SIGINT and SIGTERM ask a long-running program to stop cleanly.
#pragma once

#include <atomic>

namespace gazecast::cli {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& StopRequested();

}  // namespace gazecast::cli
