#pragma once
// The project's errors (docs/conventions.md, "Errors and exit codes"). Every
// error a user can cause is one of these; the message names the file, the
// key path (or sample time) and what is wrong. The command line maps each
// kind to its exit code; anything else that escapes is an internal error.
#include <stdexcept>
#include <string>

namespace landergait {

/// Base of the errors below.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: a file, a key, an option or an argument value is invalid or
/// out of its physical range, or needs more memory than it may (exit 2).
/// Every loader, model constructor and evaluator throws this for bad input.
class InputError : public Error {
 public:
  using Error::Error;
};

/// An output cannot be written: a write error, a full disk, a read-only
/// folder, a results folder in use by another study or holding another
/// study's results (exit 4).
class OutputError : public Error {
 public:
  using Error::Error;
};

/// The input was read but gives no valid result: a non-finite force or
/// energy (singular pose, out of reach), or limits violated under --strict
/// (exit 5). Nothing that looks like a complete result is left behind.
class ResultError : public Error {
 public:
  using Error::Error;
};

}  // namespace landergait
