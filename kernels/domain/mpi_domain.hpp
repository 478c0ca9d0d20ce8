#pragma once
// The MPI domain (SPHFRAC_MPI builds): the interface of SerialDomain over many processes.
//  - Partition: Zoltan's recursive coordinate bisection (RCB) of the initial particles
//    gives every process a box; the boxes tile space (the outer faces are moved to
//    infinity), half-open [lo, hi), so every point has exactly one owner. RCB, not HSFC
//    (2-7x the ghosts in 3-D) or RIB (as good, but its parts are not axis-aligned boxes):
//    sphfrac-partition, perf/RESULTS_MPI.md.
//  - Migration, at every neighbour rebuild: an owned particle whose position lies in
//    another box moves there with every field flagged field_migrated.
//  - Ghosts, at every rebuild: each owned particle within `reach` (the neighbour search's
//    cell size, support + skin) of the bounding box of another process's owned particles
//    is sent there (tighter than its RCB box, which reaches to the cut or to infinity;
//    only the processes whose bounds lie within reach of this one's are tested, per
//    particle), with every field_halo field; between rebuilds exchange_halo() refreshes
//    only the fields the last stage changed (field_halo_drifted, ...) before the next
//    stage reads them. Messages are staged through
//    host memory (Debian's OpenMPI is not CUDA-aware): pack on the device, one copy to the
//    host, MPI, one copy back, unpack; built with SPHFRAC_MPI_DEVICE_BUFFERS (CMake option
//    of that name, for a CUDA-aware MPI), MPI reads and writes the device buffers.
//  - Reductions: MPI_Allreduce (min and max are exact; the history's sums are fixed-point
//    integers, stages/measurements.hpp), so results do not depend on the rank count.
//  - Re-balancing: at a neighbour rebuild, when the most work one process owns over the
//    mean passes a threshold (set_rebalance_imbalance), Zoltan cuts new boxes from the
//    particles where they are now, and they migrate to them.
//  - Work: a particle count, or with particles of several h (refinement zones) and
//    weigh_by_listed_pairs, each particle's WorkWeight (finer particles list more pairs).
// Periodic axes are refused.
#include <mpi.h>
#include <zoltan.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/axis_extent.hpp"
#include "core/row_block.hpp"
#include "domain/id_block.hpp"
#include "domain/packed_rows.hpp"
#include "domain/serial_domain.hpp"

namespace sphfrac {

template <class T>
MPI_Datatype mpi_datatype();
template <>
inline MPI_Datatype mpi_datatype<double>() { return MPI_DOUBLE; }
template <>
inline MPI_Datatype mpi_datatype<int>() { return MPI_INT; }
template <>
inline MPI_Datatype mpi_datatype<long>() { return MPI_LONG; }
template <>
inline MPI_Datatype mpi_datatype<long long>() { return MPI_LONG_LONG; }

// Throws on an MPI or Zoltan error code, naming the call.
inline void check_mpi(int code, const char* call) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + call + " failed with code " + std::to_string(code));
}
inline void check_zoltan(int code, const char* call) {
  if (code != ZOLTAN_OK && code != ZOLTAN_WARN)
    throw std::runtime_error(std::string("Zoltan: ") + call + " failed with code " + std::to_string(code));
}

// On every process of comm, the message of the lowest-ranked process that has one ("" if
// none): what stops all processes alike when only some found a reason to.
inline std::string lowest_ranked_message(MPI_Comm comm, bool has, const std::string& message) {
  int rank = 0, ranks = 1;
  check_mpi(MPI_Comm_rank(comm, &rank), "MPI_Comm_rank");
  check_mpi(MPI_Comm_size(comm, &ranks), "MPI_Comm_size");
  const int mine = has ? rank : ranks;
  int sender = ranks;
  check_mpi(MPI_Allreduce(&mine, &sender, 1, MPI_INT, MPI_MIN, comm), "MPI_Allreduce");
  if (sender == ranks) return "";
  int length = static_cast<int>(message.size());
  check_mpi(MPI_Bcast(&length, 1, MPI_INT, sender, comm), "MPI_Bcast");
  std::string text = rank == sender ? message : std::string(static_cast<size_t>(length), '\0');
  check_mpi(MPI_Bcast(text.data(), length, MPI_CHAR, sender, comm), "MPI_Bcast");
  return text;
}

// Rows of one message plan: rows(k) for k in [offset[r], offset[r + 1]) go to rank r.
struct MessagePlan {
  std::vector<int> offset;  // ranks + 1
  int count(int r) const { return offset[r + 1] - offset[r]; }
  int total() const { return offset.back(); }
};

template <class ExecSpace, int Dim>
class MpiDomain {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using ParticlesT = Particles<memory_space, Dim>;
  using HostParticles = Particles<Kokkos::HostSpace, Dim>;
  using Boxes = Kokkos::View<double* [2 * Dim], memory_space>;  // per rank lo[Dim], hi[Dim]
  // Message buffers, one packed row per particle; LayoutRight on every backend so that a
  // rank's rows are one contiguous block of the host mirror.
  using Buffer = Kokkos::View<double**, Kokkos::LayoutRight, memory_space>;
  using HostBuffer = typename Buffer::HostMirror;
  // A buffer's leading doubles seen as rows of another width (a halo exchange of fewer fields).
  using Rows = Kokkos::View<double**, Kokkos::LayoutRight, memory_space, Kokkos::MemoryUnmanaged>;
  using HostRows = Kokkos::View<double**, Kokkos::LayoutRight, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>;
#ifdef SPHFRAC_MPI_DEVICE_BUFFERS
  static constexpr bool mpi_on_device_buffers = true;
#else
  static constexpr bool mpi_on_device_buffers = false;
#endif
  using HostTable = sphfrac::HostTable;
  using Regrouped = sphfrac::Regrouped<Dim>;  // rows regrouped over the processes (regroup_rows)
  using IdBlock = sphfrac::IdBlock<Dim>;

