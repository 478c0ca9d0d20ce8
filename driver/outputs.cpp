#include "outputs.hpp"

#include "hdf5_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sphfrac {

void write_snapshot(const std::string& path, const Particles<Kokkos::HostSpace, 2>& p,
                    const MaterialModel& model, double time_s, long step) {
  Hdf5Image image;
  const hsize_t n = static_cast<hsize_t>(p.count);
  std::vector<double> xyz(3 * n), vel(3 * n), stress(4 * n), damage(n), kappa(n), kind(n), id(n), rho(n),
      tensile_time(n), shear_time(n);
  for (hsize_t k = 0; k < n; ++k) {
    const int i = static_cast<int>(k);
    xyz[3 * k] = p.x(i, 0);
    xyz[3 * k + 1] = p.x(i, 1);
    xyz[3 * k + 2] = 0.0;
    vel[3 * k] = p.v(i, 0);
    vel[3 * k + 1] = p.v(i, 1);
    vel[3 * k + 2] = 0.0;
    for (int c = 0; c < 4; ++c) stress[4 * k + c] = p.stress(i, c);
    damage[k] = damage_at<2>(model, p, i);
    kappa[k] = p.plastic_multiplier(i);
    kind[k] = p.kind(i);
    id[k] = p.id(i);
    rho[k] = p.rho(i);
    tensile_time[k] = p.tensile_crack_time(i);
    shear_time[k] = p.shear_crack_time(i);
  }
  const hid_t file = image.file();
  write_array(file, "position_m", xyz.data(), {n, 3});
  write_array(file, "velocity_m_s", vel.data(), {n, 3});
  write_array(file, "stress_xx_yy_xy_zz_Pa", stress.data(), {n, 4});
  write_array(file, "damage", damage.data(), {n});
  write_array(file, "plastic_multiplier", kappa.data(), {n});
  write_array(file, "kind", kind.data(), {n});
  write_array(file, "id", id.data(), {n});
  write_array(file, "density_kg_m3", rho.data(), {n});
  write_array(file, "tensile_crack_time_s", tensile_time.data(), {n});
  write_array(file, "shear_crack_time_s", shear_time.data(), {n});
  const double step_value = static_cast<double>(step);
  write_array(file, "time_s", &time_s, {1});
  write_array(file, "step", &step_value, {1});
  image.save_atomically(path);
}

std::string xdmf_for(const std::vector<SnapshotInfo>& snapshots) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
    << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots) {
    const int n = s.particles;
    auto item = [&](const char* name, const char* set, int columns, const char* type) {
      x << "  <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n"
        << "   <DataItem Dimensions=\"" << n << (columns > 1 ? " " + std::to_string(columns) : "")
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << s.file << ":/" << set
        << "</DataItem>\n  </Attribute>\n";
    };
    x << " <Grid Name=\"step_" << s.step << "\" GridType=\"Uniform\">\n"
      << "  <Time Value=\"" << s.time_s << "\"/>\n"
      << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
      << "  <Geometry GeometryType=\"XYZ\">\n   <DataItem Dimensions=\"" << n
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << s.file
      << ":/position_m</DataItem>\n  </Geometry>\n";
    item("velocity_m_s", "velocity_m_s", 3, "Vector");
    item("damage", "damage", 1, "Scalar");
    item("plastic_multiplier", "plastic_multiplier", 1, "Scalar");
    item("kind", "kind", 1, "Scalar");
    item("stress_xx_yy_xy_zz_Pa", "stress_xx_yy_xy_zz_Pa", 4, "Matrix");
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
