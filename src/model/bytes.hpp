#pragma once
// Bytes / BytesReader: plain values, strings and vectors of doubles as a string of bytes and
// back, for results that cross a process boundary (model/process_map.hpp). Each value is its
// raw bytes, so a double comes back bit for bit; the reader throws on a truncated record.
// (Same machine, same build: no byte order or versioning.)
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace gts {

class Bytes {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    s_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put(const std::string& v) {
    put(v.size());
    s_.append(v);
  }
  void put(const std::vector<double>& v) {
    put(v.size());
    s_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  std::string str() && { return std::move(s_); }

 private:
  std::string s_;
};

class BytesReader {
 public:
  explicit BytesReader(const std::string& s) : s_(s) {}
  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    take(&v, sizeof v);
  }
  void get(std::string& v) {
    size_t n = 0;
    get(n);
    v.resize(n);
    take(v.data(), n);
  }
  void get(std::vector<double>& v) {
    size_t n = 0;
    get(n);
    v.resize(n);
    take(v.data(), n * sizeof(double));
  }

 private:
  void take(void* out, size_t len) {
    if (len > s_.size() - pos_) throw std::runtime_error("truncated result record");
    std::memcpy(out, s_.data() + pos_, len);
    pos_ += len;
  }
  const std::string& s_;
  size_t pos_ = 0;
};

}  // namespace gts
