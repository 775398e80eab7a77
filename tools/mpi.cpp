#include "tools/mpi.hpp"

#include <cstdlib>

#include "sim/world/error.hpp"

#ifdef BEVSIM_WITH_MPI
#include <mpi.h>
#endif

namespace bevsim::tools {
namespace {

// The rank count mpirun announces in the environment (Open MPI, MPICH/Hydra, Slurm's PMI).
int launcher_size() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(var)) return std::atoi(v);
  return 1;
}

}  // namespace

#ifdef BEVSIM_WITH_MPI

MpiWorld mpi_world() {
  MpiWorld world;
  if (launcher_size() <= 1) return world;
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized && MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw Error("MPI_Init failed");
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  return world;
}

std::vector<std::string> mpi_gather(const std::string& mine) {
  const MpiWorld world = mpi_world();
  if (world.size <= 1) return {mine};
  int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<std::size_t>(world.size));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(static_cast<std::size_t>(world.size), 0);
  int total = 0;
  for (int r = 0; r < world.size; ++r) {
    offsets[static_cast<std::size_t>(r)] = total;
    total += world.rank == 0 ? lengths[static_cast<std::size_t>(r)] : 0;
  }
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0,
              MPI_COMM_WORLD);
  if (world.rank != 0) return {};
  std::vector<std::string> parts;
  for (int r = 0; r < world.size; ++r)
    parts.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                               static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)])));
  return parts;
}

void mpi_finalize() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (initialized && !finalized) MPI_Finalize();
}

#else

MpiWorld mpi_world() {
  if (launcher_size() > 1)
    throw Error("started by mpirun with " + std::to_string(launcher_size()) +
                " ranks, but this bevsim was built without MPI (configure with -DBEVSIM_WITH_MPI=ON)");
  return {};
}
std::vector<std::string> mpi_gather(const std::string& mine) { return {mine}; }
void mpi_finalize() {}

#endif

}  // namespace bevsim::tools
