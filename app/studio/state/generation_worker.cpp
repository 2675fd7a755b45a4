// The generation thread (see generation_worker.hpp). A generator is rebuilt only when the model
// changes, so steady-state edits do not allocate in the network.
#include "app/studio/state/generation_worker.hpp"

#include <chrono>
#include <exception>
#include <string>

#include "core/nn/threads.hpp"

namespace inbetween::studio {

namespace {

GenerationResult fail(const GenerationRequest& r, std::string message) {
  GenerationResult out;
  out.revision = r.revision;
  out.model = r.model;
  out.preview = r.preview;
  out.error = std::move(message);
  return out;
}

}  // namespace

GenerationWorker::GenerationWorker() : thread_([this] { run(); }) {}

GenerationWorker::~GenerationWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void GenerationWorker::request(GenerationRequest r) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(r);
  }
  wake_.notify_one();
}

std::optional<GenerationResult> GenerationWorker::poll() {
  std::lock_guard lock(mutex_);
  std::optional<GenerationResult> out = std::move(finished_);
  finished_.reset();
  return out;
}

std::optional<GenerationResult> GenerationWorker::wait_for(std::uint64_t revision, int timeout_ms) {
  std::unique_lock lock(mutex_);
  done_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                 [&] { return finished_ && finished_->revision >= revision; });
  if (!finished_ || finished_->revision < revision) return std::nullopt;
  std::optional<GenerationResult> out = std::move(finished_);
  finished_.reset();
  return out;
}

void GenerationWorker::set_on_finished(std::function<void()> on_finished) {
  // Under the call's own lock: once this returns, the old callback is not running and will not
  // run again (the window clears it before glfwTerminate).
  std::lock_guard lock(callback_mutex_);
  on_finished_ = std::move(on_finished);
}

bool GenerationWorker::busy() const {
  std::lock_guard lock(mutex_);
  return pending_.has_value() || running_;
}

void GenerationWorker::run() {
  // One thread for the network (one transition at B = 1 within the inference target): OpenMP teams would fight the UI and
  // the software rasterizer for two cores. omp_set_num_threads only affects this thread.
  nn::set_threads(1);
  std::shared_ptr<const Model> model;  // owns what `generator` refers to
  std::unique_ptr<TransitionGenerator> exact, preview;  // float and fp16 weights
  for (;;) {
    GenerationRequest r;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      r = std::move(*pending_);
      pending_.reset();
      running_ = true;
    }
    GenerationResult out;
    try {
      if (r.model != model) {
        exact.reset();
        preview.reset();
        model = r.model;
        if (model) {
          exact = std::make_unique<TransitionGenerator>(*model);
          preview = std::make_unique<TransitionGenerator>(*model, nn::InferencePrecision::kHalf);
        }
      }
      out.revision = r.revision;
      out.model = model;
      out.preview = r.preview;
      TransitionGenerator* generator = r.preview ? preview.get() : exact.get();
      if (generator && r.keys.first.size() == model->info.profile.feature_dim() &&
          r.keys.last.size() == r.keys.first.size() && r.keys.frames >= 3) {
        const auto t0 = std::chrono::steady_clock::now();
        out.transition = generator->generate(r.keys, 0, r.clean_feet && !r.preview);
        // The panes draw the skeleton's own bone lengths (what an export of the motion would have).
        Transition& t = out.transition;
        for (JointPositions* m : {&t.inter, &t.hermite, &t.slerp, &t.artn, &t.artn_plus})
          *m = with_profile_bone_lengths(model->info.profile, *m);
        out.generate_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      }
      if (r.rig && !r.preview) {
        out.rig = r.rig;
        const Retarget* retarget = r.rig->retarget ? &*r.rig->retarget : nullptr;
        ClipTransitionOptions made;
        made.key_velocity = r.key_velocity;
        made.clean_feet = r.clean_feet;
        auto own = clip_transition(r.rig->clip, r.rig->positions, retarget, retarget ? exact.get() : nullptr,
                                   model ? &model->info : nullptr, r.clip_start, r.clip_end, made);
        if (own)
          out.own = std::move(*own);
        else
          out.own_error = own.message();
      }
    } catch (const std::exception& e) {
      out = fail(r, std::string("generation failed: ") + e.what());
    } catch (...) {
      out = fail(r, "generation failed (an exception that is not a std::exception)");
    }
    if (!out.error.empty()) {
      // A generator that threw midway may hold half-sized buffers: built anew for the next request.
      exact.reset(), preview.reset(), model.reset();
    }
    {
      std::lock_guard lock(mutex_);
      finished_ = std::move(out);
      running_ = false;
    }
    done_.notify_all();
    std::lock_guard lock(callback_mutex_);
    if (on_finished_) on_finished_();
  }
}

}  // namespace inbetween::studio
