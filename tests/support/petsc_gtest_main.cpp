// GoogleTest entry point inside PETSc (the library's option readers and log events need it).
#include <gtest/gtest.h>
#include <petscsys.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0) return 1;
  int result = RUN_ALL_TESTS();
  PetscFinalize();
  return result;
}
