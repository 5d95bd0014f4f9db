#include "fd_stream.hpp"

#include <unistd.h>

#include <cerrno>

namespace tuner::app {

FdStream::Buffer::Buffer(int descriptor) : fd(descriptor), data(std::size_t{1} << 16) {
  setp(data.data(), data.data() + data.size());
}

bool FdStream::Buffer::drain() {
  const char* at = pbase();
  while (at < pptr()) {
    const ssize_t n = ::write(fd, at, static_cast<std::size_t>(pptr() - at));
    if (n < 0 && errno == EINTR) continue;  // a first SIGINT lands here: the write goes on
    if (n <= 0) {
      if (error == 0) error = n < 0 ? errno : EIO;
      setp(data.data(), data.data() + data.size());
      return false;
    }
    at += n;
  }
  setp(data.data(), data.data() + data.size());
  return error == 0;
}

FdStream::Buffer::int_type FdStream::Buffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

FdStream::FdStream(int fd) : std::ostream(nullptr), buffer_(fd) { rdbuf(&buffer_); }

FdStream::~FdStream() { close(); }

bool FdStream::sync_to_disk() {
  if (!buffer_.drain()) {
    setstate(std::ios::badbit);
    errno = buffer_.error;
    return false;
  }
  if (::fsync(buffer_.fd) != 0 && errno != EINVAL) {  // EINVAL: a file that cannot be synced
    setstate(std::ios::badbit);
    return false;
  }
  return true;
}

bool FdStream::close() {
  if (buffer_.fd < 0) return true;
  bool ok = buffer_.drain();
  const int saved = buffer_.error;
  ok = ::close(buffer_.fd) == 0 && ok;
  buffer_.fd = -1;
  if (!ok) {
    setstate(std::ios::badbit);
    if (saved != 0) errno = saved;
  }
  return ok;
}

}  // namespace tuner::app
