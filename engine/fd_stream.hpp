#pragma once
// An output stream over a POSIX file descriptor it owns: the files tuner writes are opened with
// open(2) flags an std::ofstream cannot give (O_EXCL, O_NOFOLLOW), then written as streams.
#include <ostream>
#include <streambuf>
#include <vector>

namespace tuner::app {

class FdStream : public std::ostream {
 public:
  explicit FdStream(int fd);  // takes ownership of fd
  ~FdStream() override;       // closes it (unflushed output is written first)
  FdStream(const FdStream&) = delete;
  FdStream& operator=(const FdStream&) = delete;

  int fd() const { return buffer_.fd; }
  // Writes the buffered output and asks the kernel to put the file on disk (fsync); false if a
  // write or the fsync failed, with errno set.
  bool sync_to_disk();
  // Writes the buffered output and closes the file; false if anything written was lost.
  bool close();

 private:
  struct Buffer : std::streambuf {
    int fd = -1;
    std::vector<char> data;
    int error = 0;  // errno of the first failed write
    explicit Buffer(int descriptor);
    bool drain();
    int_type overflow(int_type c) override;
    int sync() override { return drain() ? 0 : -1; }
  };
  Buffer buffer_;
};

}  // namespace tuner::app