  explicit MpiDomain(MPI_Comm comm = MPI_COMM_WORLD) : comm_(comm) {
    check_mpi(MPI_Comm_rank(comm_, &rank_), "MPI_Comm_rank");
    check_mpi(MPI_Comm_size(comm_, &ranks_), "MPI_Comm_size");
  }

  // The box no particle may leave (a blow-up bound, the same on every rank) and the
  // periodic axes, which this domain does not support yet.
  void reset(const DomainBounds<Dim>& box, const Periodicity& periodicity) {
    if (periodicity.any())
      throw std::invalid_argument("domain: periodic axes are not supported by the MPI domain yet; run them on one process");
    box_ = box;
  }
  const DomainBounds<Dim>& local_box() const { return box_; }
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  MPI_Comm comm() const { return comm_; }
  int ghosts() const { return ghost_recv_.total(); }
  // Particles that arrived here from other processes since the start.
  long long arrivals() const { return arrivals_; }
  // Re-partition at a neighbour rebuild when (most owned by one process) / (mean owned)
  // exceeds `ratio` (>= 1; infinity: never). The results do not depend on it, the speed does.
  void set_rebalance_imbalance(double ratio) {
    if (!(ratio >= 1.0)) throw std::invalid_argument("domain: the re-balancing imbalance must be >= 1");
    rebalance_imbalance_ = ratio;
  }
  // How often the boxes were cut again since the start.
  int rebalances() const { return rebalances_; }
  // What the halo exchanges of this process cost so far: their number, the ghost rows and
  // bytes it sent,
  // and their wall time in three parts: packing with the copy to the host (the copy waits
  // for the pack kernel), MPI (posting to the last completion), and the copy back with the
  // unpack kernel. Host backends run kernels synchronously, so there the parts are the
  // work itself; on a GPU the unpack is queued, not waited for, and lands in the next kernel.
  struct HaloCost {
    long long exchanges = 0, rows_sent = 0;
    double bytes_sent = 0.0, pack_seconds = 0.0, mpi_seconds = 0.0, unpack_seconds = 0.0;
    double seconds() const { return pack_seconds + mpi_seconds + unpack_seconds; }
  };
  const HaloCost& halo_cost() const { return *halo_cost_; }
  // No periodic images: every row is unshifted.
  ImageCodes<memory_space, Dim> image_codes() const { return {{}, 0, 0}; }

  // A particle's share of a step's work against a background particle's (h_max): a third
  // is the particle pass, two thirds the pair passes (perf/RESULTS.md: the three stages
  // take about a third each), which go as the pairs it lists, the neighbours within
  // kappa h + skin counted in its own spacing (proportional to h):
  // ((kappa + skin/h) / (kappa + skin/h_max))^Dim. Measured on the 0.25 mm tips in 1 mm
  // (docs/refinement.md): 24.8 pairs at h_max/4, 19.6 at h_max; the model 1.31x, listed 1.27x.
  struct WorkWeight {
    double kappa = 0.0, skin_m = 0.0, h_max = 0.0;  // h_max 0: every particle 1 (one h)
    KOKKOS_INLINE_FUNCTION double operator()(double h) const {
      if (h_max == 0.0) return 1.0;
      const double ratio = (kappa + skin_m / h) / (kappa + skin_m / h_max);
      double pairs = ratio;
      for (int d = 1; d < Dim; ++d) pairs *= ratio;
      return (1.0 + 2.0 * pairs) / 3.0;
    }
  };
  // Partitions and re-balancing weigh particles by WorkWeight when their h differ (kappa:
  // the kernel's support / h; the neighbour list's skin); with one h they stay unweighted,
  // as without this call.
  void weigh_by_listed_pairs(double kappa, double skin_m) { work_ = {kappa, skin_m, 0.0}; }
  const WorkWeight& work_weight() const { return work_; }

  // Zoltan RCB of the particles every process holds a different part of: rows [0, n) of
  // `positions` (n x Dim, host) with their distinct `ids` (and their smoothing lengths `h`,
  // which weigh them after weigh_by_listed_pairs; every process passes them, or none).
  // Rows then go to owner(x).
  template <class Positions>
  void partition_distributed(const Positions& positions, const std::vector<int>& ids,
                             const std::vector<double>* h = nullptr) {
    std::vector<double> coords;
    for (size_t i = 0; i < ids.size(); ++i)
      for (int d = 0; d < Dim; ++d) coords.push_back(positions(i, d));
    std::vector<float> weights;
    work_.h_max = 0.0;
    if (work_.kappa > 0.0 && h) {  // the same on every process
      const double inf = std::numeric_limits<double>::infinity();
      const double h_min = global_min(h->empty() ? inf : *std::min_element(h->begin(), h->end()));
      const double h_max = global_max(h->empty() ? -inf : *std::max_element(h->begin(), h->end()));
      if (h_min < h_max) {
        work_.h_max = h_max;
        for (const double hi : *h) weights.push_back(static_cast<float>(work_(hi)));
      }
    }
    rcb_boxes(coords, ids, weights);
    migrated_before_ = false;  // the next migration may send anywhere
  }

