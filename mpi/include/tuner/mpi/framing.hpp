#pragma once
// Binary framing of what ranks exchange: integers, doubles (their 8 bytes, so every value
// arrives exactly), strings, and the episode results a worker sends back. Both ends run the same
// build, so the byte order and layout are the same.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tuner/episode.hpp"

namespace tuner::mpi {

using Bytes = std::vector<char>;

class Writer {
 public:
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void f64s(std::span<const double> v) { raw(v.data(), v.size_bytes()); }
  void str(const std::string& s);
  void raw(const void* data, std::size_t size);
  Bytes take() { return std::move(bytes_); }

 private:
  Bytes bytes_;
};

// Throws RunError "a malformed message from rank R: ..." on reading past the end.
class Reader {
 public:
  Reader(std::span<const char> bytes, int from) : bytes_(bytes), from_(from) {}
  std::uint64_t u64();
  double f64();
  void f64s(std::span<double> out);
  std::string str();
  // Throws unless every byte was read.
  void expect_end() const;
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  void raw(void* out, std::size_t size);
  std::span<const char> bytes_;
  std::size_t at_ = 0;
  int from_;
};

void write_episode(Writer& w, const EpisodeResult& e);
EpisodeResult read_episode(Reader& r);

}  // namespace tuner::mpi
