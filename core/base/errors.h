#pragma once
/// \file
/// The error types every core module throws for broken preconditions (docs/architecture.md, Contracts).
/// Messages are one line of structured English: "<what>: <problem>".

#include <stdexcept>
#include <string>

namespace mien {

/// Base of all Mien errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The caller passed data that cannot be processed (empty mesh, NaN, out-of-range index, bad option).
class InvalidInput : public Error {
 public:
  using Error::Error;
};

/// A file could not be read or written, or its contents are malformed.
class IoError : public Error {
 public:
  IoError(const std::string& path, const std::string& problem);
  [[nodiscard]] const std::string& path() const { return m_path; }
  [[nodiscard]] const std::string& problem() const { return m_problem; }

 private:
  std::string m_path;
  std::string m_problem;
};

/// A numerical solve failed to converge or produced non-finite values.
class SolverFailure : public Error {
 public:
  using Error::Error;
};

/// The user cancelled long work through a Progress.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace mien
