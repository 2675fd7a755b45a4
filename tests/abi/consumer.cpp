// A program that uses libinbetween_core as a new user would: compiled with the distribution's
// default flags (`g++ -O2`, no -march, none of the library's compile definitions) and linked
// against the static library built with the project's flags (-march=native in the native preset). It
// reads a real clip, runs forward kinematics, loads a shipped model and generates a transition,
// so Eigen objects allocated on one side are freed on the other. Exit 0: all agreed; 1: a wrong
// result; 77: the data is missing (skipped outside CI); a crash ("double free or corruption",
// "free(): invalid pointer") is the ABI mismatch this program exists to catch.
// The core's headers come first, as for any user: they configure Eigen (core/eigen.hpp).
#include "core/motion/bvh.hpp"
#include "core/motion/kinematics.hpp"
#include "core/io/model_file.hpp"
#include "core/nn/packed_gemm.hpp"
#include "core/motion/profile.hpp"
#include "core/transition.hpp"

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

namespace {

int fail(const std::string& why) {
  std::fprintf(stderr, "abi_consumer: %s\n", why.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return fail("usage: abi_consumer CLIP.bvh MODEL.safetensors");
  const std::filesystem::path clip_path = argv[1], model_path = argv[2];
  const char* ci = std::getenv("CI");
  if (!std::filesystem::exists(clip_path)) {
    std::fprintf(stderr, "abi_consumer: %s missing\n", clip_path.c_str());
    return ci && std::strcmp(ci, "true") == 0 ? 1 : 77;
  }
  std::printf("consumer: EIGEN_MALLOC_ALREADY_ALIGNED %d, EIGEN_MAX_ALIGN_BYTES %d, EIGEN_MAX_STATIC_ALIGN_BYTES %d, "
              "EIGEN_DEFAULT_ALIGN_BYTES %d; library product kernel: %s\n",
              EIGEN_MALLOC_ALREADY_ALIGNED, EIGEN_MAX_ALIGN_BYTES, EIGEN_MAX_STATIC_ALIGN_BYTES, EIGEN_DEFAULT_ALIGN_BYTES,
              inbetween::nn::packed::kernel_name(inbetween::nn::packed::active_kernel()));

  auto clip = inbetween::read_bvh(clip_path);  // Clip (Eigen motion matrix) allocated in the library
  if (!clip) return fail(clip.message());
  const inbetween::JointPositions all = inbetween::forward_kinematics(*clip);
  if (all.rows() != clip->frame_count() || !all.allFinite()) return fail("forward kinematics: wrong shape or non-finite");

  auto model = inbetween::load_model(model_path);
  if (!model) return fail(model.message());
  auto mapping = inbetween::map_profile(clip->skeleton, model->info.profile, clip_path.string());
  if (!mapping) return fail(mapping.message());
  const inbetween::JointPositions body = inbetween::select_joints(all, *mapping);
  const int f = model->info.frames;
  constexpr int kStart = 200;
  if (body.rows() < kStart + f) return fail("clip too short");
  const inbetween::TransitionKeys keys = inbetween::keys_of(body.middleRows(kStart, f));

  inbetween::Transition t;
  {
    inbetween::TransitionGenerator generator(*model);  // packs weights inside the library
    t = generator.generate(keys);
  }
  const Eigen::Index rows = t.artn_plus.rows(), cols = t.artn_plus.cols();
  if (rows != f || cols != body.cols()) return fail("transition has the wrong shape");
  if (!t.artn.allFinite() || !t.artn_plus.allFinite() || !t.inter.allFinite()) return fail("non-finite transition");
  constexpr float kKeyTolCm = 1e-3f;
  const float key_error_cm = (t.artn_plus.row(f - 1) - keys.last).cwiseAbs().maxCoeff();
  if (!(key_error_cm <= kKeyTolCm)) return fail("ARTN+ does not reach the end key");
  const double artn_mean_cm = static_cast<double>(t.artn.cwiseAbs().mean());
  // Resize and free in this program what the library allocated.
  inbetween::JointPositions copy = t.artn;
  copy.resize(2 * rows, cols);
  copy.setZero();
  t = inbetween::Transition{};
  std::fflush(stdout);
  std::printf("consumer: %s frames %d, model f = %d, ARTN+ index %d, ARTN mean |x| %.3f cm: ok\n",
              clip_path.filename().c_str(), static_cast<int>(all.rows()), f, model->info.artn_plus_index,
              artn_mean_cm);
  return 0;
}
