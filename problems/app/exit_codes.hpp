#pragma once
// The exit codes of lander-gait (docs/conventions.md, "Errors and exit
// codes"); each follows from the kind of error (input_error.hpp).
namespace landergait::app {

enum ExitCode : int {
  kExitOk = 0,            ///< done (also --help)
  kExitBadInput = 2,      ///< InputError, or a command-line argument the parser refuses
  kExitInternal = 3,      ///< anything else: a bug, out of memory
  kExitOutput = 4,        ///< OutputError: a result cannot be written, the results folder is in use or holds another study
  kExitNoResult = 5,      ///< ResultError: no finite or (with --strict) no limit-respecting result
  kExitInterrupted = 130, ///< stopped by SIGINT (Ctrl-C); finished work is kept
  kExitTerminated = 143,  ///< stopped by SIGTERM, the same clean stop
};

/// Thrown by a command that stopped on a signal after saving what it had.
struct Interrupted {
  int exit_code = kExitInterrupted;
};

}  // namespace landergait::app
