#include "tuner/mpi/framing.hpp"

#include <cstring>

#include "tuner/error.hpp"
#include "tuner/metric_table.hpp"

namespace tuner::mpi {

void Writer::raw(const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  bytes_.insert(bytes_.end(), p, p + size);
}

void Writer::str(const std::string& s) {
  u64(s.size());
  raw(s.data(), s.size());
}

void Reader::raw(void* out, std::size_t size) {
  if (size > bytes_.size() - at_)
    throw RunError("a malformed message from MPI rank " + std::to_string(from_) + ": " +
                   std::to_string(bytes_.size()) + " bytes, more expected");
  std::memcpy(out, bytes_.data() + at_, size);
  at_ += size;
}

std::uint64_t Reader::u64() {
  std::uint64_t v = 0;
  raw(&v, sizeof v);
  return v;
}

double Reader::f64() {
  double v = 0.0;
  raw(&v, sizeof v);
  return v;
}

void Reader::f64s(std::span<double> out) { raw(out.data(), out.size_bytes()); }

std::string Reader::str() {
  const std::uint64_t size = u64();
  if (size > remaining())
    throw RunError("a malformed message from MPI rank " + std::to_string(from_) +
                   ": a string longer than the message");
  std::string s(size, '\0');
  raw(s.data(), size);
  return s;
}

void Reader::expect_end() const {
  if (at_ != bytes_.size())
    throw RunError("a malformed message from MPI rank " + std::to_string(from_) + ": " +
                   std::to_string(bytes_.size() - at_) + " bytes left over");
}

// The status, the end, every metric of the metric table in its order (a metric added there
// crosses ranks with no change here) and the message.
void write_episode(Writer& w, const EpisodeResult& e) {
  w.u64(static_cast<std::uint64_t>(e.status));
  w.f64(e.end_time);
  w.u64(e.steps);
  for (const MetricInfo& metric : metric_table()) {
    const std::optional<double> v = metric.read(e.metrics);
    if (metric.step_only()) w.u64(v ? 1 : 0);
    w.f64(v.value_or(0.0));
  }
  w.str(e.message);
  w.u64(e.ended_by);
}

EpisodeResult read_episode(Reader& r) {
  EpisodeResult e;
  const std::uint64_t status = r.u64();
  if (status > static_cast<std::uint64_t>(EpisodeStatus::non_finite))
    throw RunError("a malformed episode result: status " + std::to_string(status));
  e.status = static_cast<EpisodeStatus>(status);
  e.end_time = r.f64();
  e.steps = r.u64();
  for (const MetricInfo& metric : metric_table()) {
    if (metric.step_only()) {
      const bool has = r.u64() != 0;
      const double v = r.f64();
      if (has) (e.metrics.*metric.step_value).emplace(v);  // else left empty, as made
    } else {
      e.metrics.*metric.value = r.f64();
    }
  }
  e.message = r.str();
  e.ended_by = r.u64();
  return e;
}

}  // namespace tuner::mpi
