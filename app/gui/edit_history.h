#pragma once
// EditHistory: the undo and redo stacks of the GUI's parameter edits. An edit is recorded
// once it is finished (a slider released, a bar dropped), as the whole value before and
// after, so a drag of many frames is one step to undo. Recording a new edit drops the
// redo stack, as in every editor.
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <utility>

namespace pronk::gui {

template <class T>
class EditHistory {
 public:
  explicit EditHistory(std::size_t limit = 500) : limit_(limit) {}

  // Records an edit from `before` to `after`; does nothing if they are equal.
  void record(std::string label, T before, T after) {
    if (before == after) return;
    undo_.push_back({std::move(label), std::move(before), std::move(after)});
    if (undo_.size() > limit_) undo_.pop_front();
    redo_.clear();
  }

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  // What the next undo or redo would change ("gait.lag_pair"); empty if none.
  std::string undo_label() const { return undo_.empty() ? std::string() : undo_.back().label; }
  std::string redo_label() const { return redo_.empty() ? std::string() : redo_.back().label; }

  // The value before the last edit (moved to the redo stack), or nullopt.
  std::optional<T> undo() {
    if (undo_.empty()) return std::nullopt;
    Entry e = std::move(undo_.back());
    undo_.pop_back();
    T value = e.before;
    redo_.push_back(std::move(e));
    return value;
  }
  // The value after the last undone edit (back on the undo stack), or nullopt.
  std::optional<T> redo() {
    if (redo_.empty()) return std::nullopt;
    Entry e = std::move(redo_.back());
    redo_.pop_back();
    T value = e.after;
    undo_.push_back(std::move(e));
    return value;
  }

  void clear() {
    undo_.clear();
    redo_.clear();
  }
  std::size_t undo_size() const { return undo_.size(); }
  std::size_t redo_size() const { return redo_.size(); }

 private:
  struct Entry {
    std::string label;
    T before, after;
  };
  std::size_t limit_;
  std::deque<Entry> undo_;
  std::deque<Entry> redo_;
};

}  // namespace pronk::gui
