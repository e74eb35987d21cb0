#pragma once
// Thin RAII helpers over the HDF5 C API: just what the snapshot writer and readers need.
// Datasets are written without modification times, so identical states give identical files.
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace rheodrum {

class Hdf5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Owns one hid_t and closes it with the matching H5*close.
class Hdf5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Hdf5Handle() = default;
  Hdf5Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Hdf5Handle(Hdf5Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Hdf5Handle& operator=(Hdf5Handle&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;
  ~Hdf5Handle() {
    if (id_ >= 0 && close_) close_(id_);
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

class Hdf5File {
 public:
  static Hdf5File create(const std::string& path);  // truncates
  static Hdf5File open_read(const std::string& path);

  void create_group(const std::string& name);
  // Row-major arrays of rows × cols (cols = 1: a 1-D dataset of rows).
  void write(const std::string& name, const std::vector<double>& data, std::size_t rows, std::size_t cols);
  void write(const std::string& name, const std::vector<std::int64_t>& data, std::size_t rows, std::size_t cols);
  // Any shape (row-major), e.g. {ny, nx, 3, 3}.
  void write(const std::string& name, const std::vector<double>& data, const std::vector<std::size_t>& dims);
  void attribute(const std::string& object, const std::string& name, double value);
  void attribute(const std::string& object, const std::string& name, std::int64_t value);
  void attribute(const std::string& object, const std::string& name, const std::string& value);

  // Reading: the dataset's shape (rows, cols: the product of the other extents) and its data.
  std::vector<double> read_doubles(const std::string& name, std::size_t& rows, std::size_t& cols) const;
  std::vector<std::int64_t> read_int64(const std::string& name, std::size_t& rows, std::size_t& cols) const;
  double read_double_attribute(const std::string& object, const std::string& name) const;
  std::string read_string_attribute(const std::string& object, const std::string& name) const;
  bool exists(const std::string& name) const;
  bool has_attribute(const std::string& object, const std::string& name) const;
  std::vector<std::string> group_names(const std::string& group) const;  // its member groups, in name order

  void close();
  const std::string& path() const { return path_; }

 private:
  Hdf5File(Hdf5Handle h, std::string path) : file_(std::move(h)), path_(std::move(path)) {}
  void write_raw(const std::string& name, hid_t type, const void* data, const std::vector<hsize_t>& dims);
  Hdf5Handle open_object(const std::string& object) const;

  Hdf5Handle file_;
  std::string path_;
};

}  // namespace rheodrum
