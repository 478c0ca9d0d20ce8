#include "outputs.hpp"

#include "hdf5_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sphfrac {

namespace {

template <int Dim>
using HostParticles = Particles<Kokkos::HostSpace, Dim>;

// One dataset of a snapshot as the XDMF lists it.
struct SnapshotDataset {
  std::string name;
  int columns;            // 1 = scalar
  const char* attribute;  // XDMF AttributeType
  bool geometry;          // also the grid's geometry (the current positions)
};

// Columns a field takes in a snapshot: spatial vectors have 3 (2-D ones padded) for ParaView.
template <class View>
int snapshot_columns(const View& v, SnapshotForm form) {
  return form == SnapshotForm::spatial_vector ? 3 : row_components(v);
}
template <class View>
double snapshot_value(const View& v, int i, int c) {
  return c < row_components(v) ? static_cast<double>(row_component(v, i, c)) : 0.0;  // padding
}
const char* attribute_type(SnapshotForm form, int columns) {
  if (form == SnapshotForm::scalar) return "Scalar";
  return form == SnapshotForm::spatial_vector || columns == 3 ? "Vector" : "Matrix";
}

// Per-particle crack type: 0 none, 1 tensile crack, 2 shear localisation, 3 shear first
// and a tensile crack later.
template <int Dim>
double crack_type(const HostParticles<Dim>& p, int i) {
  const bool tensile = p.tensile_crack_step(i) >= 0, shear = p.shear_crack_step(i) >= 0;
  return shear ? (tensile ? 3.0 : 2.0) : (tensile ? 1.0 : 0.0);
}

// Scalars a snapshot derives from several fields (the particle fields themselves are
// written as their registry entry says).
template <int Dim>
struct DerivedOutput {
  const char* name;
  double (*value)(const HostParticles<Dim>&, const MaterialModel&, int i);
};
template <int Dim>
const DerivedOutput<Dim> derived_outputs[] = {
    {"damage", [](const HostParticles<Dim>& p, const MaterialModel& m, int i) { return damage_at<Dim>(m, p, i); }},
    {"crack_type", [](const HostParticles<Dim>& p, const MaterialModel&, int i) { return crack_type(p, i); }},
};

// The field whose snapshot dataset is also the XDMF grid's geometry.
constexpr const char* geometry_field = "x";

// The one list of what a snapshot holds: write_snapshot writes it, xdmf_for lists it.
template <int Dim>
std::vector<SnapshotDataset> snapshot_datasets() {
  std::vector<SnapshotDataset> datasets;
  HostParticles<Dim>(0).for_each_field([&](const FieldInfo& info, auto& field) {
    if (info.snapshot == SnapshotForm::none) return;
    const int columns = snapshot_columns(field, info.snapshot);
    datasets.push_back({info.snapshot_name, columns, attribute_type(info.snapshot, columns),
                        std::string(info.name) == geometry_field});
  });
  for (const auto& d : derived_outputs<Dim>) datasets.push_back({d.name, 1, "Scalar", false});
  return datasets;
}

// The snapshot datasets of p, which holds rows [rows.first, rows.first + rows.count) of
// the whole state.
template <int Dim>
void write_snapshot_rows(hid_t file, const HostParticles<Dim>& p, const RowSlab& rows, const MaterialModel& model,
                         double time_s, long step) {
  const hsize_t n = static_cast<hsize_t>(p.n_owned), total = rows.total;
  std::vector<double> values;
  auto write = [&](const char* name, int columns) {
    if (columns == 1) write_rows(file, name, values.data(), {total}, rows);
    else write_rows(file, name, values.data(), {total, static_cast<hsize_t>(columns)}, rows);
  };
  p.for_each_field([&](const FieldInfo& info, auto& field) {
    if (info.snapshot == SnapshotForm::none) return;
    const int columns = snapshot_columns(field, info.snapshot);
    values.resize(n * columns);
    for (int i = 0; i < p.n_owned; ++i)
      for (int c = 0; c < columns; ++c) values[i * columns + c] = snapshot_value(field, i, c);
    write(info.snapshot_name, columns);
  });
  for (const auto& d : derived_outputs<Dim>) {
    values.resize(n);
    for (int i = 0; i < p.n_owned; ++i) values[i] = d.value(p, model, i);
    write(d.name, 1);
  }
  // The Polyvertex topology's connectivity: particle i is vertex i (XDMF readers such as
  // meshio need it spelled out).
  std::vector<int> vertex_index(n);
  for (hsize_t i = 0; i < n; ++i) vertex_index[i] = static_cast<int>(rows.first + i);
  write_rows(file, "vertex_index", vertex_index.data(), {total, 1}, rows);
  const double step_value = static_cast<double>(step);
  write_array(file, "time_s", &time_s, {1});
  write_array(file, "step", &step_value, {1});
}

}  // namespace

