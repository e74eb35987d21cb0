#include "Hdf5File.hpp"

namespace rheodrum {

namespace {
// HDF5 prints its own error stack by default; we report through exceptions instead.
void silence_hdf5() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}
void check(herr_t status, const std::string& what) {
  if (status < 0) throw Hdf5Error(what);
}
hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw Hdf5Error(what);
  return id;
}
}  // namespace

Hdf5File Hdf5File::create(const std::string& path) {
  silence_hdf5();
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  return Hdf5File(Hdf5Handle(checked(f, path + ": cannot create HDF5 file"), H5Fclose), path);
}

Hdf5File Hdf5File::open_read(const std::string& path) {
  silence_hdf5();
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  return Hdf5File(Hdf5Handle(checked(f, path + ": cannot open HDF5 file"), H5Fclose), path);
}

void Hdf5File::close() {
  if (file_.get() >= 0) check(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), path_ + ": cannot flush");
  file_ = Hdf5Handle();
}

void Hdf5File::create_group(const std::string& name) {
  Hdf5Handle g(checked(H5Gcreate2(file_.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       path_ + ": cannot create group " + name),
               H5Gclose);
}

void Hdf5File::write_raw(const std::string& name, hid_t type, const void* data, const std::vector<hsize_t>& dims) {
  hsize_t total = 1;
  for (const hsize_t d : dims) total *= d;
  Hdf5Handle space(checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), path_ + ": dataspace"),
                   H5Sclose);
  Hdf5Handle dcpl(checked(H5Pcreate(H5P_DATASET_CREATE), path_ + ": property list"), H5Pclose);
  check(H5Pset_obj_track_times(dcpl.get(), false), path_ + ": property list");
  Hdf5Handle set(checked(H5Dcreate2(file_.get(), name.c_str(), type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                         path_ + ": cannot create dataset " + name),
                 H5Dclose);
  if (total > 0) check(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path_ + ": cannot write " + name);
}

namespace {
std::vector<hsize_t> shape(std::size_t rows, std::size_t cols) {
  return cols == 1 ? std::vector<hsize_t>{rows} : std::vector<hsize_t>{rows, cols};
}
}  // namespace

void Hdf5File::write(const std::string& name, const std::vector<double>& d, const std::vector<std::size_t>& dims) {
  std::vector<hsize_t> h(dims.begin(), dims.end());
  std::size_t total = 1;
  for (const auto n : dims) total *= n;
  if (d.size() != total) throw Hdf5Error(path_ + ": " + name + ": data size does not match its shape");
  write_raw(name, H5T_NATIVE_DOUBLE, d.data(), h);
}

void Hdf5File::write(const std::string& name, const std::vector<double>& d, std::size_t rows, std::size_t cols) {
  if (d.size() != rows * cols) throw Hdf5Error(path_ + ": " + name + ": data size does not match its shape");
  write_raw(name, H5T_NATIVE_DOUBLE, d.data(), shape(rows, cols));
}

void Hdf5File::write(const std::string& name, const std::vector<std::int64_t>& d, std::size_t rows, std::size_t cols) {
  if (d.size() != rows * cols) throw Hdf5Error(path_ + ": " + name + ": data size does not match its shape");
  write_raw(name, H5T_NATIVE_INT64, d.data(), shape(rows, cols));
}

Hdf5Handle Hdf5File::open_object(const std::string& object) const {
  return Hdf5Handle(checked(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), path_ + ": no object " + object),
                    H5Oclose);
}

