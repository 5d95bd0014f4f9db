#pragma once
// The temporary output files being written right now, kept where a signal handler can reach
// them: a second SIGINT/SIGTERM ends the process with _exit(), which runs no destructor, so the
// handler deletes them itself (unlink_live_temporaries) before it exits.
#include <string>

namespace tuner::app {

// Records `path` as live; returns its slot, or -1 if the table is full or the path too long (the
// file is then still deleted by its owner, only not by a second signal).
int add_live_temporary(const std::string& path);
// Forgets the slot (after the file was renamed or deleted); -1 is ignored.
void remove_live_temporary(int slot);
// Deletes every live temporary file. Async-signal-safe: only lock-free atomics and unlink().
void unlink_live_temporaries() noexcept;

}  // namespace tuner::app
