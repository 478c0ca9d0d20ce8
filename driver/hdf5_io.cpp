#include "hdf5_io.hpp"

#include "atomic_file.hpp"

#include <stdexcept>

namespace sphfrac {
namespace {

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, int>) return H5T_NATIVE_INT;
  else {
    static_assert(std::is_same_v<T, std::int64_t>, "datasets hold double, int or int64");
    return H5T_NATIVE_INT64;
  }
}

// Creation properties that make missing parent groups.
hid_t link_properties() {
  const hid_t props = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(props, 1);
  return props;
}

hid_t dataspace(const std::vector<hsize_t>& dims) {
  return dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
}

// Rows [first, first + count) of a table of `dims` stored in `file_space`: sets `memory` to
// a dataspace of those rows and `selected` to them in (a copy of) file_space.
void select_rows(hid_t file_space, const std::vector<hsize_t>& dims, const RowSlab& rows, hid_t& memory,
                 hid_t& selected) {
  std::vector<hsize_t> local = dims, start(dims.size(), 0);
  local[0] = rows.count;
  start[0] = rows.first;
  memory = dataspace(local);
  selected = H5Scopy(file_space);
  H5Sselect_hyperslab(selected, H5S_SELECT_SET, start.data(), nullptr, local.data(), nullptr);
}

// -1 for a file of one process; else this process's rank in the file's communicator
// (a file written collectively through MPI-IO).
int collective_rank(hid_t file) {
#ifdef SPHFRAC_MPI
  const hid_t access = H5Fget_access_plist(file);
  int rank = -1;
  if (H5Pget_driver(access) == H5FD_MPIO) {
    MPI_Comm comm = MPI_COMM_NULL;
    MPI_Info info = MPI_INFO_NULL;
    H5Pget_fapl_mpio(access, &comm, &info);
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_free(&comm);
    if (info != MPI_INFO_NULL) MPI_Info_free(&info);
  }
  H5Pclose(access);
  return rank;
#else
  (void)file;
  return -1;
#endif
}

// Creates the dataset `name` of `dims` and writes `rows` of it from data (rows == nullptr:
// all of it, by rank 0 alone when the file is written collectively).
void write_typed(hid_t file, const std::string& name, hid_t type, const void* data, const std::vector<hsize_t>& dims,
                 const RowSlab* rows = nullptr) {
  const int rank = collective_rank(file);
  const hid_t space = dataspace(dims);
  const hid_t props = link_properties();
  const hid_t set = H5Dcreate2(file, name.c_str(), type, space, props, H5P_DEFAULT, H5P_DEFAULT);
  hid_t memory = H5S_ALL, selected = H5S_ALL;
  if (rows) {  // this process's rows of the table
    select_rows(space, dims, *rows, memory, selected);
  } else if (rank > 0) {  // rank 0 writes what every process holds alike
    memory = dataspace(dims);
    selected = H5Scopy(space);
    H5Sselect_none(memory);
    H5Sselect_none(selected);
  }
  const hid_t transfer = H5Pcreate(H5P_DATASET_XFER);
#ifdef SPHFRAC_MPI
  if (rank >= 0) H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
#endif
  const herr_t status = set < 0 ? -1 : H5Dwrite(set, type, memory, selected, transfer, data);
  H5Pclose(transfer);
  if (memory != H5S_ALL) H5Sclose(memory);
  if (selected != H5S_ALL) H5Sclose(selected);
  if (set >= 0) H5Dclose(set);
  H5Pclose(props);
  H5Sclose(space);
  if (status < 0) throw Hdf5Error("HDF5: cannot write dataset " + name);
}

// A slab of rows must lie inside its table.
void check_fits(const std::string& name, const std::vector<hsize_t>& dims, const RowSlab& rows) {
  if (dims.empty() || dims[0] != rows.total || rows.first + rows.count > rows.total)
    throw std::logic_error("HDF5: rows " + std::to_string(rows.first) + " + " + std::to_string(rows.count) +
                           " of " + std::to_string(rows.total) + " do not fit dataset " + name);
}

// Opens a dataset of in, or throws naming it.
hid_t open_dataset(const Hdf5Reader& in, const std::string& name) {
  if (!in.has(name)) throw Hdf5Error(in.path() + ": no dataset " + name);
  const hid_t set = H5Dopen2(in.file(), name.c_str(), H5P_DEFAULT);
  if (set < 0) throw Hdf5Error(in.path() + ": cannot open dataset " + name);
  return set;
}

