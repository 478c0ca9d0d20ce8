#include "outputs.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sphfrac {

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp);
}

namespace {

void write_dataset(hid_t file, const char* name, const std::vector<double>& data, hsize_t rows,
                   hsize_t columns) {
  const hsize_t dims[2] = {rows, columns};
  const hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
  const hid_t set = H5Dcreate2(file, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(set);
  H5Sclose(space);
  if (set < 0 || status < 0) throw std::runtime_error(std::string("HDF5: cannot write dataset ") + name);
}

}  // namespace

void write_snapshot(const std::string& path, const Particles<Kokkos::HostSpace, 2>& p,
                    const MaterialModel& model, double time_s, long step) {
  const std::string tmp = path + ".tmp";
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("HDF5: cannot create " + tmp);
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
  write_dataset(file, "position_m", xyz, n, 3);
  write_dataset(file, "velocity_m_s", vel, n, 3);
  write_dataset(file, "stress_xx_yy_xy_zz_Pa", stress, n, 4);
  write_dataset(file, "damage", damage, n, 1);
  write_dataset(file, "plastic_multiplier", kappa, n, 1);
  write_dataset(file, "kind", kind, n, 1);
  write_dataset(file, "id", id, n, 1);
  write_dataset(file, "density_kg_m3", rho, n, 1);
  write_dataset(file, "tensile_crack_time_s", tensile_time, n, 1);
  write_dataset(file, "shear_crack_time_s", shear_time, n, 1);
  write_dataset(file, "time_s", {time_s}, 1, 1);
  write_dataset(file, "step", {static_cast<double>(step)}, 1, 1);
  H5Fclose(file);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp);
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
