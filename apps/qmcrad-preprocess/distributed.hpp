#pragma once
// The particle pass across processes (MPI). Every rank traces a contiguous share of each
// window of paths on its own threads; the exact integer tallies are summed over the ranks
// (all of them hold the sum afterwards), so every rank takes the same stopping decisions
// and the solution is bitwise that of one process, for any number of ranks and threads.
//
// A process joins an MPI job only when it was started by an MPI launcher (mpirun sets
// OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE); otherwise, and in a build without MPI, it
// is a group of one and MPI is never initialised.

#include <string>

#include "qmcrad/solver/particle.hpp"

namespace qmcrad::apps {

class Group {
 public:
  /// Joins the job (MPI_Init) when started by a launcher; call once, before any thread.
  static Group join(int& argc, char**& argv);
  Group(const Group&) = delete;
  Group(Group&&) noexcept;
  ~Group();  ///< MPI_Finalize when it joined

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  /// Ranks on this machine (for a default thread count that does not oversubscribe).
  int local_size() const { return local_size_; }
  /// Whether MPI support was built in.
  static bool available();

  /// Adds the tallies of every rank; on return each rank holds the sum.
  void sum(solver::Tallies& tallies) const;
  /// Ends the whole job with this exit code after a failure on this rank; with one
  /// process it returns and the caller exits.
  void abort(int code) const;

 private:
  Group() = default;
  int rank_ = 0, size_ = 1, local_size_ = 1;
  bool joined_ = false;
};

}  // namespace qmcrad::apps
