#pragma once
// MPI for sweeps: under mpirun, rank r runs the cases whose number modulo the
// world size is r, and rank 0 receives every rank's rows and writes the table.
// Built when CMake finds MPI (ELEVSIM_WITH_MPI); without it, or when the
// program is not started by mpirun, the world is one rank.

#include <map>
#include <string>

namespace elevsim {

struct MpiWorld {
  int rank = 0, size = 1;
  bool active = false;  // MPI_Init was called
};

MpiWorld mpi_start();
void mpi_finish(const MpiWorld& w);
// every rank's rows at rank 0 (the others get theirs back unchanged)
std::map<long, std::string> mpi_gather_rows(const MpiWorld& w, const std::map<long, std::string>& mine);

}  // namespace elevsim
