#include "core/interrupt.hpp"

#include <fmt/format.h>

#include <csignal>
#include <cstring>

namespace fsilab {

namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void record_signal(int signal) { received = signal; }

// SIGUSR1 because mpirun forwards it to every rank and waits, where it answers SIGTERM with
// SIGKILL a second later, before a 3D step is done.
constexpr int handled[] = {SIGINT, SIGTERM, SIGUSR1};
constexpr int handled_count = sizeof handled / sizeof handled[0];
static_assert(handled_count == 3, "InterruptHandlers::previous_ keeps one action per handled signal");

}  // namespace

InterruptHandlers::InterruptHandlers() {
  received = 0;
  struct ::sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the second signal takes the default action and ends the process;
  // SA_RESTART: a system call under way (MPI, HDF5 I/O) resumes instead of failing with EINTR.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  for (int i = 0; i < handled_count; ++i) ::sigaction(handled[i], &action, &previous_[i]);
}

InterruptHandlers::~InterruptHandlers() {
  for (int i = 0; i < handled_count; ++i) ::sigaction(handled[i], &previous_[i], nullptr);
}

int agreed_interrupt(MPI_Comm comm) {
  int mine = received, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, comm);
  return any;
}

Interrupted::Interrupted(int signal, long step, double time, std::string checkpoint, std::string restart_key)
    : std::runtime_error(fmt::format("{} after step {} (t = {:.6g}); checkpoint {}",
                                     signal == SIGINT    ? "SIGINT"
                                     : signal == SIGTERM ? "SIGTERM"
                                     : signal == SIGUSR1 ? "SIGUSR1"
                                                         : "signal",
                                     step, time, checkpoint)),
      signal_(signal),
      step_(step),
      checkpoint_(std::move(checkpoint)),
      restart_key_(std::move(restart_key)) {}

}  // namespace fsilab
