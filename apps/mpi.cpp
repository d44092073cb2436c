#include "mpi.hpp"

#include "pcsd/core/error.hpp"

#include <mpi.h>

#include <cstdlib>

namespace pcsd::cli {
namespace {
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}
}  // namespace

Mpi::Mpi(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  MPI_Init(&argc, &argv);
  started_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Mpi::~Mpi() {
  if (started_) MPI_Finalize();
}

int Mpi::agree(int code, std::string& message, int& reporter) const {
  reporter = rank_;
  if (size_ == 1) return code;
  const int mine = code != 0 ? rank_ : size_;
  MPI_Allreduce(&mine, &reporter, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (reporter == size_) return 0;
  MPI_Bcast(&code, 1, MPI_INT, reporter, MPI_COMM_WORLD);
  int length = static_cast<int>(message.size());
  MPI_Bcast(&length, 1, MPI_INT, reporter, MPI_COMM_WORLD);
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, reporter, MPI_COMM_WORLD);
  return code;
}

void Mpi::broadcast(Cloud& cloud) const {
  if (size_ == 1) return;
  unsigned long long sizes[2] = {cloud.points.size(), cloud.normals.size()};
  MPI_Bcast(sizes, 2, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  cloud.points.resize(sizes[0]);
  cloud.normals.resize(sizes[1]);
  // Vec3 is three packed doubles; sent in pieces below 2³¹ values.
  auto send = [](Points& p) {
    constexpr std::size_t kPiece = std::size_t{1} << 28;
    for (std::size_t begin = 0; begin < p.size(); begin += kPiece) {
      const std::size_t n = std::min(kPiece, p.size() - begin);
      MPI_Bcast(p[begin].data(), static_cast<int>(3 * n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    }
  };
  send(cloud.points);
  send(cloud.normals);
}

void Mpi::gather(Points& points, const std::vector<char>& computed) const {
  if (size_ == 1) return;
  PCSD_CHECK(points.size() < (std::size_t{1} << 28), "an MPI run gathers fewer than 2^28 points");
  std::vector<int> index;
  std::vector<double> xyz;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (computed[i]) {
      index.push_back(static_cast<int>(i));
      xyz.insert(xyz.end(), {points[i].x(), points[i].y(), points[i].z()});
    }
  int count = static_cast<int>(index.size());
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < size_; ++r) offsets[static_cast<std::size_t>(r)] = total, total += counts[static_cast<std::size_t>(r)];
  std::vector<int> all_index(rank_ == 0 ? static_cast<std::size_t>(total) : 0);
  MPI_Gatherv(index.data(), count, MPI_INT, all_index.data(), counts.data(), offsets.data(), MPI_INT, 0, MPI_COMM_WORLD);
  for (int r = 0; r < size_; ++r) counts[static_cast<std::size_t>(r)] *= 3, offsets[static_cast<std::size_t>(r)] *= 3;
  std::vector<double> all_xyz(rank_ == 0 ? 3 * static_cast<std::size_t>(total) : 0);
  MPI_Gatherv(xyz.data(), 3 * count, MPI_DOUBLE, all_xyz.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
              MPI_COMM_WORLD);
  if (rank_ != 0) return;
  PCSD_CHECK(static_cast<std::size_t>(total) == points.size(), "every point is computed by exactly one rank");
  std::vector<char> seen(points.size(), 0);
  for (int k = 0; k < total; ++k) {
    const auto i = static_cast<std::size_t>(all_index[static_cast<std::size_t>(k)]);
    PCSD_CHECK(!seen[i], "a point was computed by two ranks");
    seen[i] = 1;
    points[i] = Vec3(all_xyz[3 * static_cast<std::size_t>(k)], all_xyz[3 * static_cast<std::size_t>(k) + 1],
                     all_xyz[3 * static_cast<std::size_t>(k) + 2]);
  }
}

}  // namespace pcsd::cli
