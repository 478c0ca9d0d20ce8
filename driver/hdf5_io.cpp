#include "hdf5_io.hpp"

#include "atomic_file.hpp"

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

void write_typed(hid_t file, const std::string& name, hid_t type, const void* data,
                 const std::vector<hsize_t>& dims) {
  const hid_t space = dataspace(dims);
  const hid_t props = link_properties();
  const hid_t set = H5Dcreate2(file, name.c_str(), type, space, props, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = set < 0 ? -1 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (set >= 0) H5Dclose(set);
  H5Pclose(props);
  H5Sclose(space);
  if (status < 0) throw Hdf5Error("HDF5: cannot write dataset " + name);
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

template <class T>
void read_array(const Hdf5Reader& in, const std::string& name, T* data, const std::vector<hsize_t>& dims) {
  const auto stored = dataset_dims(in, name);
  if (stored != dims)
    throw Hdf5Error(in.path() + ": dataset " + name + " has shape " + dims_text(stored) + ", expected " +
                    dims_text(dims));
  const hid_t set = open_dataset(in, name);
  const herr_t status = H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(set);
  if (status < 0) throw Hdf5Error(in.path() + ": cannot read dataset " + name);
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
template void read_array<double>(const Hdf5Reader&, const std::string&, double*, const std::vector<hsize_t>&);
template void read_array<int>(const Hdf5Reader&, const std::string&, int*, const std::vector<hsize_t>&);
template void read_array<std::int64_t>(const Hdf5Reader&, const std::string&, std::int64_t*, const std::vector<hsize_t>&);

}  // namespace sphfrac