  // This process's share (in id order) of the particles every process holds a different
  // part of (e.g. its block of the specimen's ids): Zoltan RCB of all parts at `where`
  // (n x Dim, host: their positions, or a restart's positions of the last build), then
  // each row to the owner of its point, with the fields flagged Required and its `extra`
  // columns (Regrouped).
  template <unsigned Required, class Positions>
  Regrouped partition_at(const HostParticles& part, const Positions& where, const HostTable& extra) {
    const std::vector<double> h(part.h.data(), part.h.data() + part.n_owned);
    partition_distributed(where, std::vector<int>(part.id.data(), part.id.data() + part.n_owned), &h);
    return regroup_rows<Required>(part, extra, [&](int i) {
      double x[Dim];
      for (int d = 0; d < Dim; ++d) x[d] = where(i, d);
      return owner(x);
    });
  }
  // The same by the particles' positions, every field.
  HostParticles partition(const HostParticles& part) { return partition_at<0>(part, part.x, HostTable()).rows; }
  // The same for particles every process holds alike: each passes its block of rows.
  HostParticles partition_shared(const HostParticles& all) {
    const RowBlock block = row_block(all.n_owned, rank_, ranks_);
    HostParticles part(static_cast<int>(block.count));
    for (int k = 0; k < part.n_owned; ++k) copy_row_of<0>(part, all, k, static_cast<int>(block.first) + k);
    return partition(part);
  }

  // The rank whose box holds x (after a partition; the boxes tile space).
  int owner(const double* x) const {
    for (int r = 0; r < ranks_; ++r) {
      bool inside = true;
      for (int d = 0; d < Dim; ++d) inside = inside && x[d] >= host_boxes_[r][d] && x[d] < host_boxes_[r][Dim + d];
      if (inside) return r;
    }
    return -1;
  }

  // At a neighbour rebuild: drops the ghost rows, moves the owned particles that left this
  // process's box to their new owners (after new boxes, if the load drifted), then sends
  // copies of the owned particles within `reach` of another process's owned particles'
  // bounds there and fills the ghost rows (every halo field).
  void update_ghosts(ParticlesT& p, double reach) {
    if (static_cast<int>(boxes_.extent(0)) != ranks_)
      throw std::logic_error("MPI domain: partition() must run before the first neighbour build");
    p.n_total = p.n_owned;
    near_ranks_ = ranks_near(host_boxes_, reach);
    migrate(p);
    if (std::isfinite(rebalance_imbalance_) && imbalance(p) > rebalance_imbalance_) {
      rebalance(p);
      near_ranks_ = ranks_near(host_boxes_, reach);
      migrate(p);
    }
    gather_owned_bounds(p);
    ghost_ranks_ = ranks_near(host_owned_bounds_, reach);
    make_ghost_plan(p, reach);
    const int rows = p.n_owned + ghost_recv_.total();
    if (rows > p.capacity()) p = with_capacity(p, headroom(rows));
    p.n_total = rows;
    exchange_halo(p);
  }

  // Brings every ghost row's fields flagged Fields (all halo fields, or the set a stage
  // changed: field_halo_drifted, ...) up to date with its owner: rows of just those
  // fields, packed one after another at the start of the halo buffers.
  template <unsigned Fields = field_halo>
  void exchange_halo(const ParticlesT& p) const {
    if (p.n_total - p.n_owned != ghost_recv_.total())
      throw std::logic_error("MPI domain: the particles have " + std::to_string(p.n_total - p.n_owned) +
                             " ghost rows, the halo plan " + std::to_string(ghost_recv_.total()));
    if (ranks_ == 1) return;
    Kokkos::Timer timer;
    const int width = packed_row_width(p, Fields);
    const int sent = ghost_send_.total(), received = ghost_recv_.total();
    const Rows send(halo_send_.data(), sent, width), recv(halo_recv_.data(), received, width);
    const auto rows = ghost_rows_;
    Kokkos::parallel_for(
        "sphfrac::domain::mpi::pack_halo", Kokkos::RangePolicy<ExecSpace>(0, sent),
        KOKKOS_LAMBDA(int s) { pack_row<Fields>(p, rows(s), send, s); });
    halo_cost_->pack_seconds += timer.seconds();
    exchange(ghost_send_, ghost_recv_, send, HostRows(halo_send_host_.data(), sent, width),
             HostRows(halo_recv_host_.data(), received, width), recv, halo_cost_.get());
    timer.reset();
    const int first = p.n_owned;
    Kokkos::parallel_for(
        "sphfrac::domain::mpi::unpack_halo", Kokkos::RangePolicy<ExecSpace>(0, received),
        KOKKOS_LAMBDA(int g) { unpack_row<Fields>(p, first + g, recv, g); });
    halo_cost_->unpack_seconds += timer.seconds();
    halo_cost_->exchanges += 1;
    halo_cost_->rows_sent += sent;
    halo_cost_->bytes_sent += static_cast<double>(sent) * width * sizeof(double);
  }

