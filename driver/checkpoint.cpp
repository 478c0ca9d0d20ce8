#include "checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "core/readable_number.hpp"
#include "core/row_block.hpp"
#include "hdf5_io.hpp"

namespace sphfrac {
namespace {

// 2: crack records (steps, position and principal stresses at the crack) added.
// 3: only the fields flagged checkpointed (no scratch); a 2 holds them too and still loads.
// 4: softening_onset (the nonlocal onset, R47) added; a 2 or 3 loads with it 0 (not yet, the
// only value a run without that onset has).
// 5: gradient_offset (refinement interfaces, RF1) added; an older one loads with it 0 (no
// run before 5 had refinement).
// 6: the history names its columns (history/columns: the experiment's) and the peak is a
// history row (peak/row); an older one's history is read by the compression experiments'
// fixed column names and its peak from the row of peak/step.
// (kCheckpointFormat, checkpoint.hpp, is the one written.) The tag names the dimension: a
// checkpoint restarts only the solver of its own Dim.
template <int Dim>
std::string format_tag(int version = kCheckpointFormat) {
  return "sphfrac checkpoint " + std::to_string(version) + " (" + std::to_string(Dim) + "-D)";
}
// The version of a tag this build reads, or 0.
template <int Dim>
int format_version(const std::string& tag) {
  for (int version = kCheckpointFormat; version >= 3; --version)
    if (tag == format_tag<Dim>(version)) return version;
  return Dim == 2 && tag == "sphfrac checkpoint 2 (2-D)" ? 2 : 0;
}
template <int Dim>
bool readable_format(const std::string& tag) {
  return format_version<Dim>(tag) > 0;
}
// The format that added a field (the fields of format 2 and 3: 2).
int format_adding(const std::string& field) {
  if (field == "gradient_offset") return 5;
  return field == "softening_onset" ? 4 : 2;
}
template <int Dim>
using HostParticles = Particles<Kokkos::HostSpace, Dim>;

std::string format_of(const Hdf5Reader& in) { return in.has("format") ? read_string(in, "format") : ""; }

// Every checkpointed particle field as one dataset named by the field, shaped (count,
// components...).
template <int Dim, class F>
void for_each_particle_field(const HostParticles<Dim>& p, F&& f) {
  p.for_each_field([&](const FieldInfo& info, auto& field) {
    if (!info.has(field_checkpointed)) return;
    std::vector<hsize_t> dims;
    for (unsigned r = 0; r < std::decay_t<decltype(field)>::rank; ++r) dims.push_back(field.extent(r));
    f(info, field, dims);
  });
}

// p holds `rows` of the whole table (all of it on one process).
template <int Dim>
void write_particles(hid_t file, const std::string& group, const HostParticles<Dim>& p, const RowSlab& rows) {
  // Ghosts are rebuilt from their owners; a checkpoint holds owned particles only.
  if (p.n_total != p.n_owned) throw std::logic_error("checkpoint: the particles carry ghost rows");
  write_scalar<int>(file, group + "/count", static_cast<int>(rows.total));
  for_each_particle_field(p, [&](const FieldInfo& info, auto& field, std::vector<hsize_t> dims) {
    dims[0] = rows.total;
    write_rows(file, group + "/" + info.name, field.data(), dims, rows);
  });
}

// The number of particles a group of the file holds.
hsize_t particle_count(const Hdf5Reader& in, const std::string& group) {
  const int count = read_scalar<int>(in, group + "/count");
  if (count < 0) throw Hdf5Error(in.path() + ": " + group + "/count is negative");
  return static_cast<hsize_t>(count);
}

// A checkpoint's particles must hold a state a run can reach: finite numbers, a positive
// value in every field flagged positive (mass, density, h), a known kind. Anything else is
// refused here, naming the dataset and the particle, instead of faulting a step later.
template <int Dim>
void refuse_impossible_values(const Hdf5Reader& in, const std::string& group, const HostParticles<Dim>& p,
                              const RowSlab& rows) {
  auto refuse = [&](const char* field, size_t row, const std::string& value, const std::string& why) {
    throw Hdf5Error(in.path() + ": " + group + "/" + field + " holds " + value + " at particle id " +
                    std::to_string(p.id(row)) + " (row " + std::to_string(rows.first + row) + ")" + why);
  };
  for_each_particle_field(p, [&](const FieldInfo& info, auto& field, const std::vector<hsize_t>&) {
    if constexpr (std::is_floating_point_v<typename std::decay_t<decltype(field)>::value_type>) {
      if (field.extent(0) == 0) return;
      const size_t per_row = field.size() / field.extent(0);
      for (size_t k = 0; k < field.size(); ++k) {
        const double value = field.data()[k];
        if (!std::isfinite(value)) refuse(info.name, k / per_row, format_number(value), "");
        if (info.has(field_positive) && !(value > 0.0))
          refuse(info.name, k / per_row, format_number(value), ", which must be positive");
      }
    }
  });
  for (int i = 0; i < p.n_owned; ++i)
    if (p.kind(i) != kind_solid && p.kind(i) != kind_boundary)
      refuse("kind", i, std::to_string(p.kind(i)),
             ", not a particle kind (" + std::to_string(kind_solid) + " solid, " + std::to_string(kind_boundary) +
                 " boundary)");
}

// Rows [rows.first, rows.first + rows.count) of the group's rows.total particles.
template <int Dim>
HostParticles<Dim> read_particles(const Hdf5Reader& in, const std::string& group, const RowSlab& rows) {
  HostParticles<Dim> p(static_cast<int>(rows.count));
  const int version = format_version<Dim>(format_of(in));
  for_each_particle_field(p, [&](const FieldInfo& info, auto& field, std::vector<hsize_t> dims) {
    if (format_adding(info.name) > version) return;  // keeps its initial value
    dims[0] = rows.total;
    read_rows(in, group + "/" + info.name, field.data(), dims, rows);
  });
  refuse_impossible_values(in, group, p, rows);
  return p;
}

void write_strings(hid_t file, const std::string& group, const std::vector<std::string>& strings) {
  write_scalar<int>(file, group + "/count", static_cast<int>(strings.size()));
  for (size_t k = 0; k < strings.size(); ++k) write_string(file, group + "/" + std::to_string(k), strings[k]);
}

std::vector<std::string> read_strings(const Hdf5Reader& in, const std::string& group) {
  const int count = read_scalar<int>(in, group + "/count");
  std::vector<std::string> strings;
  for (int k = 0; k < count; ++k) strings.push_back(read_string(in, group + "/" + std::to_string(k)));
  return strings;
}

CaseSource read_source(const Hdf5Reader& in) {
  return {read_string(in, "case/name"), read_string(in, "case/text"), read_strings(in, "case/overrides")};
}

void write_record(hid_t file, const RunRecord& r) {
  const History& h = r.history;
  const hsize_t rows = h.rows();
  write_scalar<std::int64_t>(file, "history/rows", static_cast<std::int64_t>(rows));
  write_strings(file, "history/columns", h.columns());
  if (rows > 0) {
    std::vector<double> column(rows);
    for (size_t c = 0; c < h.columns().size(); ++c) {
      for (hsize_t k = 0; k < rows; ++k) column[k] = h.value(k, static_cast<int>(c));
      write_array(file, "history/" + h.columns()[c], column.data(), {rows});
    }
    std::vector<std::int64_t> steps(rows);
    for (hsize_t k = 0; k < rows; ++k) steps[k] = h.step(k);
    write_array(file, "history/step", steps.data(), {rows});
  }
  const hsize_t shots = r.snapshots.size();
  write_scalar<std::int64_t>(file, "snapshots/count", static_cast<std::int64_t>(shots));
  if (shots > 0) {
    std::vector<double> times(shots);
    std::vector<std::int64_t> steps(shots);
    std::vector<int> particles(shots);
    std::vector<std::string> files(shots);
    for (hsize_t k = 0; k < shots; ++k) {
      times[k] = r.snapshots[k].time_s;
      steps[k] = r.snapshots[k].step;
      particles[k] = r.snapshots[k].particles;
      files[k] = r.snapshots[k].file;
    }
    write_array(file, "snapshots/time_s", times.data(), {shots});
    write_array(file, "snapshots/step", steps.data(), {shots});
    write_array(file, "snapshots/particles", particles.data(), {shots});
    write_strings(file, "snapshots/files", files);
  }
  write_scalar<std::int64_t>(file, "peak/row", r.peak_row);
}

// The history columns of formats 2 to 5 (the compression experiments' record), which named
// no columns; each is read if the file has it.
const char* const columns_before_format_6[] = {"time_s",           "axial_strain",     "gauge_axial_strain",
                                                "axial_stress_Pa",  "platen_force_N",   "kinetic_energy_J",
                                                "damaged_fraction", "plastic_fraction", "dt_s",
                                                "contact_half_width_m"};

RunRecord read_record(const Hdf5Reader& in) {
  const auto rows = static_cast<hsize_t>(read_scalar<std::int64_t>(in, "history/rows"));
  std::vector<std::string> names;
  if (in.has("history/columns/count")) {
    names = read_strings(in, "history/columns");
  } else {
    for (const char* name : columns_before_format_6)
      if (rows == 0 || in.has(std::string("history/") + name)) names.emplace_back(name);
  }
  RunRecord r;
  r.history = History(names);
  if (rows > 0) {
    std::vector<double> values(rows * names.size()), column(rows);
    for (size_t c = 0; c < names.size(); ++c) {
      read_array(in, "history/" + names[c], column.data(), {rows});
      for (hsize_t k = 0; k < rows; ++k) values[k * names.size() + c] = column[k];
    }
    std::vector<std::int64_t> steps(rows);
    read_array(in, "history/step", steps.data(), {rows});
    for (hsize_t k = 0; k < rows; ++k) r.history.append(steps[k], values.data() + k * names.size());
  }
  const auto shots = static_cast<hsize_t>(read_scalar<std::int64_t>(in, "snapshots/count"));
  if (shots > 0) {
    std::vector<double> times(shots);
    std::vector<std::int64_t> steps(shots);
    std::vector<int> particles(shots);
    read_array(in, "snapshots/time_s", times.data(), {shots});
    read_array(in, "snapshots/step", steps.data(), {shots});
    read_array(in, "snapshots/particles", particles.data(), {shots});
    const auto files = read_strings(in, "snapshots/files");
    if (files.size() != shots) throw Hdf5Error(in.path() + ": snapshots/files does not match snapshots/count");
    for (hsize_t k = 0; k < shots; ++k) r.snapshots.push_back({files[k], times[k], steps[k], particles[k]});
  }
  if (in.has("peak/row")) {
    r.peak_row = read_scalar<std::int64_t>(in, "peak/row");
  } else if (read_scalar<double>(in, "peak/stress_Pa") > 0.0) {  // before format 6: the peak row's step
    const long step = read_scalar<std::int64_t>(in, "peak/step");
    for (hsize_t k = 0; k < rows; ++k)
      if (r.history.step(k) == step) r.peak_row = static_cast<long>(k);
  }
  if (r.peak_row < -1 || r.peak_row >= static_cast<long>(rows))
    throw Hdf5Error(in.path() + ": peak/row " + std::to_string(r.peak_row) + " is not a history row");
  return r;
}

}  // namespace

template <int Dim>
std::string checkpointed_fields(int version) {
  std::string fields;
  const HostParticles<Dim> one(1);
  for_each_particle_field(one, [&](const FieldInfo& info, auto& field, const std::vector<hsize_t>&) {
    if (format_adding(info.name) > version) return;  // as read_particles reads that format
    using Value = typename std::decay_t<decltype(field)>::value_type;
    fields += (fields.empty() ? "" : " ") + std::string(info.name) + ":" +
              (std::is_floating_point_v<Value> ? "real" : "integer") + std::to_string(8 * sizeof(Value)) + "x" +
              std::to_string(field.span());
  });
  return fields;
}
template std::string checkpointed_fields<2>(int);
template std::string checkpointed_fields<3>(int);

std::string checkpoint_name(long step) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%08ld.h5", step);
  return name;
}

