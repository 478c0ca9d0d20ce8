// The experiments' declared measurements, history columns, peak, stop rule and checkpoint
// adoption (driver/experiments), on shipped specimens whose platen forces are set by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "domain/serial_domain.hpp"
#include "experiments/brazilian_disc.hpp"
#include "experiments/experiment.hpp"
#include "shipped_case.hpp"
#include "specimen.hpp"

namespace sphfrac {
namespace {

using Exec = Kokkos::DefaultHostExecutionSpace;
using HostParticles = Particles<Kokkos::HostSpace, 2>;

// Each platen particle pushed outwards with force `per_particle` (the solid pushing on it),
// as the platen pass leaves m a.
void push_platens(HostParticles& p, double per_particle) {
  for (int k = 0; k < p.n_owned; ++k)
    if (p.kind(k) == kind_boundary) p.a(k, 1) = (p.v_prescribed(k) < 0.0 ? 1.0 : -1.0) * per_particle / p.mass(k);
}

// The history row an experiment makes of the particles' state at time t.
std::vector<double> observed(const Experiment& e, const HostParticles& p, double t) {
  std::vector<double> row(e.empty_history().columns().size());
  e.observe(measure<Exec, 2>(Exec(), p, SerialDomain<Exec, 2>(), e.measurements()), {t, 0, 1e-7, t}, row.data());
  return row;
}

TEST(Experiments, CompressionStressIsThePlatenForceOverTheLoadedWidthAndItsHistoryKeepsItsColumns) {
  const CaseConfig config = testing::shipped_case("gypsum_intact", {"specimen.particle_spacing_m=2e-3"});
  Specimen<2> specimen = build_specimen<2>(config);
  const auto experiment = make_experiment(config, specimen);
  const History empty = experiment->empty_history();
  ASSERT_EQ(experiment->history_csv(empty),
            "time_s,step,axial_strain,gauge_axial_strain,axial_stress_Pa,platen_force_N,kinetic_energy_J,"
            "damaged_fraction,plastic_fraction,dt_s\n");
  int top = 0;
  for (int k = 0; k < specimen.particles.n_owned; ++k) top += specimen.particles.v_prescribed(k) < 0.0;
  ASSERT_GT(top, 0);
  const int stress = empty.column("axial_stress_Pa");
  // Loads rising to a peak and falling: the peak follows, the post-peak stop comes below
  // run.stop_after_peak_fraction of it, and the stop rule's fraction grows to 1.
  const double fraction = *config.run.stop_after_peak_fraction;
  RunRecord record;
  record.history = empty;
  const double loads[] = {0.0, 2.0, 5.0, 4.0, 0.5 * (1.0 + fraction) * 5.0, 0.9 * fraction * 5.0};
  std::vector<StopState> stops;
  for (size_t k = 0; k < std::size(loads); ++k) {
    push_platens(specimen.particles, loads[k]);
    const auto row = observed(*experiment, specimen.particles, 1e-5 * k);
    record.history.append(static_cast<long>(100 * k), row.data());
    experiment->track_peak(record);
    stops.push_back(experiment->stop_state(record));
  }
  // Each platen carries top particles' forces; the stress is their sum over the width.
  EXPECT_NEAR(record.history.value(2, stress), 5.0 * top / specimen.loaded_width_m, 1e-9 * 5.0 * top);
  EXPECT_EQ(record.peak_row, 2);
  EXPECT_EQ(record.peak_step(), 200);
  for (size_t k = 0; k + 1 < stops.size(); ++k) EXPECT_EQ(stops[k].reason, nullptr) << "row " << k;
  ASSERT_NE(stops.back().reason, nullptr);
  EXPECT_EQ(std::string(stops.back().reason), "stress fell below the post-peak fraction");
  EXPECT_LT(stops[2].fraction, 0.01);  // at the peak only the (tiny) share of run.target_axial_strain
  EXPECT_NEAR(stops[4].fraction, 0.5, 1e-12);
  EXPECT_EQ(stops.back().fraction, 1.0);
  EXPECT_NE(experiment->progress_text(record.history, 2).find("stress = "), std::string::npos);

  // A checkpoint's history, its columns in another order and one more, is adopted by name.
  std::vector<std::string> shuffled = empty.columns();
  std::reverse(shuffled.begin(), shuffled.end());
  shuffled.push_back("contact_half_width_m");
  History from_file(shuffled);
  for (size_t r = 0; r < record.history.rows(); ++r) {
    std::vector<double> row;
    for (const auto& name : shuffled)
      row.push_back(name == "contact_half_width_m" ? -1.0 : record.history.value(r, empty.column(name)));
    from_file.append(record.history.step(r), row.data());
  }
  const History adopted = experiment->adopt(from_file);
  EXPECT_EQ(experiment->history_csv(adopted), experiment->history_csv(record.history));
  // One that lacks a column the experiment records is refused, naming it.
  std::vector<std::string> lacking = empty.columns();
  lacking.erase(lacking.begin() + stress);
  try {
    experiment->adopt(History(lacking));
    ADD_FAILURE() << "a history without axial_stress_Pa was adopted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("axial_stress_Pa"), std::string::npos) << e.what();
  }
}

// The contact half-width from the platens' reactions, as the Brazilian disc measures them:
// an elliptical (Hertz) pressure of half-width a on each platen gives back a (to the
// discretisation's 0.5 %), a uniform one of half-width w gives 2 w / sqrt(3), and a platen
// pulled rather than pushed counts as no contact.
TEST(Experiments, ContactHalfWidthOfAHertzPressureIsItsHalfWidth) {
  const double a = 3e-3, w = 2e-3, step = 0.05e-3, p0 = 5e7;
  MeasurementList list;
  for (const Selection platen : {Selection::rigid_moving_down, Selection::rigid_moving_up})
    for (const int factors : {1, 3}) {
      Measurement m;
      m.selection = platen;
      m.factors[0] = {Quantity::force, 1};
      m.factors[1] = m.factors[2] = {Quantity::position, 0};
      m.factor_count = factors;
      list.add(m);
    }
  auto half_width = [&](auto pressure) {
    const int per_row = static_cast<int>(std::lround(2 * a / step));  // midpoints of 2a / step strips
    HostParticles p(2 * per_row);
    for (int k = 0; k < p.n_owned; ++k) {
      const bool top = k < per_row;
      const double x = -a + (k % per_row + 0.5) * step;
      p.id(k) = k;
      p.kind(k) = kind_boundary;
      p.x(k, 0) = p.x_initial(k, 0) = x;
      p.x(k, 1) = p.x_initial(k, 1) = top ? 0.02 : -0.02;
      p.v_prescribed(k) = top ? -0.1 : 0.1;
      p.mass(k) = 1.0;
      p.a(k, 1) = (top ? 1.0 : -1.0) * pressure(x) * step;  // the solid pushes each platen outwards
    }
    const MeasuredValues v = measure<Exec, 2>(Exec(), p, SerialDomain<Exec, 2>(), list);
    return contact_half_width(v.value[0], v.value[1], v.value[2], v.value[3]);
  };
  EXPECT_NEAR(half_width([&](double x) { return p0 * std::sqrt(std::max(0.0, 1.0 - x * x / (a * a))); }), a, 0.005 * a);
  EXPECT_NEAR(half_width([&](double x) { return std::abs(x) <= w ? p0 : 0.0; }), 2.0 * w / std::sqrt(3.0), 0.001 * w);
  EXPECT_EQ(half_width([&](double x) { return -p0 * (1.0 + x / a); }), 0.0);
}

// The beam's keys and notch are checked where the specimen and the experiment are built,
// each error naming the key (the driver builds both before it writes anything).
TEST(Experiments, BadBeamKeysAndNotchesAreRefusedNamingTheKey) {
  auto refusal = [](const std::vector<std::string>& overrides) -> std::string {
    try {
      const CaseConfig config = testing::shipped_case("three_point_bending", overrides);
      const Specimen<2> specimen = build_specimen<2>(config);
      make_experiment(config, specimen);
    } catch (const CaseError& e) {
      return e.what();
    }
    return "";
  };
  const std::string coarse = "specimen.particle_spacing_m=2e-3";
  EXPECT_EQ(refusal({coarse}), "");
  EXPECT_NE(refusal({coarse, "experiment.kind=bending"}).find("experiment.kind = \"bending\" is not one of"),
            std::string::npos);
  EXPECT_NE(refusal({coarse, "experiment.span_m=0.3"}).find("experiment.span_m = 0.3 is outside the allowed range"),
            std::string::npos);
  EXPECT_NE(refusal({coarse, "experiment.spam_m=0.1"}).find("experiment.spam_m is not a key of"), std::string::npos);
  EXPECT_NE(refusal({coarse, "flaws[0].angle_deg=80"}).find("angle_deg = 90"), std::string::npos);
  EXPECT_NE(refusal({coarse, "flaws[0].center_y_m=-0.005"}).find("lower face"), std::string::npos);
  EXPECT_NE(refusal({coarse, "experiment.kind=brazilian_disc"}).find("does not suit"), std::string::npos);
  // A compression case takes no experiment keys.
  try {
    const CaseConfig config = testing::shipped_case("gypsum_intact", {"experiment.span_m=0.1"});
    make_experiment(config, build_specimen<2>(config));
    ADD_FAILURE() << "experiment.span_m was accepted by the compression test";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("experiment.span_m is not a key of"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sphfrac
