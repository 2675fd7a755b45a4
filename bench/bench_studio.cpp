// The studio's speed under Xvfb/llvmpipe: frame time with its panes at 1280x720 (target ≥ 60 fps)
// and the latency from a pose edit to updated panes. Runs the real inbetween-studio --bench
// (it measures itself in its own frame loop) and prints its numbers with the ratio to the target.
// Usage: bench_studio [--studio PATH] (default: ../app/studio/inbetween-studio from this binary).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  fs::path studio = fs::absolute(fs::path(argv[0])).parent_path() / ".." / "app" / "studio" / "inbetween-studio";
  if (argc == 3 && std::string(argv[1]) == "--studio") studio = argv[2];
  if (!fs::exists(studio)) return std::fprintf(stderr, "bench_studio: %s not found (--studio PATH)\n", studio.c_str()), 1;
  const fs::path clip = fs::path(INBETWEEN_TEST_DATA_DIR) / "martial" / "03.bvh";
  const fs::path home = fs::temp_directory_path() / "bench-studio-home";
  fs::create_directories(home);
  std::string command = "HOME='" + home.string() + "' XDG_CONFIG_HOME='" + home.string() +
                        "' xvfb-run -a -s '-screen 0 1280x720x24' '" + studio.string() + "' --bench --width 1280 --height 720";
  if (fs::exists(clip)) command += " --clip '" + clip.string() + "' --start 200";
  std::printf("bench_studio: %s\n", command.c_str());
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return std::fprintf(stderr, "bench_studio: cannot run the studio\n"), 1;
  char line[1024];
  std::string json;
  while (std::fgets(line, sizeof line, pipe)) json += line;
  if (pclose(pipe) != 0 || json.find("frame_ms_mean") == std::string::npos)
    return std::fprintf(stderr, "bench_studio: the studio did not report (%s)\n", json.c_str()), 1;
  std::printf("%s", json.c_str());
  const auto value = [&](const char* key) {
    const auto at = json.find(key);
    return at == std::string::npos ? 0.0 : std::atof(json.c_str() + json.find(':', at) + 1);
  };
  const double fps = value("\"fps\"");
  std::printf("%d panes at 1280x720: %.1f fps = %.2fx the 60 fps target; pose edit -> updated panes %.1f ms "
              "(mean), %.1f ms (max)\n",
              static_cast<int>(value("\"panes\"")), fps, fps / 60.0, value("edit_to_panes_ms_mean"), value("edit_to_panes_ms_max"));
  return 0;
}
