#pragma once
// Time edges of the signal sources (StepSource, PulseSource, SquareSource).
//
// Simulation time is k h computed exactly, but an edge given in seconds (start_s + duration_s,
// or start_s + n / (2 f)) is itself rounded, so a sample that should fall on an edge can land a
// few ulps before it. A source therefore treats a time within kEdgeTolerance of an edge as past
// it: a step at 0.3 s is on at t = 600 * 0.5 ms even if 0.1 + 0.2 > 0.3 in floating point.
namespace braver {

inline constexpr double kEdgeTolerance = 1e-9;  // s

}  // namespace braver
