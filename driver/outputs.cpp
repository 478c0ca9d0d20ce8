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

using HostParticles = Particles<Kokkos::HostSpace, 2>;

// One snapshot dataset: its name, columns (1 = scalar; 2-D vectors are padded to 3 for
// ParaView), how XDMF describes it, and the value of particle i, column c.
struct SnapshotField {
  const char* name;
  int columns;
  const char* attribute;  // XDMF AttributeType
  bool geometry;          // also the grid's geometry (the current positions)
  double (*value)(const HostParticles&, const MaterialModel&, int i, int c);
};

// Per-particle crack type: 0 none, 1 tensile crack, 2 shear localisation, 3 shear first
// and a tensile crack later.
double crack_type(const HostParticles& p, int i) {
  const bool tensile = p.tensile_crack_step(i) >= 0, shear = p.shear_crack_step(i) >= 0;
  return shear ? (tensile ? 3.0 : 2.0) : (tensile ? 1.0 : 0.0);
}
double padded(double x, double y, int c) { return c == 0 ? x : c == 1 ? y : 0.0; }

// The one list of what a snapshot holds: write_snapshot writes it, xdmf_for lists it.
const SnapshotField snapshot_fields[] = {
    {"position_m", 3, "Vector", true, [](const HostParticles& p, const MaterialModel&, int i, int c) {
       return padded(p.x(i, 0), p.x(i, 1), c); }},
    {"reference_position_m", 3, "Vector", false, [](const HostParticles& p, const MaterialModel&, int i, int c) {
       return padded(p.x_initial(i, 0), p.x_initial(i, 1), c); }},
    {"velocity_m_s", 3, "Vector", false, [](const HostParticles& p, const MaterialModel&, int i, int c) {
       return padded(p.v(i, 0), p.v(i, 1), c); }},
    {"stress_xx_yy_xy_zz_Pa", 4, "Matrix", false,
     [](const HostParticles& p, const MaterialModel&, int i, int c) { return p.stress(i, c); }},
    {"damage", 1, "Scalar", false, [](const HostParticles& p, const MaterialModel& m, int i, int) { return damage_at<2>(m, p, i); }},
    {"plastic_multiplier", 1, "Scalar", false,
     [](const HostParticles& p, const MaterialModel&, int i, int) { return p.plastic_multiplier(i); }},
    {"density_kg_m3", 1, "Scalar", false, [](const HostParticles& p, const MaterialModel&, int i, int) { return p.rho(i); }},
    {"kind", 1, "Scalar", false, [](const HostParticles& p, const MaterialModel&, int i, int) { return double(p.kind(i)); }},
    {"id", 1, "Scalar", false, [](const HostParticles& p, const MaterialModel&, int i, int) { return double(p.id(i)); }},
    {"crack_type", 1, "Scalar", false, [](const HostParticles& p, const MaterialModel&, int i, int) { return crack_type(p, i); }},
    {"tensile_crack_time_s", 1, "Scalar", false,
     [](const HostParticles& p, const MaterialModel&, int i, int) { return p.tensile_crack_time(i); }},
    {"shear_crack_time_s", 1, "Scalar", false,
     [](const HostParticles& p, const MaterialModel&, int i, int) { return p.shear_crack_time(i); }},
    {"tensile_crack_step", 1, "Scalar", false,
     [](const HostParticles& p, const MaterialModel&, int i, int) { return double(p.tensile_crack_step(i)); }},
    {"shear_crack_step", 1, "Scalar", false,
     [](const HostParticles& p, const MaterialModel&, int i, int) { return double(p.shear_crack_step(i)); }},
    {"crack_position_m", 3, "Vector", false, [](const HostParticles& p, const MaterialModel&, int i, int c) {
       return padded(p.crack_position(i, 0), p.crack_position(i, 1), c); }},
    {"crack_principal_stress_Pa", 3, "Vector", false,
     [](const HostParticles& p, const MaterialModel&, int i, int c) { return p.crack_principal_stress(i, c); }},
};

}  // namespace

void write_snapshot(const std::string& path, const HostParticles& p, const MaterialModel& model, double time_s,
                    long step) {
  Hdf5Image image;
  const hsize_t n = static_cast<hsize_t>(p.count);
  std::vector<double> values;
  for (const auto& f : snapshot_fields) {
    values.resize(n * f.columns);
    for (int i = 0; i < p.count; ++i)
      for (int c = 0; c < f.columns; ++c) values[i * f.columns + c] = f.value(p, model, i, c);
    if (f.columns == 1) write_array(image.file(), f.name, values.data(), {n});
    else write_array(image.file(), f.name, values.data(), {n, static_cast<hsize_t>(f.columns)});
  }
  // The Polyvertex topology's connectivity: particle i is vertex i (XDMF readers such as
  // meshio need it spelled out).
  std::vector<int> vertex_index(n);
  for (int i = 0; i < p.count; ++i) vertex_index[i] = i;
  write_array(image.file(), "vertex_index", vertex_index.data(), {n, 1});
  const double step_value = static_cast<double>(step);
  write_array(image.file(), "time_s", &time_s, {1});
  write_array(image.file(), "step", &step_value, {1});
  image.save_atomically(path);
}

std::string xdmf_for(const std::vector<SnapshotInfo>& snapshots) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
    << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots) {
    const int n = s.particles;
    auto data_item = [&](const SnapshotField& f) {
      x << "   <DataItem Dimensions=\"" << n << (f.columns > 1 ? " " + std::to_string(f.columns) : "")
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << s.file << ":/" << f.name << "</DataItem>\n";
    };
    x << " <Grid Name=\"step_" << s.step << "\" GridType=\"Uniform\">\n"
      << "  <Time Value=\"" << std::setprecision(17) << s.time_s << "\"/>\n"
      << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n"
      << "   <DataItem Dimensions=\"" << n << " 1\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << s.file
      << ":/vertex_index</DataItem>\n"
      << "  </Topology>\n";
    for (const auto& f : snapshot_fields) {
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