std::string dims_text(const std::vector<hsize_t>& dims) {
  std::string s = "(";
  for (size_t k = 0; k < dims.size(); ++k) s += (k ? ", " : "") + std::to_string(dims[k]);
  return s + ")";
}

}  // namespace

Hdf5Image::Hdf5Image() {
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(access, 1 << 20, 0);  // in memory only; the image is written by us
  // A name of its own: HDF5 tracks open files by name, even in memory.
  static int images = 0;
  const std::string name = "sphfrac-image-" + std::to_string(++images) + ".h5";
  file_ = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  if (file_ < 0) throw Hdf5Error("HDF5: cannot create an in-memory file");
}

Hdf5Image::~Hdf5Image() {
  if (file_ >= 0) H5Fclose(file_);
}

void Hdf5Image::save_atomically(const std::string& path) {
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw Hdf5Error("HDF5: cannot flush " + path);
  const ssize_t size = H5Fget_file_image(file_, nullptr, 0);
  if (size < 0) throw Hdf5Error("HDF5: cannot take the image of " + path);
  std::vector<char> bytes(static_cast<size_t>(size));
  if (H5Fget_file_image(file_, bytes.data(), bytes.size()) != size) throw Hdf5Error("HDF5: cannot copy " + path);
  write_bytes_atomically(path, bytes.data(), bytes.size());
}

#ifdef SPHFRAC_MPI
ParallelHdf5File::ParallelHdf5File(const std::string& path, MPI_Comm comm) : path_(path), comm_(comm) {
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL);
  H5Pset_all_coll_metadata_ops(access, 1);
  H5Pset_coll_metadata_write(access, 1);
  file_ = H5Fcreate((path + ".partial").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  if (file_ < 0) throw Hdf5Error("HDF5: cannot create " + path + ".partial on every process");
}

ParallelHdf5File::~ParallelHdf5File() {
  if (file_ >= 0) H5Fclose(file_);
}

void ParallelHdf5File::finish() {
  const herr_t closed = H5Fclose(file_);
  file_ = -1;
  if (closed < 0) throw Hdf5Error("HDF5: cannot close " + path_ + ".partial");
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) rename_durably(path_ + ".partial", path_);
  MPI_Barrier(comm_);  // the file is complete under its name on every process's return
}
#endif

#ifdef SPHFRAC_MPI
SharedHdf5File::SharedHdf5File(const std::string& path, FileWriters writers) : file_(path, writers) {}
hid_t SharedHdf5File::file() const { return file_.file(); }
void SharedHdf5File::finish() { file_.finish(); }
#else
SharedHdf5File::SharedHdf5File(const std::string& path, FileWriters) : path_(path) {}
hid_t SharedHdf5File::file() const { return image_.file(); }
void SharedHdf5File::finish() { image_.save_atomically(path_); }
#endif

Hdf5Reader::Hdf5Reader(const std::string& path) : path_(path) {
  H5E_BEGIN_TRY { file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT); }
  H5E_END_TRY;
  if (file_ < 0) throw Hdf5Error("cannot open " + path + " as an HDF5 file");
}

Hdf5Reader::~Hdf5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool Hdf5Reader::has(const std::string& name) const {
  // Every link on the way must exist before the next one may be asked about.
  for (size_t slash = name.find('/', 1); ; slash = name.find('/', slash + 1)) {
    const std::string prefix = name.substr(0, slash);
    htri_t exists = 0;
    H5E_BEGIN_TRY { exists = H5Lexists(file_, prefix.c_str(), H5P_DEFAULT); }
    H5E_END_TRY;
    if (exists <= 0) return false;
    if (slash == std::string::npos) return true;
  }
}

template <class T>
void write_array(hid_t file, const std::string& name, const T* data, const std::vector<hsize_t>& dims) {
  write_typed(file, name, native_type<T>(), data, dims);
}

template <class T>
void write_rows(hid_t file, const std::string& name, const T* data, const std::vector<hsize_t>& dims,
                const RowSlab& rows) {
  check_fits(name, dims, rows);
  write_typed(file, name, native_type<T>(), data, dims, &rows);
}

