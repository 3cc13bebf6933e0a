#include "gotiga/models/fatal_signals.hpp"

#include <signal.h>

#include "gotiga/models/temporary_files.hpp"

namespace gotiga::models {

namespace {

extern "C" void remove_temporaries_and_resignal(int signal_number) {
  remove_temporary_files();  // unlink only: async-signal-safe
  // SA_RESETHAND restored the default action: the signal, raised again, ends
  // the process as it would have without this handler.
  ::raise(signal_number);
}

}  // namespace

void remove_temporaries_on_fatal_signals() {
  // SIGXFSZ (a write beyond the file size limit) and SIGPIPE end a process by
  // default too, in the middle of writing.
  for (const int s :
       {SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGPIPE, SIGXFSZ, SIGXCPU, SIGALRM, SIGUSR1, SIGUSR2, SIGABRT}) {
    struct sigaction current {};
    if (::sigaction(s, nullptr, &current) != 0 || current.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_resignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    ::sigaction(s, &action, nullptr);
  }
}

}  // namespace gotiga::models