  template <class T>
  T global_min(T local) const {
    return all_reduce(local, MPI_MIN);
  }
  template <class T>
  T global_max(T local) const {
    return all_reduce(local, MPI_MAX);
  }
  template <class T>
  T global_sum(T local) const {
    return all_reduce(local, MPI_SUM);
  }
  // Every process's value, in rank order, on every process.
  template <class T>
  std::vector<T> all_gathered(T local) const {
    std::vector<T> all(static_cast<size_t>(ranks_));
    check_mpi(MPI_Allgather(&local, 1, mpi_datatype<T>(), all.data(), 1, mpi_datatype<T>(), comm_), "MPI_Allgather");
    return all;
  }
  // On every process, the message of the lowest rank that has one (`has`); "" if none has.
  std::string first_message(bool has, const std::string& message) const {
    return lowest_ranked_message(comm_, has, message);
  }

  // The owned rows of every process regrouped: row i goes to rank destination(i), which
  // gets its rows sorted by id, with the fields whose flags include Required (the others
  // keep their initial values) and their rows of `extra` (columns that travel beside them;
  // none if it has no rows).
  template <unsigned Required, class Destination>
  Regrouped regroup_rows(const HostParticles& local, const HostTable& extra, const Destination& destination) const {
    const int fields = packed_row_width(local, Required);
    const int columns = extra.extent(0) > 0 ? static_cast<int>(extra.extent(1)) : 0;
    const int width = fields + columns;
    const int n = local.n_owned;
    if (columns > 0 && static_cast<int>(extra.extent(0)) != n)
      throw std::logic_error("MPI domain: the extra columns have " + std::to_string(extra.extent(0)) +
                             " rows for " + std::to_string(n) + " particles");
    std::vector<int> destination_of(n), send_rows(ranks_, 0), recv_rows(ranks_);
    for (int i = 0; i < n; ++i) ++send_rows[destination_of[i] = destination(i)];
    check_mpi(MPI_Alltoall(send_rows.data(), 1, MPI_INT, recv_rows.data(), 1, MPI_INT, comm_), "MPI_Alltoall");
    std::vector<int> send_counts(ranks_), send_offsets(ranks_ + 1, 0), recv_counts(ranks_), recv_offsets(ranks_ + 1, 0);
    for (int r = 0; r < ranks_; ++r) {
      send_counts[r] = send_rows[r] * width, recv_counts[r] = recv_rows[r] * width;
      send_offsets[r + 1] = send_offsets[r] + send_counts[r], recv_offsets[r + 1] = recv_offsets[r] + recv_counts[r];
    }
    HostTable packed("domain::regroup_send", n, width);
    std::vector<int> next_row(ranks_, 0);  // rank r's rows follow those of the ranks before it
    for (int r = 1; r < ranks_; ++r) next_row[r] = next_row[r - 1] + send_rows[r - 1];
    for (int i = 0; i < n; ++i) {
      const int row = next_row[destination_of[i]]++;
      pack_row<Required>(local, i, packed, row);
      for (int c = 0; c < columns; ++c) packed(row, fields + c) = extra(i, c);
    }
    const int total_rows = std::accumulate(recv_rows.begin(), recv_rows.end(), 0);
    HostTable received("domain::regrouped", total_rows, width);
    check_mpi(MPI_Alltoallv(packed.data(), send_counts.data(), send_offsets.data(), MPI_DOUBLE, received.data(),
                            recv_counts.data(), recv_offsets.data(), MPI_DOUBLE, comm_),
              "MPI_Alltoallv");
    HostParticles unsorted(total_rows);
    for (int i = 0; i < total_rows; ++i) unpack_row<Required>(unsorted, i, received, i);
    return sorted_by_id<Required>(unsorted, received, fields);  // the columns after the fields
  }
  // The same without extra columns, by the destination of each row's id.
  template <unsigned Required, class Destination>
  HostParticles regroup_by_id(const HostParticles& local, const Destination& destination_of_id) const {
    return regroup_rows<Required>(local, HostTable(), [&](int i) { return destination_of_id(local.id(i)); }).rows;
  }

  // The owned rows of every process on `root`, sorted by id; other processes get none.
  template <unsigned Required>
  HostParticles gather_by_id(const HostParticles& local, int root = 0) const {
    return regroup_by_id<Required>(local, [root](int) { return root; });
  }

  // This process's block of the ids of every process's owned rows, for the files
  // (id_block.hpp); `extra` travels beside the rows.
  template <unsigned Required>
  IdBlock id_block(const HostParticles& local, const HostTable& extra = HostTable()) const {
    IdBlock block;
    block.total = global_sum(static_cast<long long>(local.n_owned));
    const long long total = block.total;
    check_ids_below(local, total, "MPI domain");
    Regrouped regrouped =
        regroup_rows<Required>(local, extra, [&](int i) { return part_holding(local.id(i), total, ranks_); });
    block.rows = std::move(regrouped.rows);
    block.extra = std::move(regrouped.extra);
    block.first = row_block(total, rank_, ranks_).first;
    check_id_block(block, "MPI domain: process " + std::to_string(rank_));
    return block;
  }

  // The steps below are public only because nvcc rejects extended (KOKKOS_LAMBDA) lambdas
  // in private or protected member functions; not an interface.

