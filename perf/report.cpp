#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace sphfrac::bench {
namespace {

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

std::string cell(const std::optional<double>& value, const char* pattern, double scale = 1.0) {
  return value ? format(pattern, *value * scale) : "-";
}

std::string json_number(double value) {
  return std::isfinite(value) ? format("%.6g", value) : "null";
}

std::string json_number(const std::optional<double>& value) {
  return value ? json_number(*value) : "null";
}

}  // namespace

void print_table_header(std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%-23s %-7s %3s %3s %3s %9s %6s %11s %11s %11s %7s %7s %7s\n",
                "benchmark", "backend", "thr", "rk", "dim", "particles", "nbrs", "seconds", "Mpart-st/s",
                "Mpairs/s", "GB/s", "share", "/gather");
  out << line;
}

void print_table_row(std::ostream& out, const Measurement& m) {
  char line[256];
  std::snprintf(line, sizeof line, "%-23s %-7s %3d %3d %3s %9ld %6s %11.4e %11.3f %11s %7s %7s %7s\n",
                m.benchmark.c_str(), m.backend.c_str(), m.threads, m.ranks,
                m.benchmark == "stream_triad" ? "-" : std::to_string(m.dimension).c_str(), m.particles,
                cell(m.mean_neighbors, "%.1f").c_str(), m.seconds, m.particle_steps_per_s() * 1e-6,
                cell(m.pair_interactions_per_s, "%.1f", 1e-6).c_str(),
                cell(m.gb_per_s, "%.2f").c_str(), cell(m.share_of_step, "%.3f").c_str(),
                cell(m.ratio_to_gather_only, "%.3f").c_str());
  out << line << std::flush;
}

void write_json(const std::string& path, const std::vector<Measurement>& measurements) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "[\n";
  for (size_t k = 0; k < measurements.size(); ++k) {
    const Measurement& m = measurements[k];
    out << "  {\"benchmark\": \"" << m.benchmark << "\", \"backend\": \"" << m.backend
        << "\", \"threads\": " << m.threads << ", \"ranks\": " << m.ranks
        << ", \"dimension\": " << (m.benchmark == "stream_triad" ? "null" : std::to_string(m.dimension))
        << ", \"particles\": " << m.particles
        << ", \"mean_neighbors\": " << json_number(m.mean_neighbors)
        << ", \"seconds\": " << json_number(m.seconds)
        << ", \"particle_steps_per_s\": " << json_number(m.particle_steps_per_s())
        << ", \"particle_steps_per_s_per_rank\": " << json_number(m.particle_steps_per_s_per_rank())
        << ", \"pair_interactions_per_s\": " << json_number(m.pair_interactions_per_s)
        << ", \"gb_per_s\": " << json_number(m.gb_per_s)
        << ", \"ratio_to_gather_only\": " << json_number(m.ratio_to_gather_only) << "}"
        << (k + 1 < measurements.size() ? ",\n" : "\n");
  }
  out << "]\n";
  if (!out) throw std::runtime_error("error while writing " + path);
}

}  // namespace sphfrac::bench
