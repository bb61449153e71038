// Sums that do not depend on the order of their terms, nor on how they are split among MPI ranks:
// carried to twice the precision of a double (Neumaier's two-sum) and rounded once. Where a result
// amplifies the round-off of a sum (the Lanczos recurrence with its finite-difference product, about
// 1e7 times; the cavity's pressure, Kf / p times its volume's), a plain sum would give each split of
// the mesh its own answer (1e-9 apart on two ranks).
#pragma once
#include <mpi.h>

#include <cmath>
#include <vector>

namespace hydrofrac {

struct CarriedSum {
  double sum = 0.0, carry = 0.0;
  void add(double x) {
    const double t = sum + x;
    carry += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double value() const { return sum + carry; }
};

// The carried sums of every rank added in rank order, then rounded; MPI_COMM_NULL: this one's.
inline double total_over_ranks(CarriedSum local, MPI_Comm comm) {
  if (comm == MPI_COMM_NULL) return local.value();
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<double> parts(2 * size);
  const double mine[2] = {local.sum, local.carry};
  MPI_Allgather(mine, 2, MPI_DOUBLE, parts.data(), 2, MPI_DOUBLE, comm);
  CarriedSum total;
  for (int r = 0; r < size; ++r) total.add(parts[2 * r]), total.carry += parts[2 * r + 1];
  return total.value();
}

}  // namespace hydrofrac