void write_string(hid_t file, const std::string& name, const std::string& text) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, text.empty() ? 1 : text.size());
  const std::string padded = text.empty() ? std::string(1, '\0') : text;
  write_typed(file, name, type, padded.data(), {});
  H5Tclose(type);
}

std::vector<hsize_t> dataset_dims(const Hdf5Reader& in, const std::string& name) {
  const hid_t set = open_dataset(in, name);
  const hid_t space = H5Dget_space(set);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(rank > 0 ? static_cast<size_t>(rank) : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims;
}

namespace {

// The whole dataset, or (rows) only rows [first, first + count) of its first axis.
template <class T>
void read_typed(const Hdf5Reader& in, const std::string& name, T* data, const std::vector<hsize_t>& dims,
                const RowSlab* rows) {
  const auto stored = dataset_dims(in, name);
  if (stored != dims)
    throw Hdf5Error(in.path() + ": dataset " + name + " has shape " + dims_text(stored) + ", expected " +
                    dims_text(dims));
  const hid_t set = open_dataset(in, name);
  hid_t memory = H5S_ALL, selected = H5S_ALL;
  if (rows) {
    const hid_t space = H5Dget_space(set);
    select_rows(space, dims, *rows, memory, selected);
    H5Sclose(space);
  }
  const herr_t status = H5Dread(set, native_type<T>(), memory, selected, H5P_DEFAULT, data);
  if (memory != H5S_ALL) H5Sclose(memory);
  if (selected != H5S_ALL) H5Sclose(selected);
  H5Dclose(set);
  if (status < 0) throw Hdf5Error(in.path() + ": cannot read dataset " + name);
}

}  // namespace

template <class T>
void read_array(const Hdf5Reader& in, const std::string& name, T* data, const std::vector<hsize_t>& dims) {
  read_typed(in, name, data, dims, nullptr);
}

template <class T>
void read_rows(const Hdf5Reader& in, const std::string& name, T* data, const std::vector<hsize_t>& dims,
               const RowSlab& rows) {
  check_fits(name, dims, rows);
  read_typed(in, name, data, dims, &rows);
}

std::string read_string(const Hdf5Reader& in, const std::string& name) {
  const hid_t set = open_dataset(in, name);
  const hid_t type = H5Dget_type(set);
  const bool is_string = H5Tget_class(type) == H5T_STRING && !H5Tis_variable_str(type);
  const size_t size = H5Tget_size(type);
  std::string text(size, '\0');
  const herr_t status = is_string ? H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) : -1;
  H5Tclose(type);
  H5Dclose(set);
  if (status < 0) throw Hdf5Error(in.path() + ": dataset " + name + " is not a fixed-length string");
  return text.substr(0, text.find('\0'));
}

template void write_array<double>(hid_t, const std::string&, const double*, const std::vector<hsize_t>&);
template void write_array<int>(hid_t, const std::string&, const int*, const std::vector<hsize_t>&);
template void write_array<std::int64_t>(hid_t, const std::string&, const std::int64_t*, const std::vector<hsize_t>&);
template void write_rows<double>(hid_t, const std::string&, const double*, const std::vector<hsize_t>&,
                                  const RowSlab&);
template void write_rows<int>(hid_t, const std::string&, const int*, const std::vector<hsize_t>&, const RowSlab&);
template void write_rows<std::int64_t>(hid_t, const std::string&, const std::int64_t*, const std::vector<hsize_t>&,
                                       const RowSlab&);
template void read_array<double>(const Hdf5Reader&, const std::string&, double*, const std::vector<hsize_t>&);
template void read_array<int>(const Hdf5Reader&, const std::string&, int*, const std::vector<hsize_t>&);
template void read_array<std::int64_t>(const Hdf5Reader&, const std::string&, std::int64_t*, const std::vector<hsize_t>&);
template void read_rows<double>(const Hdf5Reader&, const std::string&, double*, const std::vector<hsize_t>&,
                                 const RowSlab&);
template void read_rows<int>(const Hdf5Reader&, const std::string&, int*, const std::vector<hsize_t>&, const RowSlab&);
template void read_rows<std::int64_t>(const Hdf5Reader&, const std::string&, std::int64_t*, const std::vector<hsize_t>&,
                                      const RowSlab&);

}  // namespace sphfrac
