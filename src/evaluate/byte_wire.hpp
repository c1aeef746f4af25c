#pragma once
// Byte encoding of the evaluator's rank messages (evaluate/rank_distribution.hpp):
// trivially copyable values copied as their object bytes, vectors as a count then their
// elements. Every rank of one job runs the same binary on the same kind of machine (an
// MPI job's premise), so layouts and byte order agree. Reading past the end, or leaving
// bytes unread when finish() is called, is an exception (a malformed message).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace smctune {

class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "only plain values go on the wire");
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>, "only plain values go on the wire");
    put<std::uint64_t>(values.size());
    if (!values.empty()) bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>, "only plain values go on the wire");
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto count = get<std::uint64_t>();
    if (count > (bytes_.size() - position_) / (sizeof(T) == 0 ? 1 : sizeof(T)))
      throw std::runtime_error("rank message: vector of " + std::to_string(count) + " elements exceeds the message");
    std::vector<T> values(static_cast<std::size_t>(count));
    if (!values.empty()) std::memcpy(values.data(), take(values.size() * sizeof(T)), values.size() * sizeof(T));
    return values;
  }
  /// True when every byte was read.
  bool at_end() const { return position_ == bytes_.size(); }
  /// Throws unless every byte was read.
  void finish() const {
    if (position_ != bytes_.size())
      throw std::runtime_error("rank message: " + std::to_string(bytes_.size() - position_) + " bytes left unread");
  }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - position_)
      throw std::runtime_error("rank message: truncated (" + std::to_string(bytes_.size()) + " bytes)");
    const char* p = bytes_.data() + position_;
    position_ += n;
    return p;
  }
  std::string_view bytes_;
  std::size_t position_ = 0;
};

}  // namespace smctune
