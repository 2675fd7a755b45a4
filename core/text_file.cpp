// Text files read whole and written atomically (see text_file.hpp).
#include "core/text_file.hpp"

#include <fstream>
#include <sstream>

namespace inbetween {

namespace fs = std::filesystem;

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

Status write_text_file_atomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{tmp.string() + ": cannot open for writing"};
    out << text;
    out.flush();
    if (!out) return Error{tmp.string() + ": write failed"};
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return Error{path.string() + ": cannot rename the temporary file into place"};
  }
  return Status::ok();
}

}  // namespace inbetween
