// SIGINT, SIGTERM and SIGHUP for a command-line tool: no file left behind. A tool calls
// install_interrupt_cleanup() first thing in main(), before any thread exists: the
// signals are blocked in every thread, and one watcher thread waits for them. On a
// signal it removes every registered temporary (files and folders), prints one line and
// exits with 128 + the signal number (130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP),
// as a shell does.
// AtomicFile registers its temporaries; a command that makes a folder registers it until
// the folder is complete. Without install_interrupt_cleanup() (libraries, tests) the
// registry is only bookkeeping.
#pragma once
#include <cstdint>
#include <string>

namespace ocular {

void install_interrupt_cleanup(const char* program_name);

// Registers `path` for removal on a signal (recursively, for a folder); returns a token
// for unregister_temporary(). Blocks (forever) once a signal is being handled, so that
// nothing new is created after the cleanup.
uint64_t register_temporary(const std::string& path);
void unregister_temporary(uint64_t token);

// std::system() for tools that run other programs (FreeSASA, PyMOL): `/bin/sh -c
// command` with the signals unblocked in the child, which is sent SIGTERM if this
// process is interrupted while it runs. Returns the wait status (-1 if it cannot start).
int run_shell_command(const std::string& command);

}  // namespace ocular
