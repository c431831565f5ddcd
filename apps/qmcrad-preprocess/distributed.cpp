#include "distributed.hpp"

#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

#ifdef QMCRAD_HAVE_MPI
// Open MPI's handles (MPI_COMM_WORLD, MPI_UINT64_T, ...) are macros with C casts.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wcast-qual"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#include <mpi.h>
#endif

namespace qmcrad::apps {

namespace {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

#ifdef QMCRAD_HAVE_MPI
// A tally as two 64-bit words (low, high): the sum with carry.
void add_tallies(void* in, void* inout, int* len, MPI_Datatype*) {
  const auto* a = static_cast<const std::uint64_t*>(in);
  auto* b = static_cast<std::uint64_t*>(inout);
  for (int k = 0; k < *len; ++k) {
    const std::uint64_t lo = a[2 * k] + b[2 * k];
    b[2 * k + 1] += a[2 * k + 1] + (lo < b[2 * k] ? 1 : 0);
    b[2 * k] = lo;
  }
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}
#endif

}  // namespace

bool Group::available() {
#ifdef QMCRAD_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Group Group::join([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
  Group g;
#ifdef QMCRAD_HAVE_MPI
  if (launched_by_mpi()) {
    int provided = 0;
    check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    g.joined_ = true;
    check(MPI_Comm_rank(MPI_COMM_WORLD, &g.rank_), "MPI_Comm_rank");
    check(MPI_Comm_size(MPI_COMM_WORLD, &g.size_), "MPI_Comm_size");
    MPI_Comm local;
    check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &local), "MPI_Comm_split_type");
    check(MPI_Comm_size(local, &g.local_size_), "MPI_Comm_size");
    MPI_Comm_free(&local);
  }
#else
  if (launched_by_mpi() && std::getenv("OMPI_COMM_WORLD_SIZE") && std::atoi(std::getenv("OMPI_COMM_WORLD_SIZE")) > 1)
    throw std::runtime_error("started by mpirun, but this qmcrad-preprocess was built without MPI (QMCRAD_MPI)");
#endif
  return g;
}

Group::Group(Group&& o) noexcept : rank_(o.rank_), size_(o.size_), local_size_(o.local_size_), joined_(o.joined_) {
  o.joined_ = false;
}

Group::~Group() {
#ifdef QMCRAD_HAVE_MPI
  if (joined_) MPI_Finalize();
#endif
}

void Group::sum([[maybe_unused]] solver::Tallies& t) const {
#ifdef QMCRAD_HAVE_MPI
  if (size_ == 1) return;
  // Every tally in one buffer of (low, high) words.
  std::vector<std::uint64_t> words;
  words.reserve(2 * (3 * (t.incoming.size() + t.basis.size()) + 12));
  auto put = [&](const solver::Tally& v) {
    words.push_back(v.low());
    words.push_back(v.high());
  };
  for (const auto* tallies : {&t.incoming, &t.basis})  // a sky basis's too (daylight coefficients)
    for (const auto& s : *tallies)
      for (const auto v : s) put(v);
  for (const auto* a : {&t.emitted, &t.absorbed, &t.escaped, &t.truncated})
    for (const auto v : *a) put(v);
  MPI_Datatype tally;
  check(MPI_Type_contiguous(2, MPI_UINT64_T, &tally), "MPI_Type_contiguous");
  check(MPI_Type_commit(&tally), "MPI_Type_commit");
  MPI_Op add;
  check(MPI_Op_create(&add_tallies, 1, &add), "MPI_Op_create");
  if (words.size() / 2 > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error(std::to_string(words.size() / 2) +
                             " tallies to sum: more than one MPI_Allreduce takes (2^31 - 1): fewer elements or sky patches");
  const auto count = static_cast<int>(words.size() / 2);
  check(MPI_Allreduce(MPI_IN_PLACE, words.data(), count, tally, add, MPI_COMM_WORLD), "MPI_Allreduce (tallies)");
  MPI_Op_free(&add);
  MPI_Type_free(&tally);
  std::size_t k = 0;
  auto get = [&]() {
    const solver::Tally v = solver::Tally::from_words(words[k], words[k + 1]);
    k += 2;
    return v;
  };
  for (auto* tallies : {&t.incoming, &t.basis})
    for (auto& s : *tallies)
      for (auto& v : s) v = get();
  for (auto* a : {&t.emitted, &t.absorbed, &t.escaped, &t.truncated})
    for (auto& v : *a) v = get();
  std::uint64_t counts[3] = {t.paths, t.rays, t.back_face_hits};
  check(MPI_Allreduce(MPI_IN_PLACE, counts, 3, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce (counts)");
  t.paths = counts[0];
  t.rays = counts[1];
  t.back_face_hits = counts[2];
#endif
}

void Group::abort([[maybe_unused]] int code) const {
#ifdef QMCRAD_HAVE_MPI
  if (joined_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
}

}  // namespace qmcrad::apps

#ifdef QMCRAD_HAVE_MPI
#pragma GCC diagnostic pop
#endif
