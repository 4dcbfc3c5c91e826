#include "osr/io/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "osr/io/config_error.hpp"

namespace osr::io {

namespace {

// Closes the descriptor on every path out.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

// Throws unless `st` is a regular file of at most max_bytes.
void check_stat(const struct stat& st, const std::string& path, std::uintmax_t max_bytes,
                const std::string& what) {
  if (!S_ISREG(st.st_mode))
    throw InputError(path, "",
                     "is " + kind_of(st.st_mode) + ", expected a regular " + what + " file");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw InputError(path, "",
                     "is " + std::to_string(st.st_size) + " bytes; a " + what +
                         " file is at most " + std::to_string(max_bytes) + " bytes");
}

[[noreturn]] void fail_errno(const std::string& path, const std::string& what, int err) {
  if (err == ENOENT || err == ENOTDIR) throw InputError(path, "", "no such " + what + " file");
  throw InputError(path, "", std::string("cannot open: ") + std::strerror(err));
}

}  // namespace

void check_regular_file(const std::string& path, std::uintmax_t max_bytes,
                        const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail_errno(path, what, errno);
  check_stat(st, path, max_bytes, what);
}

std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes,
                              const std::string& what) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) fail_errno(path, what, errno);
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) fail_errno(path, what, errno);
  check_stat(st, path, max_bytes, what);
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(f.fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path, "", std::string("read error: ") + std::strerror(errno));
    if (n == 0) break;  // the file shrank while we read it
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  return bytes;
}

}  // namespace osr::io
