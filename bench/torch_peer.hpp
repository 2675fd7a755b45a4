// The PyTorch peer of the benches: runs `tools/artn_torch.py <args>` with Debian's /usr/bin/python3
// from the source folder and reads one number from the JSON line it prints. Not for: tests.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace inbetween::bench {

// The value of "key" in the script's output; -1 when tools/artn_torch.py is absent, -2 when the
// script fails (and says so on stdout, with `what` naming the run).
inline double torch_peer_number(const std::string& args, const std::string& key, const std::string& what) {
  const std::filesystem::path source = INBETWEEN_SOURCE_DIR;
  if (!std::filesystem::exists(source / "tools" / "artn_torch.py")) return -1.0;
  const std::string cmd = "cd '" + source.string() + "' && /usr/bin/python3 tools/artn_torch.py " + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -2.0;
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int rc = pclose(pipe);
  const size_t at = out.rfind("\"" + key + "\"");
  if (rc != 0 || at == std::string::npos) {
    std::printf("  %s: script failed (exit %d): %.200s\n", what.c_str(), rc, out.c_str());
    return -2.0;
  }
  return std::strtod(out.c_str() + out.find(':', at) + 1, nullptr);
}

}  // namespace inbetween::bench