namespace {

// solver and peak_state hold `rows` of the whole state (all of it on one process).
template <int Dim>
void write_checkpoint_rows(hid_t file, const RowSlab& rows, const CaseSource& source, const SolverState<Dim>& solver,
                           const HostParticles<Dim>& peak_state, const RunRecord& record, long flaws) {
  write_string(file, "format", format_tag<Dim>());
  write_string(file, "case/name", source.name);
  write_string(file, "case/text", source.text);
  write_strings(file, "case/overrides", source.overrides);
  write_scalar<std::int64_t>(file, "case/flaws", flaws);
  write_particles(file, "solver/particles", solver.particles, rows);
  write_rows(file, "solver/positions_at_build", solver.positions_at_build.data(), {rows.total, Dim}, rows);
  write_scalar(file, "solver/time_s", solver.time_s);
  write_scalar(file, "solver/dt_s", solver.dt_s);
  write_scalar(file, "solver/initial_dt_s", solver.initial_dt_s);
  write_scalar<std::int64_t>(file, "solver/steps", solver.steps);
  write_scalar(file, "solver/initial_max_neighbors", solver.initial_max_neighbors);
  write_array(file, "solver/domain_lo_m", solver.bounds.lo, {Dim});
  write_array(file, "solver/domain_hi_m", solver.bounds.hi, {Dim});
  write_particles(file, "peak/particles", peak_state, rows);
  write_record(file, record);
}

}  // namespace

