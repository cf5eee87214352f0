#pragma once
// The arithmetic behind dragging the gait diagram (the paper's Fig. 2), kept apart from
// ImGui so that it can be tested on its own. Every row of the diagram is one cycle of its
// leg's pair: the fore rows in fore cycles D_f, the hind rows in hind cycles D_h, both
// counted from LF's touch-down (gait::stance_intervals' axis).
//
// Dragging a bar's body moves that leg's touch-down only: the lags are recomputed so that
// the other three legs keep their touch-down times.
//   LF (the reference): FL and PL shrink by the shift (RF and LH stay where they were)
//   RF: FL;   LH: PL, and HL the other way (RH stays);   RH: HL
// Dragging a bar's end changes its pair's duty factor (lift-off moves); dragging its start
// moves the touch-down and keeps the lift-off (the duty factor changes the other way).
// Cycle handles scale D_f or D_h. Values snap to 1 % of a cycle (0.01 s for cycles)
// unless snapping is off.
#include <optional>

#include "gait/aps.h"

namespace pronk::gui {

enum class DragPart { Body, Start, End, CycleFore, CycleHind };

struct DragTarget {
  int leg = 0;          // gait::LF ... gait::RH; unused for the cycle handles
  DragPart part = DragPart::Body;
  bool operator==(const DragTarget&) const = default;
};

inline constexpr double kSnapPerCycle = 100.0;     // 1 % steps of a cycle
inline constexpr double kCycleSnapPerSecond = 100.0;  // 0.01 s steps of D_f, D_h
inline constexpr double kMinDuty = 0.01;
inline constexpr double kMinCycle_s = 0.1;
inline constexpr double kMaxCycle_s = 5.0;

// Where a leg's bar starts on its row, in [0, 1) of its row's cycle.
double touchdown_position(const gait::ApsParams& aps, int leg);

// The parameters after dragging `target` by `du` (fractions of the row's cycle, positive
// to the right) from `start`, the parameters when the drag began. For a cycle handle, du
// is the handle's displacement as a fraction of the axis: the cycle grows by that share.
// `lock_cycles` makes a cycle handle set D_f and D_h together (steady state). If
// `touchdown_shift` is given it receives how far the leg's touch-down moved (after
// snapping and clamping; 0 for end and cycle drags), which the editor's view needs to
// keep a dragged LF under the mouse.
gait::ApsParams drag_gait(const gait::ApsParams& start, const DragTarget& target, double du, bool snap,
                          bool lock_cycles = true, double* touchdown_shift = nullptr);

// Which part of leg `leg`'s bar lies under row position `u` ([0, 1) of the row's cycle),
// with the ends grabbed within `edge` of them. nullopt: in the gap between bars.
std::optional<DragPart> hit_bar(const gait::ApsParams& aps, int leg, double u, double edge);

// x rounded to the nearest multiple of 1 / per_unit (dividing, so that 57 % is the
// double nearest 0.57, not 57 * 0.01).
double snap_to(double x, double per_unit);

}  // namespace pronk::gui
