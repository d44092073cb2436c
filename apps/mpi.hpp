#pragma once
/// `mpirun -np N pcsd denoise …` (built with PCSD_WITH_MPI): rank 0 reads the input and writes the output;
/// every rank runs its share of the tiles (denoise_tiled) and rank 0 gathers their points. MPI is only
/// started when an MPI launcher started the process, so a plain `pcsd` run never touches it.
#include "pcsd/core/types.hpp"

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
  /// Rank 0's cloud on every rank.
  void broadcast(Cloud& cloud) const;
  /// Rank 0 receives every rank's points where `computed` is 1; the other ranks send theirs.
  void gather(Points& points, const std::vector<char>& computed) const;

 private:
  bool started_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace pcsd::cli
