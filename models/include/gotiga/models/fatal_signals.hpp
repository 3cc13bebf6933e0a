#pragma once
// A gotiga killed by a signal while it writes an output file leaves nothing
// behind: the signals that end a process (SIGINT, SIGTERM, SIGHUP, SIGQUIT,
// SIGPIPE, SIGXFSZ, SIGXCPU, SIGALRM, SIGUSR1, SIGUSR2, SIGABRT) first remove
// the live temporary files (temporary_files.hpp), then end the
// process with the signal's default action, so the exit status still says
// which signal it was.

namespace gotiga::models {

// Installs the handler for each of these signals that is not ignored (a
// signal ignored by the parent, as nohup does, stays ignored).
void remove_temporaries_on_fatal_signals();

}  // namespace gotiga::models
