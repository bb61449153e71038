// Errors: C++ exceptions for our own code paths, caught once in main().
#pragma once
#include <petscsys.h>
#include <stdexcept>
#include <string>

#ifndef PETSC_SUCCESS
#define PETSC_SUCCESS ((PetscErrorCode)0) // PETSc < 3.19 has no PETSC_SUCCESS
#endif

namespace hydrofrac {

// Anything that stops a run. The message is one line, meant for the user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input: options, scenes, meshes, files. Raised before any work is done.
class InputError : public Error {
 public:
  using Error::Error;
};

// The explicit or implicit integration lost stability (NaN, Inf, energy blow-up).
class InstabilityError : public Error {
 public:
  using Error::Error;
};

// SIGINT or SIGTERM stopped the run at the end of a step, after a checkpoint and valid output.
// Not an Error: the run did not fail.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string& message, int signal) : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// A PETSc call failed; the message PETSc produced is kept (see PetscErrorCapture).
class PetscFailure : public Error {
 public:
  PetscFailure(PetscErrorCode code, const std::string& what_failed);
  PetscErrorCode code() const { return code_; }

 private:
  PetscErrorCode code_;
};

// Records the first message of a PETSc error so that main() prints one line, not a traceback.
struct PetscErrorCapture {
  std::string first_message;
  void push();  // install as PETSc's error handler
  void pop();
};

}  // namespace hydrofrac

// Call a PETSc function from C++ code that reports errors by exception.
#define HF_PETSC(call)                                                        \
  do {                                                                        \
    PetscErrorCode hf_ierr_ = (call);                                         \
    if (hf_ierr_ != PETSC_SUCCESS) throw ::hydrofrac::PetscFailure(hf_ierr_, #call); \
  } while (0)
