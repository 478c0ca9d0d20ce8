#pragma once
// Thin HDF5 helpers for snapshots and checkpoints: files are built in memory and written
// whole through write_bytes_atomically, or (MPI builds) written collectively with parallel
// HDF5; reads check every dataset's shape and name the dataset when something is missing
// or wrong.
#ifdef SPHFRAC_MPI
#include <mpi.h>
#endif
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphfrac {

// A file that cannot be used as asked (missing dataset, wrong shape, not HDF5).
struct Hdf5Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An HDF5 file held in memory until save_atomically.
class Hdf5Image {
 public:
  Hdf5Image();
  ~Hdf5Image();
  Hdf5Image(const Hdf5Image&) = delete;
  Hdf5Image& operator=(const Hdf5Image&) = delete;
  hid_t file() const { return file_; }
  void save_atomically(const std::string& path);

 private:
  hid_t file_ = -1;
};

#ifdef SPHFRAC_MPI
// An HDF5 file written collectively by every process of `comm` through MPI-IO (parallel
// HDF5): every process makes the same calls in the same order. Written to path.partial;
// finish() closes it and renames it to path, so a killed run leaves only .partial files
// (removed at the next restart) beside complete ones.
class ParallelHdf5File {
 public:
  ParallelHdf5File(const std::string& path, MPI_Comm comm);
  ~ParallelHdf5File();
  ParallelHdf5File(const ParallelHdf5File&) = delete;
  ParallelHdf5File& operator=(const ParallelHdf5File&) = delete;
  hid_t file() const { return file_; }
  void finish();

 private:
  std::string path_;
  MPI_Comm comm_;
  hid_t file_ = -1;
};
#endif

// The processes that write one file together, each its block of rows (RowSlab): the
// communicator in MPI builds, the one process in others.
#ifdef SPHFRAC_MPI
using FileWriters = MPI_Comm;
#else
struct FileWriters {};
#endif

// A file its FileWriters write together: through parallel HDF5 in MPI builds
// (ParallelHdf5File), else built in memory and written whole (Hdf5Image); complete under
// its name once finish() returns.
class SharedHdf5File {
 public:
  SharedHdf5File(const std::string& path, FileWriters writers);
  hid_t file() const;
  void finish();

 private:
#ifdef SPHFRAC_MPI
  ParallelHdf5File file_;
#else
  std::string path_;
  Hdf5Image image_;
#endif
};

// An HDF5 file opened read-only.
class Hdf5Reader {
 public:
  explicit Hdf5Reader(const std::string& path);
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;
  hid_t file() const { return file_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& name) const;

 private:
  hid_t file_ = -1;
  std::string path_;
};

// Datasets of `dims` (row-major) under a slash-separated name; groups are made as needed.
template <class T>
void write_array(hid_t file, const std::string& name, const T* data, const std::vector<hsize_t>& dims);
// Rows [first, first + count) of a per-particle table of `total` rows: the part of it this
// process writes (all of it on one process).
struct RowSlab {
  hsize_t first = 0, count = 0, total = 0;
};
// A table of dims (dims[0] == rows.total) of which data holds rows.count rows. In a file
// written collectively each process passes its own slab; write_array's data is written
// by rank 0 alone there.
template <class T>
void write_rows(hid_t file, const std::string& name, const T* data, const std::vector<hsize_t>& dims,
                const RowSlab& rows);
template <class T>
void write_scalar(hid_t file, const std::string& name, T value) {
  write_array(file, name, &value, {});
}
void write_string(hid_t file, const std::string& name, const std::string& text);

// Reads a dataset that must have exactly `dims`.
template <class T>
void read_array(const Hdf5Reader& in, const std::string& name, T* data, const std::vector<hsize_t>& dims);
template <class T>
T read_scalar(const Hdf5Reader& in, const std::string& name) {
  T value{};
  read_array(in, name, &value, {});
  return value;
}
// Rows [rows.first, rows.first + rows.count) of a dataset that must have exactly `dims`
// (dims[0] == rows.total) into data (rows.count rows).
template <class T>
void read_rows(const Hdf5Reader& in, const std::string& name, T* data, const std::vector<hsize_t>& dims,
               const RowSlab& rows);
std::string read_string(const Hdf5Reader& in, const std::string& name);
// The dimensions of a dataset (for tables whose length is stored by their shape).
std::vector<hsize_t> dataset_dims(const Hdf5Reader& in, const std::string& name);

}  // namespace sphfrac