  // The rank whose box holds x (the half-open boxes tile space: exactly one).
  KOKKOS_INLINE_FUNCTION static int owner_of(const Boxes& boxes, const double* x) {
    const int n = static_cast<int>(boxes.extent(0));
    for (int r = 0; r < n; ++r) {
      bool inside = true;
      for (int d = 0; d < Dim; ++d) inside = inside && x[d] >= boxes(r, d) && x[d] < boxes(r, Dim + d);
      if (inside) return r;
    }
    return -1;
  }
  // Whether the closed box r of `bounds` comes within `reach` of x along every axis.
  KOKKOS_INLINE_FUNCTION static bool near_bounds(const Boxes& bounds, int r, const double* x, double reach) {
    for (int d = 0; d < Dim; ++d)
      if (x[d] + reach < bounds(r, d) || x[d] - reach > bounds(r, Dim + d)) return false;
    return true;
  }

  // Rows [0, n) for which wanted(row, rank) holds, for each of the `candidates` ranks (the
  // others get none), grouped by rank (rows increasing within a rank), into `rows`;
  // returns the plan's offsets.
  template <class Wanted>
  MessagePlan plan_rows(int n, const Wanted& wanted, Kokkos::View<int*, memory_space>& rows,
                        const std::vector<int>& candidates) const {
    std::vector<int> counts(ranks_, 0);
    for (const int r : candidates) {
      Kokkos::parallel_reduce(
          "sphfrac::domain::mpi::count_rows", Kokkos::RangePolicy<ExecSpace>(0, n),
          KOKKOS_LAMBDA(int i, int& c) { c += wanted(i, r) ? 1 : 0; }, counts[r]);
    }
    MessagePlan plan;
    plan.offset.assign(ranks_ + 1, 0);
    for (int r = 0; r < ranks_; ++r) plan.offset[r + 1] = plan.offset[r] + counts[r];
    if (static_cast<int>(rows.extent(0)) < plan.total())
      rows = Kokkos::View<int*, memory_space>("domain::plan_rows", headroom(plan.total()));
    const auto out = rows;
    for (int r = 0; r < ranks_; ++r) {
      if (counts[r] == 0) continue;
      const int base = plan.offset[r];
      Kokkos::parallel_scan(
          "sphfrac::domain::mpi::list_rows", Kokkos::RangePolicy<ExecSpace>(0, n),
          KOKKOS_LAMBDA(int i, int& partial, bool final) {
            if (!wanted(i, r)) return;
            if (final) out(base + partial) = i;
            ++partial;
          });
    }
    return plan;
  }

  // The receive side of a plan: how many rows each rank sends here.
  MessagePlan receive_plan(const MessagePlan& send) const {
    std::vector<int> out(ranks_), in(ranks_);
    for (int r = 0; r < ranks_; ++r) out[r] = send.count(r);
    check_mpi(MPI_Alltoall(out.data(), 1, MPI_INT, in.data(), 1, MPI_INT, comm_), "MPI_Alltoall");
    MessagePlan recv;
    recv.offset.assign(ranks_ + 1, 0);
    for (int r = 0; r < ranks_; ++r) recv.offset[r + 1] = recv.offset[r] + in[r];
    return recv;
  }

