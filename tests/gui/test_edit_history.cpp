// Undo and redo of finished edits.
#include <gtest/gtest.h>

#include "gui/edit_history.h"

namespace pronk::gui {
namespace {

TEST(EditHistory, UndoesAndRedoesInOrder) {
  EditHistory<int> h;
  EXPECT_FALSE(h.can_undo());
  h.record("a", 1, 2);
  h.record("b", 2, 3);
  EXPECT_EQ(h.undo_label(), "b");
  EXPECT_EQ(h.undo(), 2);
  EXPECT_EQ(h.redo_label(), "b");
  EXPECT_EQ(h.undo(), 1);
  EXPECT_FALSE(h.undo().has_value());
  EXPECT_EQ(h.redo(), 2);
  EXPECT_EQ(h.redo(), 3);
  EXPECT_FALSE(h.redo().has_value());
}

TEST(EditHistory, ANewEditDropsTheRedoStackAndNoChangeIsNoEdit) {
  EditHistory<int> h;
  h.record("a", 1, 2);
  h.record("same", 2, 2);
  EXPECT_EQ(h.undo_size(), 1u);
  ASSERT_EQ(h.undo(), 1);
  h.record("c", 1, 5);
  EXPECT_FALSE(h.can_redo());
  EXPECT_EQ(h.undo(), 1);
}

TEST(EditHistory, KeepsAtMostItsLimit) {
  EditHistory<int> h(3);
  for (int i = 0; i < 10; ++i) h.record("e", i, i + 1);
  EXPECT_EQ(h.undo_size(), 3u);
  EXPECT_EQ(h.undo(), 9);
  EXPECT_EQ(h.undo(), 8);
  EXPECT_EQ(h.undo(), 7);
  EXPECT_FALSE(h.can_undo());
}

}  // namespace
}  // namespace pronk::gui
