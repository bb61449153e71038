#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

PetscFailure::PetscFailure(PetscErrorCode code, const std::string& what_failed)
    : Error("PETSc error " + std::to_string(static_cast<int>(code)) + " in " + what_failed), code_(code) {}

namespace {
PetscErrorCode capture_handler(MPI_Comm, int, const char*, const char*, PetscErrorCode n, PetscErrorType p,
                               const char* mess, void* ctx) {
  auto* capture = static_cast<PetscErrorCapture*>(ctx);
  if (p == PETSC_ERROR_INITIAL && capture->first_message.empty() && mess) capture->first_message = mess;
  return n;
}
}  // namespace

void PetscErrorCapture::push() { PetscPushErrorHandler(capture_handler, this); }
void PetscErrorCapture::pop() { PetscPopErrorHandler(); }

}  // namespace hydrofrac
