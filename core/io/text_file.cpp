// Whole-file reads and atomic writes (see text_file.hpp).
#include "core/io/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace inbetween {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int e) { return std::strerror(e); }

// Flushes a finished file to disk so the rename never publishes a file whose data is still only
// in the page cache (a power loss would then leave an empty file under the final name).
Status sync_file(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{p.string() + ": cannot reopen to flush (" + errno_text(errno) + ")"};
  const int rc = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  if (rc != 0) return Error{p.string() + ": cannot flush to disk (" + errno_text(e) + ")"};
  return Status::ok();
}

void remove_quietly(const fs::path& p) {
  std::error_code ignored;
  fs::remove(p, ignored);
}

// Renames a flushed temporary to `path`, or removes it.
Status rename_into_place(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    remove_quietly(tmp);
    return Error{path.string() + ": cannot rename the finished temporary " + tmp.filename().string() +
                 " into place (" + ec.message() + ")"};
  }
  return Status::ok();
}

// Publishes a finished temporary under `path` (flushed first), or removes it.
Status publish(const fs::path& tmp, const fs::path& path) {
  if (Status s = sync_file(tmp); !s) {
    remove_quietly(tmp);
    return s;
  }
  return rename_into_place(tmp, path);
}

}  // namespace

Result<std::string> read_text_file(const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) return Error{path.string() + ": cannot read (" + ec.message() + ")"};
  if (size > (64u << 20)) return Error{path.string() + ": larger than 64 MiB, too large for a text file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open"};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path atomic_temporary(const fs::path& path, bool keep_extension) {
  fs::path tmp = path;
  tmp += ".tmp";
  if (keep_extension) tmp += path.extension();
  return tmp;
}

Status write_file_atomic(const fs::path& path, std::string_view bytes) {
  const fs::path tmp = atomic_temporary(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    return Error{path.string() + ": cannot open for writing (" + tmp.filename().string() + ": " + errno_text(errno) + ")"};
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : ENOSPC;
      ::close(fd);
      remove_quietly(tmp);
      return Error{path.string() + ": write failed (" + errno_text(e) + ")"};
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  const int synced = ::fsync(fd);
  const int sync_errno = errno;
  if (::close(fd) != 0 || synced != 0) {
    remove_quietly(tmp);
    return Error{path.string() + ": write failed (" + errno_text(synced != 0 ? sync_errno : errno) + ")"};
  }
  return rename_into_place(tmp, path);
}

Status write_file_atomic(const fs::path& path, std::span<const std::uint8_t> bytes) {
  return write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Status write_file_atomic_with(const fs::path& path, const std::function<Status(const fs::path& temporary)>& write,
                              bool keep_extension) {
  const fs::path tmp = atomic_temporary(path, keep_extension);
  Status written = write(tmp);
  std::error_code ec;
  if (!written) {
    remove_quietly(tmp);
    return written;
  }
  if (!fs::is_regular_file(tmp, ec)) return Error{path.string() + ": the writer produced no file"};
  return publish(tmp, path);
}

Status write_text_file_atomic(const fs::path& path, const std::string& text) {
  return write_file_atomic(path, std::string_view(text));
}

}  // namespace inbetween