template <int Dim>
void write_checkpoint(const std::string& path, const CaseSource& source, const SolverState<Dim>& solver,
                      const HostParticles<Dim>& peak_state, const RunRecord& record, long flaws) {
  Hdf5Image image;
  const auto n = static_cast<hsize_t>(solver.particles.n_owned);
  if (static_cast<hsize_t>(peak_state.n_owned) != n || solver.positions_at_build.extent(0) != n)
    throw std::logic_error("checkpoint: the solver, its build positions and the peak state differ in size");
  write_checkpoint_rows(image.file(), {0, n, n}, source, solver, peak_state, record, flaws);
  image.save_atomically(path);
}

template <int Dim>
void write_checkpoint_collectively(const std::string& path, FileWriters writers, const CaseSource& source,
                                   const SolverState<Dim>& solver, const HostParticles<Dim>& peak_state,
                                   long long first, long long total, const RunRecord& record, long flaws) {
  const int n = solver.particles.n_owned;
  if (peak_state.n_owned != n || static_cast<int>(solver.positions_at_build.extent(0)) != n)
    throw std::logic_error("checkpoint: the solver, its build positions and the peak state differ in size");
  SharedHdf5File file(path, writers);
  write_checkpoint_rows(file.file(),
                        {static_cast<hsize_t>(first), static_cast<hsize_t>(n), static_cast<hsize_t>(total)}, source,
                        solver, peak_state, record, flaws);
  file.finish();
}
template void write_checkpoint_collectively<2>(const std::string&, FileWriters, const CaseSource&,
                                               const SolverState<2>&, const HostParticles<2>&, long long, long long,
                                               const RunRecord&, long);