  // Sends the packed rows of `send` (device) to their ranks and receives into `recv`
  // (device): through the host mirrors (staging_for), or MPI on the device buffers
  // themselves (mpi_on_device_buffers). `cost`, if given, gets the copy out (or the wait
  // for the pack kernel) as packing, MPI, and the copy in as unpacking.
  void exchange(const MessagePlan& send_plan, const MessagePlan& recv_plan, const Rows& send,
                const HostRows& send_host, const HostRows& recv_host, const Rows& recv,
                HaloCost* cost = nullptr) const {
    Kokkos::Timer timer;
    const auto lap = [&](double HaloCost::*part) {
      if (cost) cost->*part += timer.seconds();
      timer.reset();
    };
    const size_t width = send.extent(1);
    if constexpr (mpi_on_device_buffers) {
      ExecSpace().fence();  // MPI reads the packed rows: the pack kernel must have finished
      lap(&HaloCost::pack_seconds);
      send_and_receive(send_plan, recv_plan, send.data(), recv.data(), width);
      lap(&HaloCost::mpi_seconds);
    } else {
      Kokkos::deep_copy(send_host, send);
      lap(&HaloCost::pack_seconds);
      send_and_receive(send_plan, recv_plan, send_host.data(), recv_host.data(), width);
      lap(&HaloCost::mpi_seconds);
      Kokkos::deep_copy(recv, recv_host);
      lap(&HaloCost::unpack_seconds);
    }
  }
  // The host mirror an exchange stages `buffer` through (none when MPI reads the device).
  static HostBuffer staging_for(const Buffer& buffer) {
    if constexpr (mpi_on_device_buffers) return HostBuffer();
    else return Kokkos::create_mirror_view(buffer);
  }
  // The MPI part of an exchange: rows of `width` doubles from `send` to `recv`.
  void send_and_receive(const MessagePlan& send_plan, const MessagePlan& recv_plan, double* send, double* recv,
                        size_t width) const {
    std::vector<MPI_Request> requests;
    // One request per rank with rows in the plan: receives first, then sends.
    auto post = [&](const MessagePlan& plan, double* rows, bool sending) {
      for (int r = 0; r < ranks_; ++r) {
        if (plan.count(r) == 0) continue;
        requests.emplace_back();
        double* first = rows + plan.offset[r] * width;
        const int doubles = static_cast<int>(plan.count(r) * width);
        check_mpi(sending ? MPI_Isend(first, doubles, MPI_DOUBLE, r, 0, comm_, &requests.back())
                          : MPI_Irecv(first, doubles, MPI_DOUBLE, r, 0, comm_, &requests.back()),
                  sending ? "MPI_Isend" : "MPI_Irecv");
      }
    };
    post(recv_plan, recv, false);
    post(send_plan, send, true);
    check_mpi(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  }

  // Owned particles outside this process's box go to the rank whose box holds them, with
  // every migrated field; the rows are reallocated only when some particle moves.
  void migrate(ParticlesT& p) {
    if (ranks_ == 1) return;
    const Boxes boxes = boxes_;
    const int me = rank_;
    const auto x = p.x;
    const auto destination = KOKKOS_LAMBDA(int i) {
      double xi[Dim];
      for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
      const int owner = owner_of(boxes, xi);
      return owner < 0 ? me : owner;
    };
    // After the first build a particle moves less than half the skin between two builds,
    // so it can only enter a box within reach of this one; the first build (a restart, a
    // share not cut by these boxes) may send anywhere.
    const std::vector<int> candidates = migrated_before_ ? near_ranks_ : other_ranks();
    migrated_before_ = true;
    const MessagePlan send_plan =
        plan_rows(p.n_owned, KOKKOS_LAMBDA(int i, int r) { return destination(i) == r; }, migrate_rows_, candidates);
    int leaving = 0;
    Kokkos::parallel_reduce(
        "sphfrac::domain::mpi::count_leaving", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned),
        KOKKOS_LAMBDA(int i, int& c) { c += destination(i) != me ? 1 : 0; }, leaving);
    if (leaving != send_plan.total())
      throw std::logic_error("MPI domain: " + std::to_string(leaving - send_plan.total()) +
                             " particles moved beyond the boxes next to process " + std::to_string(rank_) +
                             " between two neighbour builds");
    const MessagePlan recv_plan = receive_plan(send_plan);
    if (global_sum(send_plan.total()) == 0) return;
    const int width = packed_row_width(p, field_migrated);
    Buffer send("domain::migrate_send", send_plan.total(), width), recv("domain::migrate_recv", recv_plan.total(), width);
    const auto rows = migrate_rows_;
    const ParticlesT old = p;
    Kokkos::parallel_for(
        "sphfrac::domain::mpi::pack_migrants", Kokkos::RangePolicy<ExecSpace>(0, send_plan.total()),
        KOKKOS_LAMBDA(int s) { pack_row<field_migrated>(old, rows(s), send, s); });
    exchange(send_plan, recv_plan, send, staging_for(send), staging_for(recv), recv);
    // The particles that stay keep their order; the arrivals follow in rank order.
    const int staying = p.n_owned - send_plan.total(), arriving = recv_plan.total();
    Kokkos::View<int*, memory_space> kept("domain::kept_rows", staying);
    Kokkos::parallel_scan(
        "sphfrac::domain::mpi::kept_rows", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned),
        KOKKOS_LAMBDA(int i, int& partial, bool final) {
          if (destination(i) != me) return;
          if (final) kept(partial) = i;
          ++partial;
        });
    ParticlesT moved(headroom(staying + arriving));
    moved.n_owned = moved.n_total = staying + arriving;
    Kokkos::parallel_for(
        "sphfrac::domain::mpi::keep_rows", Kokkos::RangePolicy<ExecSpace>(0, staying),
        KOKKOS_LAMBDA(int k) { copy_row_of<field_migrated>(moved, old, k, kept(k)); });
    Kokkos::parallel_for(
        "sphfrac::domain::mpi::unpack_migrants", Kokkos::RangePolicy<ExecSpace>(0, arriving),
        KOKKOS_LAMBDA(int g) { unpack_row<field_migrated>(moved, staying + g, recv, g); });
    p = moved;
    arrivals_ += arriving;
  }

  // The ghost plan: every owned particle within reach of another process's owned bounds
  // goes there (a particle within reach of one of its particles is).
  void make_ghost_plan(const ParticlesT& p, double reach) {
    const Boxes bounds = owned_bounds_;
    const auto x = p.x;
    ghost_send_ = plan_rows(
        p.n_owned,
        KOKKOS_LAMBDA(int i, int r) {
          double xi[Dim];
          for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
          return near_bounds(bounds, r, xi, reach);
        },
        ghost_rows_, ghost_ranks_);
    ghost_recv_ = receive_plan(ghost_send_);
    const int width = packed_row_width(p, field_halo);
    if (static_cast<int>(halo_send_.extent(0)) < ghost_send_.total() || static_cast<int>(halo_send_.extent(1)) != width) {
      halo_send_ = Buffer("domain::halo_send", headroom(ghost_send_.total()), width);
      halo_send_host_ = staging_for(halo_send_);
    }
    if (static_cast<int>(halo_recv_.extent(0)) < ghost_recv_.total() || static_cast<int>(halo_recv_.extent(1)) != width) {
      halo_recv_ = Buffer("domain::halo_recv", headroom(ghost_recv_.total()), width);
      halo_recv_host_ = staging_for(halo_recv_);
    }
  }

  // This process's slice of the particles, for Zoltan's callbacks.
  struct RcbInput {
    const std::vector<double>* coords;  // ids->size() x Dim
    const std::vector<int>* ids;
    const std::vector<float>* weights;  // one per id, or empty
  };
  static int rcb_count(void* data, int* ierr) {
    *ierr = ZOLTAN_OK;
    return static_cast<int>(static_cast<RcbInput*>(data)->ids->size());
  }
  static void rcb_list(void* data, int, int, ZOLTAN_ID_PTR global_ids, ZOLTAN_ID_PTR local_ids, int weight_dim,
                       float* weights, int* ierr) {
    const auto* in = static_cast<RcbInput*>(data);
    for (size_t i = 0; i < in->ids->size(); ++i) {
      global_ids[i] = static_cast<ZOLTAN_ID_TYPE>((*in->ids)[i]);
      local_ids[i] = static_cast<ZOLTAN_ID_TYPE>(i);
      if (weight_dim > 0) weights[i] = (*in->weights)[i];
    }
    *ierr = ZOLTAN_OK;
  }
  static int rcb_dimension(void*, int* ierr) {
    *ierr = ZOLTAN_OK;
    return Dim;
  }
  static void rcb_coordinates(void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR local_ids, int dims,
                              double* coords, int* ierr) {
    const auto* in = static_cast<RcbInput*>(data);
    for (int i = 0; i < count; ++i)
      for (int d = 0; d < dims; ++d) coords[i * dims + d] = (*in->coords)[local_ids[i] * Dim + d];
    *ierr = ZOLTAN_OK;
  }

 private:
  static int headroom(int rows) { return rows + rows / 5 + 16; }

  template <class T>
  T all_reduce(T local, MPI_Op op) const {
    T global{};
    check_mpi(MPI_Allreduce(&local, &global, 1, mpi_datatype<T>(), op, comm_), "MPI_Allreduce");
    return global;
  }

  // Zoltan RCB over every process's slice (weighted by `weights` unless empty), then each
  // part's box with its outer faces moved to infinity (so that the boxes tile space), on
  // the host and the device.
  void rcb_boxes(const std::vector<double>& coords, const std::vector<int>& ids, const std::vector<float>& weights) {
    static bool zoltan_ready = false;
    if (!zoltan_ready) {
      float version = 0.0f;
      check_zoltan(Zoltan_Initialize(0, nullptr, &version), "Zoltan_Initialize");
      zoltan_ready = true;
    }
    std::unique_ptr<Zoltan_Struct, void (*)(Zoltan_Struct*)> zz(Zoltan_Create(comm_),
                                                                 [](Zoltan_Struct* z) { Zoltan_Destroy(&z); });
    if (!zz) throw std::runtime_error("Zoltan: Zoltan_Create failed");
    const std::pair<const char*, const char*> parameters[] = {
        {"DEBUG_LEVEL", "0"},     {"LB_METHOD", "RCB"},    {"KEEP_CUTS", "1"}, {"RETURN_LISTS", "NONE"},
        {"NUM_GID_ENTRIES", "1"}, {"NUM_LID_ENTRIES", "1"}, {"OBJ_WEIGHT_DIM", weights.empty() ? "0" : "1"}};
    for (const auto& [key, value] : parameters) check_zoltan(Zoltan_Set_Param(zz.get(), key, value), key);
    RcbInput input{&coords, &ids, &weights};
    Zoltan_Set_Num_Obj_Fn(zz.get(), rcb_count, &input);
    Zoltan_Set_Obj_List_Fn(zz.get(), rcb_list, &input);
    Zoltan_Set_Num_Geom_Fn(zz.get(), rcb_dimension, &input);
    Zoltan_Set_Geom_Multi_Fn(zz.get(), rcb_coordinates, &input);
    int changes = 0, gid_entries = 0, lid_entries = 0, imports = 0, exports = 0;
    ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr, export_lids = nullptr;
    int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr, *export_parts = nullptr;
    check_zoltan(Zoltan_LB_Partition(zz.get(), &changes, &gid_entries, &lid_entries, &imports, &import_gids,
                                     &import_lids, &import_procs, &import_parts, &exports, &export_gids, &export_lids,
                                     &export_procs, &export_parts),
                 "Zoltan_LB_Partition");
    Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
    Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
    host_boxes_.assign(ranks_, {});
    for (int r = 0; r < ranks_; ++r) {
      int dims = 0;
      double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
      check_zoltan(Zoltan_RCB_Box(zz.get(), r, &dims, &lo[0], &lo[1], &lo[2], &hi[0], &hi[1], &hi[2]), "Zoltan_RCB_Box");
      for (int d = 0; d < Dim; ++d) host_boxes_[r][d] = lo[d], host_boxes_[r][Dim + d] = hi[d];
    }
    const double inf = std::numeric_limits<double>::infinity();
    for (int d = 0; d < Dim; ++d) {
      double outer_lo = inf, outer_hi = -inf;
      for (const auto& b : host_boxes_) outer_lo = std::min(outer_lo, b[d]), outer_hi = std::max(outer_hi, b[Dim + d]);
      for (auto& b : host_boxes_) {
        if (b[d] == outer_lo) b[d] = -inf;
        if (b[Dim + d] == outer_hi) b[Dim + d] = inf;
      }
    }
    boxes_ = Boxes("domain::boxes", ranks_);
    const auto boxes_host = Kokkos::create_mirror_view(boxes_);
    for (int r = 0; r < ranks_; ++r)
      for (int c = 0; c < 2 * Dim; ++c) boxes_host(r, c) = host_boxes_[r][c];
    Kokkos::deep_copy(boxes_, boxes_host);
  }

  // The other ranks whose box of `boxes` (the RCB boxes, or the owned particles' bounds)
  // comes within `reach` of this rank's (on the host, O(ranks) once per build; the
  // per-particle plans then test only these).
  std::vector<int> ranks_near(const std::vector<std::array<double, 2 * Dim>>& boxes, double reach) const {
    std::vector<int> near;
    const auto& mine = boxes[rank_];
    for (int r = 0; r < ranks_; ++r) {
      if (r == rank_) continue;
      bool overlaps = true;
      for (int d = 0; d < Dim; ++d)
        overlaps = overlaps && boxes[r][d] <= mine[Dim + d] + reach && boxes[r][Dim + d] >= mine[d] - reach;
      if (overlaps) near.push_back(r);
    }
    return near;
  }

  // Every process's owned particles' bounding box (none: lo > hi), on the host and the
  // device, for the ghost plan.
  void gather_owned_bounds(const ParticlesT& p) {
    double mine[2 * Dim];
    for (int d = 0; d < Dim; ++d) {
      const auto extent = axis_extent("sphfrac::domain::mpi::owned_bounds", ExecSpace(), p.x, d, p.n_owned);
      mine[d] = extent.lo, mine[Dim + d] = extent.hi;
    }
    std::vector<double> all(static_cast<size_t>(ranks_) * 2 * Dim);
    check_mpi(MPI_Allgather(mine, 2 * Dim, MPI_DOUBLE, all.data(), 2 * Dim, MPI_DOUBLE, comm_), "MPI_Allgather");
    host_owned_bounds_.assign(ranks_, {});
    if (static_cast<int>(owned_bounds_.extent(0)) != ranks_) owned_bounds_ = Boxes("domain::owned_bounds", ranks_);
    const auto bounds_host = Kokkos::create_mirror_view(owned_bounds_);
    for (int r = 0; r < ranks_; ++r)
      for (int c = 0; c < 2 * Dim; ++c) bounds_host(r, c) = host_owned_bounds_[r][c] = all[r * 2 * Dim + c];
    Kokkos::deep_copy(owned_bounds_, bounds_host);
  }
  std::vector<int> other_ranks() const {
    std::vector<int> others;
    for (int r = 0; r < ranks_; ++r)
      if (r != rank_) others.push_back(r);
    return others;
  }

  // (most work owned by one process) / (mean), the same on every process: owned particles,
  // or the sum of their WorkWeights where the partition was weighted.
  double imbalance(const ParticlesT& p) const {
    if (ranks_ == 1) return 1.0;
    double owned = p.n_owned;
    if (work_.h_max > 0.0) {
      const auto h = p.h;
      const WorkWeight work = work_;
      Kokkos::parallel_reduce(
          "sphfrac::domain::mpi::owned_work", Kokkos::RangePolicy<ExecSpace>(0, p.n_owned),
          KOKKOS_LAMBDA(int i, double& sum) { sum += work(h(i)); }, owned);
    }
    const double most = global_max(owned), total = global_sum(owned);
    return total > 0 ? most * ranks_ / total : 1.0;
  }

  // New boxes from the owned particles where they are now (a host copy of their positions
  // and ids: rare, so its allocation is tolerated); the next migration may send anywhere.
  void rebalance(const ParticlesT& p) {
    const int n = p.n_owned;
    const auto x = Kokkos::create_mirror_view_and_copy(
        Kokkos::HostSpace(), Kokkos::subview(p.x, std::make_pair(0, n), Kokkos::ALL));
    const auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(p.id, std::make_pair(0, n)));
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(p.h, std::make_pair(0, n)));
    const std::vector<double> h_rows(h.data(), h.data() + n);
    partition_distributed(x, std::vector<int>(id.data(), id.data() + n), &h_rows);
    ++rebalances_;
  }

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  long long arrivals_ = 0;
  double rebalance_imbalance_ = std::numeric_limits<double>::infinity();
  WorkWeight work_{};
  int rebalances_ = 0;
  bool migrated_before_ = false;
  std::vector<int> near_ranks_;   // boxes within reach of this one, at the last build
  std::vector<int> ghost_ranks_;  // owned bounds within reach of this one's, at the last build
  std::shared_ptr<HaloCost> halo_cost_ = std::make_shared<HaloCost>();  // counted by the const exchange
  DomainBounds<Dim> box_{};
  std::vector<std::array<double, 2 * Dim>> host_boxes_, host_owned_bounds_;
  Boxes boxes_, owned_bounds_;
  MessagePlan ghost_send_{{0}}, ghost_recv_{{0}};
  Kokkos::View<int*, memory_space> ghost_rows_, migrate_rows_;
  Buffer halo_send_, halo_recv_;
  HostBuffer halo_send_host_, halo_recv_host_;
};

}  // namespace sphfrac