template <int Dim>
void write_snapshot(const std::string& path, const HostParticles<Dim>& p, const MaterialModel& model, double time_s,
                    long step) {
  Hdf5Image image;
  const auto n = static_cast<hsize_t>(p.n_owned);
  write_snapshot_rows(image.file(), p, {0, n, n}, model, time_s, step);
  image.save_atomically(path);
}

template <int Dim>
void write_snapshot_collectively(const std::string& path, FileWriters writers, const HostParticles<Dim>& block,
                                 long long first, long long total, const MaterialModel& model, double time_s,
                                 long step) {
  SharedHdf5File file(path, writers);
  write_snapshot_rows(file.file(), block,
                      {static_cast<hsize_t>(first), static_cast<hsize_t>(block.n_owned), static_cast<hsize_t>(total)},
                      model, time_s, step);
  file.finish();
}
template void write_snapshot_collectively<2>(const std::string&, FileWriters, const HostParticles<2>&, long long,
                                             long long, const MaterialModel&, double, long);
template void write_snapshot_collectively<3>(const std::string&, FileWriters, const HostParticles<3>&, long long,
                                             long long, const MaterialModel&, double, long);

template <int Dim>
std::string xdmf_for(const std::vector<SnapshotInfo>& snapshots) {
  static const std::vector<SnapshotDataset> datasets = snapshot_datasets<Dim>();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
    << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots) {
    const int n = s.particles;
    auto data_item = [&](const SnapshotDataset& f) {
      x << "   <DataItem Dimensions=\"" << n << (f.columns > 1 ? " " + std::to_string(f.columns) : "")
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << s.file << ":/" << f.name << "</DataItem>\n";
    };
    x << " <Grid Name=\"step_" << s.step << "\" GridType=\"Uniform\">\n"
      << "  <Time Value=\"" << std::setprecision(17) << s.time_s << "\"/>\n"
      << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n"
      << "   <DataItem Dimensions=\"" << n << " 1\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << s.file
      << ":/vertex_index</DataItem>\n"
      << "  </Topology>\n";
    for (const auto& f : datasets) {
      if (f.geometry) {
        x << "  <Geometry GeometryType=\"XYZ\">\n";
        data_item(f);
        x << "  </Geometry>\n";
      }
      x << "  <Attribute Name=\"" << f.name << "\" AttributeType=\"" << f.attribute << "\" Center=\"Node\">\n";
      data_item(f);
      x << "  </Attribute>\n";
    }
    x << " </Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  return x.str();
}

template void write_snapshot<2>(const std::string&, const HostParticles<2>&, const MaterialModel&, double, long);
template void write_snapshot<3>(const std::string&, const HostParticles<3>&, const MaterialModel&, double, long);
template std::string xdmf_for<2>(const std::vector<SnapshotInfo>&);
template std::string xdmf_for<3>(const std::vector<SnapshotInfo>&);

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string json_object(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string out = "{";
  for (size_t k = 0; k < fields.size(); ++k)
    out += (k ? ", " : "") + json_string(fields[k].first) + ": " + fields[k].second;
  return out + "}";
}

}  // namespace sphfrac