template void write_checkpoint_collectively<3>(const std::string&, FileWriters, const CaseSource&,
                                               const SolverState<3>&, const HostParticles<3>&, long long, long long,
                                               const RunRecord&, long);

CaseSource read_checkpoint_case(const std::string& path) {
  const Hdf5Reader in(path);
  const std::string format = format_of(in);
  if (!readable_format<2>(format) && !readable_format<3>(format))
    throw Hdf5Error(path + " is not a sphfrac checkpoint (expected format \"" + format_tag<2>() + "\" or \"" +
                    format_tag<3>() + "\")");
  return read_source(in);
}

template <int Dim>
Checkpoint<Dim> read_checkpoint(const std::string& path, int part, int parts) {
  const Hdf5Reader in(path);
  const std::string format = format_of(in);
  if (!readable_format<Dim>(format))
    throw Hdf5Error(path + " is not a " + std::to_string(Dim) + "-D sphfrac checkpoint (expected format \"" +
                    format_tag<Dim>() + "\", found \"" + format + "\")");
  Checkpoint<Dim> c;
  c.source = read_source(in);
  c.flaws = read_scalar<std::int64_t>(in, "case/flaws");
  const hsize_t total = particle_count(in, "solver/particles");
  if (particle_count(in, "peak/particles") != total)
    throw Hdf5Error(path + ": peak/particles/count differs from solver/particles/count");
  const RowBlock block = row_block(static_cast<long long>(total), part, parts);
  const RowSlab rows{static_cast<hsize_t>(block.first), static_cast<hsize_t>(block.count), total};
  c.particles_in_file = static_cast<long long>(total);
  c.solver.particles = read_particles<Dim>(in, "solver/particles", rows);
  const int n = c.solver.particles.n_owned;
  c.solver.positions_at_build = decltype(c.solver.positions_at_build)("positions_at_build", n);
  read_rows(in, "solver/positions_at_build", c.solver.positions_at_build.data(), {total, Dim}, rows);
  for (size_t k = 0; k < c.solver.positions_at_build.size(); ++k)
    if (!std::isfinite(c.solver.positions_at_build.data()[k]))
      throw Hdf5Error(path + ": solver/positions_at_build holds " +
                      format_number(c.solver.positions_at_build.data()[k]) + " at row " +
                      std::to_string(rows.first + k / Dim));
  c.solver.time_s = read_scalar<double>(in, "solver/time_s");
  c.solver.dt_s = read_scalar<double>(in, "solver/dt_s");
  c.solver.initial_dt_s = read_scalar<double>(in, "solver/initial_dt_s");
  if (!(std::isfinite(c.solver.time_s) && c.solver.time_s >= 0.0))
    throw Hdf5Error(path + ": solver/time_s = " + format_number(c.solver.time_s) +
                    ", which must be finite and non-negative");
  const std::pair<const char*, double> time_steps[] = {{"solver/dt_s", c.solver.dt_s},
                                                       {"solver/initial_dt_s", c.solver.initial_dt_s}};
  for (const auto& [name, value] : time_steps)
    if (!(std::isfinite(value) && value > 0.0))
      throw Hdf5Error(path + ": " + name + " = " + format_number(value) + ", which must be positive and finite");
  c.solver.steps = read_scalar<std::int64_t>(in, "solver/steps");
  c.solver.initial_max_neighbors = read_scalar<int>(in, "solver/initial_max_neighbors");
  read_array(in, "solver/domain_lo_m", c.solver.bounds.lo, {Dim});
  read_array(in, "solver/domain_hi_m", c.solver.bounds.hi, {Dim});
  c.peak_state = read_particles<Dim>(in, "peak/particles", rows);
  c.record = read_record(in);
  return c;
}

template void write_checkpoint<2>(const std::string&, const CaseSource&, const SolverState<2>&,
                                  const HostParticles<2>&, const RunRecord&, long);
template void write_checkpoint<3>(const std::string&, const CaseSource&, const SolverState<3>&,
                                  const HostParticles<3>&, const RunRecord&, long);
template Checkpoint<2> read_checkpoint<2>(const std::string&, int, int);
template Checkpoint<3> read_checkpoint<3>(const std::string&, int, int);

void prune_checkpoints(const std::string& folder, int keep, long newest_step) {
  namespace fs = std::filesystem;
  std::vector<std::pair<long, fs::path>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    long step = 0;
    char tail = 0;
    const std::string name = entry.path().filename().string();
    if (std::sscanf(name.c_str(), "checkpoint_%ld.h%c", &step, &tail) == 2 && name == checkpoint_name(step) &&
        step <= newest_step)
      found.emplace_back(step, entry.path());
  }
  std::sort(found.begin(), found.end());
  for (size_t k = 0; k + static_cast<size_t>(keep) < found.size(); ++k) fs::remove(found[k].second, ec);
}

}  // namespace sphfrac
