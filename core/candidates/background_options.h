#pragma once
// Options of the fuzzy paper's candidate source (its §III–IV, core/README.md §4b): a
// background height map registered while no one is in view, then per frame the points
// standing above it, closed and split into objects. Plain value; validate() names the field.
#include "core/common/result.h"

namespace heed::core {

struct BackgroundOptions {
  // The background height map H_max: per odom cell of δ, the highest point seen in
  // [h_min, h_max] while registering (the paper's δ 1 cm, h_min 0.5 m, h_max 2.5 m).
  double cell = 0.01;  // δ (m)
  double h_min = 0.5, h_max = 2.5;
  double extent = 8.0;           // m: H_max covers ±extent (odom) around where registration began
  int registration_frames = 20;  // frames registered after creation, reset or re-registration
  // A point is foreground when it stands more than `margin` above the highest H_max within
  // `tolerance` on the floor of its cell: stereo depth jitters by a few centimetres, and a
  // wall point that lands one cell nearer than at registration is still background.
  double tolerance = 0.05;  // m
  double margin = 0.05;     // m
  // A cell is background only if its block (2·tolerance square) held points in at least
  // this fraction of the registration frames; elsewhere everything is foreground.
  double persistence = 0.5;
  // The foreground occupancy O (on the plan-view grid) is closed with a disc of this radius
  // before its connected objects are taken, so that one person's scattered points join.
  double closing = 0.06;  // m
  // θ_min of the paper: an object is kept when its area — Σ O over its cells, the visible
  // surface it shows the camera (m², independent of its distance) — reaches this much, and
  // its top stands at least min_height above the floor (a head can be there). In the
  // simulator's lab a person shows 0.32–0.45 m² at 2.5 m (5th percentile – maximum) and
  // down to 0.13 m² at 1 m, where the tilted camera sees only their upper body; the streaks
  // stereo leaves between a person and the wall behind them make objects of 0.10–0.12 m².
  double min_area = 0.13;   // m²
  double min_height = 1.1;  // m
  Status validate() const;
  int cellsPerSide() const;  // of H_max: 2·extent/cell
};

}  // namespace heed::core
