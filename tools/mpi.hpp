// Splitting a suite across MPI ranks (`mpirun -np N bevsim regress ...`), when bevsim is built
// with BEVSIM_WITH_MPI. Without MPI every function acts as a world of one rank.
#pragma once

#include <string>
#include <vector>

namespace bevsim::tools {

struct MpiWorld {
  int rank = 0;  // 0-based
  int size = 1;
};

// The MPI world of this process. Initializes MPI on first use when the process was started by
// mpirun; a world of one otherwise. Throws bevsim::Error when started by mpirun with several
// ranks but built without MPI (every rank would run the whole suite).
MpiWorld mpi_world();

// Gathers one string from every rank at rank 0, in rank order; other ranks get an empty vector.
std::vector<std::string> mpi_gather(const std::string& mine);

// Finalizes MPI if it was initialized (called at exit of the commands that use it).
void mpi_finalize();

}  // namespace bevsim::tools
