#include "tuner/mpi/framing.hpp"

#include <cstring>

#include "tuner/error.hpp"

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

namespace {
void write_optional(Writer& w, const std::optional<double>& v) {
  w.u64(v ? 1 : 0);
  w.f64(v.value_or(0.0));
}
std::optional<double> read_optional(Reader& r) {
  const bool has = r.u64() != 0;
  const double v = r.f64();
  return has ? std::optional<double>(v) : std::nullopt;
}
}  // namespace

// Every field of EpisodeResult and EpisodeMetrics, in declaration order.
void write_episode(Writer& w, const EpisodeResult& e) {
  w.u64(static_cast<std::uint64_t>(e.status));
  w.f64(e.end_time);
  w.u64(e.steps);
  const EpisodeMetrics& m = e.metrics;
  for (double v : {m.ise, m.iae, m.itae, m.ise_watched}) w.f64(v);
  write_optional(w, m.settling_time);
  write_optional(w, m.overshoot);
  for (double v : {m.max_abs_watched, m.control_effort, m.max_abs_u, m.max_abs_u_commanded,
                   m.total_variation_u, m.final_abs_error})
    w.f64(v);
  w.str(e.message);
}

EpisodeResult read_episode(Reader& r) {
  EpisodeResult e;
  const std::uint64_t status = r.u64();
  if (status > static_cast<std::uint64_t>(EpisodeStatus::failed))
    throw RunError("a malformed episode result: status " + std::to_string(status));
  e.status = static_cast<EpisodeStatus>(status);
  e.end_time = r.f64();
  e.steps = r.u64();
  EpisodeMetrics& m = e.metrics;
  for (double* v : {&m.ise, &m.iae, &m.itae, &m.ise_watched}) *v = r.f64();
  m.settling_time = read_optional(r);
  m.overshoot = read_optional(r);
  for (double* v : {&m.max_abs_watched, &m.control_effort, &m.max_abs_u, &m.max_abs_u_commanded,
                    &m.total_variation_u, &m.final_abs_error})
    *v = r.f64();
  e.message = r.str();
  return e;
}

}  // namespace tuner::mpi
