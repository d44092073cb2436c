#include "mpi.hpp"

#include "pcsd/core/error.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

namespace pcsd::cli {
namespace {
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

// MPI counts are ints: arrays go in pieces below 2³¹ values. Both sides know the length beforehand.
constexpr std::size_t kPiece = std::size_t{1} << 28;
constexpr int kTag = 9;

template <class T>
void send(const T* data, std::size_t n, MPI_Datatype type, int to) {
  for (std::size_t begin = 0; begin < n; begin += kPiece)
    MPI_Send(data + begin, static_cast<int>(std::min(kPiece, n - begin)), type, to, kTag, MPI_COMM_WORLD);
}
template <class T>
void receive(T* data, std::size_t n, MPI_Datatype type, int from) {
  for (std::size_t begin = 0; begin < n; begin += kPiece)
    MPI_Recv(data + begin, static_cast<int>(std::min(kPiece, n - begin)), type, from, kTag, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
}
// Vec3 is three packed doubles.
void send(const Points& p, int to) { send(reinterpret_cast<const double*>(p.data()), 3 * p.size(), MPI_DOUBLE, to); }
void receive(Points& p, int from) { receive(reinterpret_cast<double*>(p.data()), 3 * p.size(), MPI_DOUBLE, from); }

// Index lists of a tile each, as their lengths and then their concatenation.
void send(const std::vector<std::vector<Index>>& lists, int to) {
  std::vector<std::uint64_t> lengths;
  std::vector<Index> all;
  for (const auto& l : lists) lengths.push_back(l.size()), all.insert(all.end(), l.begin(), l.end());
  send(lengths.data(), lengths.size(), MPI_UINT64_T, to);
  send(all.data(), all.size(), MPI_UINT32_T, to);
}
void receive(std::vector<std::vector<Index>>& lists, std::size_t count, int from) {
  std::vector<std::uint64_t> lengths(count);
  receive(lengths.data(), count, MPI_UINT64_T, from);
  std::uint64_t total = 0;
  for (const auto n : lengths) total += n;
  std::vector<Index> all(total);
  receive(all.data(), all.size(), MPI_UINT32_T, from);
  lists.assign(count, {});
  std::size_t at = 0;
  for (std::size_t t = 0; t < count; ++t) {
    lists[t].assign(all.begin() + static_cast<std::ptrdiff_t>(at), all.begin() + static_cast<std::ptrdiff_t>(at + lengths[t]));
    at += lengths[t];
  }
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

void Mpi::abort(int code) const {
  if (started_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

void Mpi::send_work(int to, const TileWork& work, const std::vector<Index>& index, const Cloud& cloud) const {
  const double figures[3] = {work.sigma, work.spacing, work.subset_spacing};
  const std::uint64_t sizes[4] = {work.cloud_points, work.members.size(), index.size(), cloud.has_normals() ? 1u : 0u};
  send(figures, 3, MPI_DOUBLE, to);
  send(sizes, 4, MPI_UINT64_T, to);
  send(work.members, to);
  send(work.owned, to);
  send(index.data(), index.size(), MPI_UINT32_T, to);
  // The points go in pieces, so that rank 0 never holds a second copy of a rank's share.
  Points piece;
  auto send_points = [&](const Points& from) {
    for (std::size_t begin = 0; begin < index.size(); begin += kPiece / 4) {
      piece.clear();
      for (std::size_t k = begin; k < std::min(index.size(), begin + kPiece / 4); ++k) piece.push_back(from[index[k]]);
      send(piece, to);
    }
  };
  send_points(cloud.points);
  if (cloud.has_normals()) send_points(cloud.normals);
}

void Mpi::receive_work(TileWork& work, std::vector<Index>& index, Cloud& points) const {
  double figures[3];
  std::uint64_t sizes[4];
  receive(figures, 3, MPI_DOUBLE, 0);
  receive(sizes, 4, MPI_UINT64_T, 0);
  work.sigma = figures[0], work.spacing = figures[1], work.subset_spacing = figures[2];
  work.cloud_points = sizes[0];
  receive(work.members, sizes[1], 0);
  receive(work.owned, sizes[1], 0);
  index.resize(sizes[2]);
  receive(index.data(), index.size(), MPI_UINT32_T, 0);
  auto receive_points = [&](Points& into) {  // straight into place, in send_work's pieces
    into.resize(index.size());
    for (std::size_t begin = 0; begin < index.size(); begin += kPiece / 4)
      receive(reinterpret_cast<double*>(into.data() + begin), 3 * (std::min(index.size(), begin + kPiece / 4) - begin),
              MPI_DOUBLE, 0);
  };
  receive_points(points.points);
  points.normals.clear();
  if (sizes[3]) receive_points(points.normals);
}

void Mpi::gather(Points& out, const std::vector<Index>& index, const Points& values) const {
  PCSD_CHECK(index.size() == values.size(), "one cloud index per gathered point");
  if (rank_ != 0) {
    const std::uint64_t count = index.size();
    send(&count, 1, MPI_UINT64_T, 0);
    send(index.data(), index.size(), MPI_UINT32_T, 0);
    send(values, 0);
    return;
  }
  std::vector<char> seen(out.size(), 0);
  std::size_t placed = 0, twice = 0;
  auto place = [&](const std::vector<Index>& at, const Points& v) {
    for (std::size_t k = 0; k < at.size(); ++k) {
      if (at[k] >= out.size() || seen[at[k]]) {
        ++twice;
        continue;
      }
      seen[at[k]] = 1, ++placed;
      out[at[k]] = v[k];
    }
  };
  place(index, values);
  for (int r = 1; r < size_; ++r) {
    std::uint64_t count = 0;
    receive(&count, 1, MPI_UINT64_T, r);
    std::vector<Index> at(count);
    Points v(count);
    receive(at.data(), at.size(), MPI_UINT32_T, r);
    receive(v, r);
    place(at, v);
  }
  // Checked once every rank's points are in, so that no rank is left waiting on a send.
  PCSD_CHECK(twice == 0, "a point was computed by two ranks");
  PCSD_CHECK(placed == out.size(), "every point is computed by exactly one rank");
}

}  // namespace pcsd::cli
