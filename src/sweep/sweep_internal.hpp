#pragma once
// Shared by the parts of soc sweep (src/sweep): running one cell, and the MPI driver.
#include <cstddef>
#include <string>
#include <vector>

#include "soc/experiments/common.hpp"
#include "soc/sweep/sweep.hpp"
#include "store.hpp"

namespace soc {
class Progress;
}

namespace soc::sweep {

RunOptions cell_options(const Sweep& s, const SweepCell& c, const SweepOptions& o);
/// "key=value, key=value" of a cell's axes.
std::string describe(const Sweep& s, const SweepCell& c);
/// Runs one cell (the experiment, into a temporary folder) and returns its tables for the store;
/// the result's cell is c.index, the store's id.
CellResult run_cell(const Sweep& s, const SweepCell& c, const SweepOptions& o);

/// Whether an MPI launcher (mpirun, srun) started this process with more than one rank, in a build
/// with MPI; the first call initialises MPI (and registers its finalisation at exit). Without a
/// launcher MPI is never initialised (an Open MPI singleton costs ~0.4 s).
bool mpi_launched();
int mpi_rank();
/// Ends every rank of the job with `code` (MPI_Abort).
[[noreturn]] void mpi_abort(int code);
/// Rank 0: hands out the cells `todo` (indices into s.cells) to the other ranks as they ask and to
/// a thread of its own, and commits each result to `db`, advancing `progress` (group groups[k] for
/// todo[k]). A failure on any rank is thrown here (the caller ends the job).
void mpi_scheduler(const Sweep& s, const SweepOptions& o, const std::vector<std::size_t>& todo, Store& db,
                   Progress& progress, const std::vector<std::size_t>& groups);
/// Any other rank: asks rank 0 for cells, runs them, sends their results back; returns the cells run.
std::size_t mpi_worker(const Sweep& s, const SweepOptions& o);

/// A cell's result as bytes (for MPI) and back.
std::string serialize(const CellResult& r);
CellResult deserialize(const std::string& bytes);

}  // namespace soc::sweep