namespace {
void scalar_attribute(hid_t object, const std::string& path, const std::string& name, hid_t type, const void* value) {
  Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Hdf5Handle a(checked(H5Acreate2(object, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                       path + ": attribute " + name),
               H5Aclose);
  check(H5Awrite(a.get(), type, value), path + ": attribute " + name);
}
}  // namespace

void Hdf5File::attribute(const std::string& object, const std::string& name, double value) {
  scalar_attribute(open_object(object).get(), path_, name, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5File::attribute(const std::string& object, const std::string& name, std::int64_t value) {
  scalar_attribute(open_object(object).get(), path_, name, H5T_NATIVE_INT64, &value);
}

void Hdf5File::attribute(const std::string& object, const std::string& name, const std::string& value) {
  Hdf5Handle o = open_object(object);
  // Variable-length UTF-8 string: what h5py reads as str.
  Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type.get(), H5T_VARIABLE), path_ + ": string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), path_ + ": string type");
  Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Hdf5Handle a(checked(H5Acreate2(o.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                       path_ + ": attribute " + name),
               H5Aclose);
  const char* p = value.c_str();
  check(H5Awrite(a.get(), type.get(), &p), path_ + ": attribute " + name);
}

std::vector<std::string> Hdf5File::group_names(const std::string& group) const {
  struct Collect {
    static herr_t add(hid_t g, const char* name, const H5L_info_t*, void* out) {
      const hid_t o = H5Oopen(g, name, H5P_DEFAULT);
      if (o < 0) return 0;
      if (H5Iget_type(o) == H5I_GROUP) static_cast<std::vector<std::string>*>(out)->push_back(name);
      H5Oclose(o);
      return 0;
    }
  };
  std::vector<std::string> out;
  Hdf5Handle g(checked(H5Gopen2(file_.get(), group.c_str(), H5P_DEFAULT), path_ + ": no group " + group), H5Gclose);
  check(H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, &Collect::add, &out), path_ + ": cannot list " + group);
  return out;
}

bool Hdf5File::exists(const std::string& name) const {
  return H5Lexists(file_.get(), name.c_str(), H5P_DEFAULT) > 0;
}

bool Hdf5File::has_attribute(const std::string& object, const std::string& name) const {
  return H5Aexists_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

namespace {
template <class T>
std::vector<T> read_dataset(hid_t file, const std::string& path, const std::string& name, hid_t type, std::size_t& rows,
                            std::size_t& cols) {
  Hdf5Handle set(checked(H5Dopen2(file, name.c_str(), H5P_DEFAULT), path + ": no dataset " + name), H5Dclose);
  Hdf5Handle space(H5Dget_space(set.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 8) throw Hdf5Error(path + ": " + name + " has an unexpected rank");
  hsize_t dims[8] = {0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  rows = dims[0];  // higher ranks read flat: cols = product of the other extents
  cols = 1;
  for (int k = 1; k < rank; ++k) cols *= dims[k];
  std::vector<T> out(rows * cols);
  if (!out.empty()) check(H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), path + ": cannot read " + name);
  return out;
}
}  // namespace

std::vector<double> Hdf5File::read_doubles(const std::string& name, std::size_t& rows, std::size_t& cols) const {
  return read_dataset<double>(file_.get(), path_, name, H5T_NATIVE_DOUBLE, rows, cols);
}

std::vector<std::int64_t> Hdf5File::read_int64(const std::string& name, std::size_t& rows, std::size_t& cols) const {
  return read_dataset<std::int64_t>(file_.get(), path_, name, H5T_NATIVE_INT64, rows, cols);
}

double Hdf5File::read_double_attribute(const std::string& object, const std::string& name) const {
  Hdf5Handle o = open_object(object);
  Hdf5Handle a(checked(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), path_ + ": no attribute " + name), H5Aclose);
  double v = 0;
  check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v), path_ + ": cannot read attribute " + name);
  return v;
}

std::string Hdf5File::read_string_attribute(const std::string& object, const std::string& name) const {
  Hdf5Handle o = open_object(object);
  Hdf5Handle a(checked(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), path_ + ": no attribute " + name), H5Aclose);
  Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type.get(), H5T_VARIABLE), path_ + ": string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), path_ + ": string type");
  char* p = nullptr;
  check(H5Aread(a.get(), type.get(), &p), path_ + ": cannot read attribute " + name);
  std::string out = p ? p : "";
  H5free_memory(p);
  return out;
}

}  // namespace rheodrum
