#pragma once
/// `mpirun -np N pcsd denoise …` (built with PCSD_WITH_MPI): rank 0 reads the input, plans the tiles and
/// sends every other rank only its tiles and the points they read; every rank runs its tiles (run_tiles)
/// and rank 0 gathers their points and writes the output. MPI is only started when an MPI launcher started
/// the process, so a plain `pcsd` run never touches it.
#include "pcsd/core/types.hpp"
#include "pcsd/pipeline/tiled.hpp"

#include <string>
#include <vector>

namespace pcsd::cli {

class Mpi {
 public:
  Mpi(int& argc, char**& argv);
  ~Mpi();
  Mpi(const Mpi&) = delete;
  Mpi& operator=(const Mpi&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// The exit code and error message of the lowest rank whose `code` is not 0, on every rank (0: every
  /// rank succeeded); `reporter` receives that rank, which alone prints the message.
  int agree(int code, std::string& message, int& reporter) const;
  /// Stops every rank (for a failure while ranks wait on each other's messages).
  [[noreturn]] void abort(int code) const;
  /// Rank 0 sends rank `to` its work, the cloud indices (ascending) of the points the work reads, and those
  /// points of `cloud`; that rank receives them with receive_work (its work then indexes `points`).
  void send_work(int to, const TileWork& work, const std::vector<Index>& index, const Cloud& cloud) const;
  void receive_work(TileWork& work, std::vector<Index>& index, Cloud& points) const;
  /// Every rank's `values` at their cloud indices `index` go into rank 0's `out` (the whole cloud's output),
  /// which checks that every point came exactly once.
  void gather(Points& out, const std::vector<Index>& index, const Points& values) const;

 private:
  bool started_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace pcsd::cli
