// Undo/redo as snapshots of the small edit state (two poses, a velocity, a source, and the model
// they were made for): every edit pushes the state before it; a drag pushes once when it ends.
// Not for: loading clips (a clip is added, nothing is replaced) or view settings.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace inbetween::studio {

template <class Snapshot>
class History {
 public:
  static constexpr std::size_t kMaxSteps = 500;

  // Records `before` (the state the edit replaced) under `label`; clears the redo list.
  void push(Snapshot before, std::string label) {
    undo_.push_back({std::move(before), std::move(label)});
    if (undo_.size() > kMaxSteps) undo_.erase(undo_.begin());
    redo_.clear();
  }
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  const std::string& undo_label() const { return undo_.back().label; }
  const std::string& redo_label() const { return redo_.back().label; }
  // Swaps `current` with the last snapshot; false when there is none.
  bool undo(Snapshot& current) { return step(undo_, redo_, current); }
  bool redo(Snapshot& current) { return step(redo_, undo_, current); }
  void clear() { undo_.clear(), redo_.clear(); }
  std::size_t undo_count() const { return undo_.size(); }

 private:
  struct Entry {
    Snapshot state;
    std::string label;
  };
  static bool step(std::vector<Entry>& from, std::vector<Entry>& to, Snapshot& current) {
    if (from.empty()) return false;
    Entry e = std::move(from.back());
    from.pop_back();
    to.push_back({current, e.label});
    current = std::move(e.state);
    return true;
  }
  std::vector<Entry> undo_, redo_;
};

}  // namespace inbetween::studio
