#include "gradient_offsets.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/readable_number.hpp"
#include "neighbors/neighbor_list.hpp"

namespace sphfrac {

template <int Dim>
GradientOffsetReport solve_gradient_offsets(Particles<Kokkos::HostSpace, Dim>& p, const std::vector<bool>& anchored,
                                            const std::vector<Segment>& cuts, KernelKind kernel,
                                            const Periodicity& periodicity) {
  using Host = Kokkos::DefaultHostExecutionSpace;
  const int n = p.n_owned;
  if (static_cast<int>(anchored.size()) != n) throw std::invalid_argument("gradient offsets: one flag per particle");
  // The search on a copy: the domain wraps periodic particles and appends their images.
  Particles<Kokkos::HostSpace, Dim> q = create_host_copy(p);
  DomainBounds<Dim> box;
  for (int d = 0; d < Dim; ++d) {
    box.lo[d] = -1e300;
    box.hi[d] = 1e300;
  }
  SerialDomain<Host, Dim> domain(box, periodicity);
  NeighborBuilder<Host, Dim> builder(n, kernel_support_over_h(kernel), 0.0, segments_to_device<Kokkos::HostSpace>(cuts));
  domain.update_ghosts(q, builder.cell_size(q, domain));
  builder.build(q, domain);
  const auto& nl = builder.list();
  std::map<int, int> row_of_id;
  for (int i = 0; i < n; ++i) row_of_id[q.id(i)] = i;

  // Per pair: V_a V_b W_ab and V_b grad_a W_ab, with the solver's h_ab and cut-off (R16).
  std::vector<int> unknown(n, -1);
  int unknowns = 0;
  for (int i = 0; i < n; ++i)
    if (!anchored[i]) unknown[i] = unknowns++;
  std::vector<std::array<double, Dim>> sum(n);  // value-initialised: zeros
  std::vector<double> diagonal(n, 0.0);
  struct Link {
    int a, b;
    double weight;
  };
  std::vector<Link> links;
  with_kernel<Dim>(kernel, [&](auto kernel_type) {
    using Kernel = decltype(kernel_type);
    const PairScaleSource<Kernel> scale_of(0.0);
    for (int a = 0; a < n; ++a) {
      for (int k = nl.begin(a); k < nl.end(a); ++k) {
        const int g = nl.neighbor(k), b = g < n ? g : row_of_id.at(q.id(g));
        double xab[Dim], r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          xab[d] = q.x(a, d) - q.x(g, d);
          r2 += xab[d] * xab[d];
        }
        const PairScale scale = scale_of(q.h(a), q.h(g));
        if (r2 >= scale.support2 || r2 == 0.0) continue;
        const KernelPair kp = Kernel::pair(std::sqrt(r2), scale.inv_h);
        const double volume_a = q.mass(a) / q.rho(a), volume_b = q.mass(g) / q.rho(g);
        for (int d = 0; d < Dim; ++d) sum[a][d] += volume_b * kp.grad_factor * xab[d];
        const double weight = volume_a * volume_b * kp.w;
        diagonal[a] += weight;
        links.push_back({a, b, weight});
      }
    }
  });

  GradientOffsetReport report;
  report.unknowns = unknowns;
  for (int a = 0; a < n; ++a) {
    double norm = 0.0;
    for (int d = 0; d < Dim; ++d) norm += sum[a][d] * sum[a][d];
    if (!anchored[a]) report.largest_before = std::max(report.largest_before, std::sqrt(norm) * q.h(a));
  }
  for (int a = 0; a < n; ++a)
    for (int d = 0; d < Dim; ++d) p.gradient_offset(a, d) = 0.0;
  if (unknowns == 0) return report;

  std::vector<Eigen::Triplet<double>> entries;
  for (int a = 0; a < n; ++a)
    if (unknown[a] >= 0) entries.push_back({unknown[a], unknown[a], diagonal[a]});
  for (const Link& l : links)
    if (unknown[l.a] >= 0 && unknown[l.b] >= 0) entries.push_back({unknown[l.a], unknown[l.b], -l.weight});
  Eigen::SparseMatrix<double> system(unknowns, unknowns);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(1e-12);
  cg.setMaxIterations(20 * unknowns + 100);
  cg.compute(system);
  for (int d = 0; d < Dim; ++d) {
    Eigen::VectorXd rhs(unknowns);
    for (int a = 0; a < n; ++a)
      if (unknown[a] >= 0) rhs[unknown[a]] = -q.mass(a) / q.rho(a) * sum[a][d];
    const Eigen::VectorXd c = cg.solve(rhs);
    if (cg.info() != Eigen::Success)
      throw std::runtime_error("gradient offsets: the conjugate gradients did not converge (" +
                               std::to_string(cg.iterations()) + " iterations, error " + format_number(cg.error()) +
                               ")");
    report.iterations = std::max(report.iterations, static_cast<int>(cg.iterations()));
    for (int a = 0; a < n; ++a)
      if (unknown[a] >= 0) p.gradient_offset(a, d) = c[unknown[a]];
  }

  // The sums with the offsets: zero at the unknowns (to the solver's tolerance), changed
  // little at the anchored particles.
  std::vector<std::array<double, Dim>> corrected = sum;
  for (const Link& l : links) {
    const double volume_a = q.mass(l.a) / q.rho(l.a);
    for (int d = 0; d < Dim; ++d)
      corrected[l.a][d] += l.weight / volume_a * (p.gradient_offset(l.a, d) - p.gradient_offset(l.b, d));
  }
  for (int a = 0; a < n; ++a) {
    double norm = 0.0, change = 0.0;
    for (int d = 0; d < Dim; ++d) {
      norm += corrected[a][d] * corrected[a][d];
      change += (corrected[a][d] - sum[a][d]) * (corrected[a][d] - sum[a][d]);
    }
    if (anchored[a]) report.largest_anchored_change = std::max(report.largest_anchored_change, std::sqrt(change) * q.h(a));
    else report.largest_after = std::max(report.largest_after, std::sqrt(norm) * q.h(a));
  }
  return report;
}

template GradientOffsetReport solve_gradient_offsets<2>(Particles<Kokkos::HostSpace, 2>&, const std::vector<bool>&,
                                                        const std::vector<Segment>&, KernelKind, const Periodicity&);
template GradientOffsetReport solve_gradient_offsets<3>(Particles<Kokkos::HostSpace, 3>&, const std::vector<bool>&,
                                                        const std::vector<Segment>&, KernelKind, const Periodicity&);

}  // namespace sphfrac
