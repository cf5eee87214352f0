#pragma once
// ByteWriter / ByteReader: messages between two copies of one pronk build (the ranks of
// an MPI job, parallel/wire.h; `pronk render`'s drawing processes, app/frame_wire.h).
// Both ends run the same code on the same kind of machine, so numbers travel in the
// machine's own layout, bit for bit; a reader that would read past the end, or a count
// longer than what is left, throws `Error` instead of guessing.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace pronk::io {

class ByteWriter {
 public:
  void raw(const void* data, std::size_t n) { bytes_.append(static_cast<const char*>(data), n); }
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(&v, sizeof v);
  }
  void f64(double v) { pod(v); }
  void u64(std::uint64_t v) { pod(v); }
  // A count, then the bytes.
  void text(std::string_view s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  // A count, then the items.
  template <class T>
  void pods(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    u64(v.size());
    raw(v.data(), sizeof(T) * v.size());
  }
  void f64s(const std::vector<double>& v) { pods(v); }

  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }
  void clear() { bytes_.clear(); }   // keeps the memory for the next message

 private:
  std::string bytes_;
};

// Reads what a ByteWriter wrote, in the same order. `what` names the message in errors
// ("a farm message").
template <class Error>
class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

  void raw(void* out, std::size_t n) {
    if (n > bytes_.size() - at_) throw Error(what_ + " ended early (damaged, or sent by another pronk build)");
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    raw(&v, sizeof v);
    return v;
  }
  double f64() { return pod<double>(); }
  std::uint64_t u64() { return pod<std::uint64_t>(); }
  // A count of items of `item_bytes` each (> 0), no more than what is left can hold.
  std::size_t count(std::size_t item_bytes) {
    const std::uint64_t n = u64();
    if (n > (bytes_.size() - at_) / item_bytes) throw Error(what_ + " holds a damaged count");
    return static_cast<std::size_t>(n);
  }
  std::string text() {
    std::string s(count(1), '\0');
    raw(s.data(), s.size());
    return s;
  }
  template <class T>
  void pods(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    v.resize(count(sizeof(T)));
    raw(v.data(), sizeof(T) * v.size());
  }
  std::vector<double> f64s() {
    std::vector<double> v;
    pods(v);
    return v;
  }
  bool at_end() const { return at_ == bytes_.size(); }
  // Throws unless every byte was read.
  void expect_end() const {
    if (!at_end()) throw Error(what_ + " is longer than its contents");
  }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
  std::string what_;
};

}  // namespace pronk::io
