#pragma once
/// SIGINT, SIGTERM and SIGUSR1 ask a time loop to stop at a step boundary instead of ending the
/// process at once: a killed ten-hour run then leaves a checkpoint of its last step and a
/// summary that says how to go on. The handler only records the signal; the loop polls it
/// once per step, on all ranks together (a signal reaches the ranks of an MPI job at
/// slightly different moments), so that every rank stops after the same step.
///
/// A second signal of the same kind ends the process at once (the handler gives way to the
/// default action after the first): a user who presses Ctrl-C twice abandons the step under way.
///
/// Under mpirun, SIGUSR1 is the signal to send to mpirun itself: Open MPI forwards it to every
/// rank and waits for them, whereas it answers SIGTERM by sending the ranks SIGTERM and then,
/// a second later (odls_base_sigkill_timeout), SIGKILL, which a step of seconds does not survive.

#include <mpi.h>

#include <csignal>

#include <stdexcept>
#include <string>

namespace fsilab {

/// Installs the handlers for its lifetime (the time loop's) and puts back the previous ones.
class InterruptHandlers {
 public:
  InterruptHandlers();
  ~InterruptHandlers();
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;

 private:
  struct ::sigaction previous_[3];  ///< SIGINT, SIGTERM, SIGUSR1
};

/// The signal number received on any rank since the handlers were installed, or 0
/// (collective: the largest over the ranks).
int agreed_interrupt(MPI_Comm comm);

/// A run stopped by a signal after `step`, with its state in `checkpoint`. Thrown on every
/// rank; the command line records the status `interrupted` and exits with 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, long step, double time, std::string checkpoint, std::string restart_key);
  int signal() const { return signal_; }
  long step() const { return step_; }
  const std::string& checkpoint() const { return checkpoint_; }
  /// The case key that resumes the run from the checkpoint ("unified.restart").
  const std::string& restart_key() const { return restart_key_; }

 private:
  int signal_;
  long step_;
  std::string checkpoint_, restart_key_;
};

}  // namespace fsilab
