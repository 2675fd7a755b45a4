// Generates INTER, HERMITE, ARTN and ARTN+ off the UI thread (each laid out with the profile's bone
// lengths, with_profile_bone_lengths, as the panes draw them): one std::thread with its own
// TransitionGenerator, a latest-request-wins slot (a newer request replaces a pending one) and
// results tagged with the revision they were requested for. The UI polls without blocking. An
// exception inside a request becomes that request's result (GenerationResult::error), never the
// end of the thread or the program.
// Not for: deciding what to generate (StudioState) or drawing.
#pragma once
#include <condition_variable>
#include <functional>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "core/clip_transition.hpp"
#include "core/io/model_file.hpp"
#include "core/motion/rig_clip.hpp"
#include "core/transition.hpp"

namespace inbetween::studio {

struct GenerationRequest {
  GenerationRequest() = default;
  GenerationRequest(std::uint64_t revision, std::shared_ptr<const Model> model, TransitionKeys keys, bool preview = false)
      : revision(revision), model(std::move(model)), keys(std::move(keys)), preview(preview) {}
  std::uint64_t revision = 0;
  std::shared_ptr<const Model> model;  // kept alive by the worker while it generates
  TransitionKeys keys;
  // A drag is in progress: ARTN runs with fp16 weights (about 2× faster at B = 1, at most
  // ~0.12 cm from exact on the shipped models, as `inbetween convert` measures); else exact float.
  bool preview = false;
  // Keys taken unedited from a clip: the same transition on the clip's own skeleton too (every
  // joint; core/clip_transition.hpp), between file frames clip_start and clip_end. Not while
  // previewing (a drag edits the keys, so they are no longer the clip's).
  std::shared_ptr<const RigClip> rig;
  int clip_start = 0, clip_end = 0;
  // The own-skeleton transition leaves and arrives with the clip's velocity at the keys
  // (StudioState::key_velocity; ClipTransitionOptions::key_velocity).
  bool key_velocity = true;
  // The foot clean-up on every method (StudioState::clean_feet): the profile transition and the
  // own-skeleton one (ClipTransitionOptions::clean_feet). Not while previewing a drag.
  bool clean_feet = false;
};

struct GenerationResult {
  std::uint64_t revision = 0;
  std::shared_ptr<const Model> model;
  Transition transition;
  bool preview = false;    // generated with fp16 weights (see GenerationRequest::preview)
  double generate_ms = 0;  // time inside TransitionGenerator::generate
  // The request's rig: the transition on the clip's own skeleton, or why it could not be made.
  std::shared_ptr<const RigClip> rig;
  std::optional<ClipTransition> own;
  std::string own_error;
  // Non-empty when the request failed (an exception inside generation, e.g. std::bad_alloc for a
  // very long transition): what it said. Nothing else is set then; the worker goes on serving
  // requests, and the UI keeps showing its last good result.
  std::string error;
};

class GenerationWorker {
 public:
  GenerationWorker();
  ~GenerationWorker();  // stops and joins the thread (a running generation finishes first)
  GenerationWorker(const GenerationWorker&) = delete;
  GenerationWorker& operator=(const GenerationWorker&) = delete;

  // Queues a request; a pending one not yet started is dropped (it gets no result and no
  // on_finished call). Never blocks on generation.
  void request(GenerationRequest request);
  // The newest finished result not yet taken, if any. Never blocks on generation.
  std::optional<GenerationResult> poll();
  // Waits until the result for `revision` (or newer) is available or `timeout_ms` passes (tests,
  // benches and the screenshot flag; the UI never calls this).
  std::optional<GenerationResult> wait_for(std::uint64_t revision, int timeout_ms);
  bool busy() const;  // a request is pending or running
  // Called on the worker's thread after each result is stored, so a UI sleeping in its event wait
  // wakes and draws it (the window posts an empty event, so the exact result after a drag is drawn
  // without waiting for the next input). Empty = nothing is called.
  void set_on_finished(std::function<void()> on_finished);

 private:
  void run();
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::optional<GenerationRequest> pending_;
  std::optional<GenerationResult> finished_;
  bool running_ = false;
  bool stop_ = false;
  std::mutex callback_mutex_;  // held while on_finished_ runs or changes
  std::function<void()> on_finished_;
  std::thread thread_;
};

}  // namespace inbetween::studio
