#include "apps/sweep_mpi.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

#ifdef ELEVSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace elevsim {

#ifdef ELEVSIM_HAVE_MPI

MpiWorld mpi_start() {
  MpiWorld w;
  // only when a launcher started us: a plain run stays a single process
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK")) return w;
  int ready = 0;
  MPI_Initialized(&ready);
  if (!ready) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &w.size);
  w.active = true;
  return w;
}

void mpi_finish(const MpiWorld& w) {
  if (w.active) MPI_Finalize();
}

std::map<long, std::string> mpi_gather_rows(const MpiWorld& w, const std::map<long, std::string>& mine) {
  if (!w.active || w.size == 1) return mine;
  // rows as "id\trow\n" text, its length first
  std::string text;
  for (const auto& [id, row] : mine) text += std::to_string(id) + "\t" + row + "\n";
  if (w.rank != 0) {
    const long n = static_cast<long>(text.size());
    MPI_Send(&n, 1, MPI_LONG, 0, 1, MPI_COMM_WORLD);
    MPI_Send(text.data(), static_cast<int>(n), MPI_CHAR, 0, 2, MPI_COMM_WORLD);
    return mine;
  }
  std::map<long, std::string> all = mine;
  for (int r = 1; r < w.size; ++r) {
    long n = 0;
    MPI_Recv(&n, 1, MPI_LONG, r, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    std::string buf(static_cast<size_t>(n), '\0');
    MPI_Recv(buf.data(), static_cast<int>(n), MPI_CHAR, r, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    std::istringstream in(buf);
    for (std::string line; std::getline(in, line);) {
      const auto tab = line.find('\t');
      if (tab != std::string::npos) all[std::stol(line.substr(0, tab))] = line.substr(tab + 1);
    }
  }
  return all;
}

#else

MpiWorld mpi_start() { return {}; }
void mpi_finish(const MpiWorld&) {}
std::map<long, std::string> mpi_gather_rows(const MpiWorld&, const std::map<long, std::string>& mine) { return mine; }

#endif

}  // namespace elevsim
