#pragma once
// Which plan-view map a panel shows and how its values become colours: the colormap, fixed or
// automatic range, and the unit the colour bar and the hover read-out use. Plain values and
// pure functions; any thread.
#include <QString>

#include "core/maps/plan_view_maps.h"
#include "widgets/colormap.h"

namespace heed::widgets {

enum class MapKind { Occupancy, Height, Likelihood };

struct MapStyle {
  ColormapKind colormap = ColormapKind::Viridis;
  bool auto_range = true;  // range from the map's own values every frame
  double lo = 0, hi = 1;   // fixed range, in the displayed unit
  // Occupancy only: show O divided by the cell area (unitless: floor area seen per cell area)
  // instead of O in m².
  bool normalised = false;
};

// The defaults an operator expects: likelihood on [0, 1], height on the height band (fixed),
// occupancy automatic (it scales with the distance of the people seen).
MapStyle defaultStyle(MapKind kind);
QString mapTitle(MapKind kind);
QString unitLabel(MapKind kind, const MapStyle& style);  // "height (m)" …
const cv::Mat& mapOf(const core::PlanViewMaps& maps, MapKind kind);
// The factor from stored values to displayed ones (1, or 1/δ² for normalised occupancy).
double displayScale(const core::PlanViewMaps& maps, MapKind kind, const MapStyle& style);
// The range the colours span, in the displayed unit.
struct DisplayRange {
  double lo = 0, hi = 1;
};
DisplayRange displayRange(const core::PlanViewMaps& maps, MapKind kind, const MapStyle& style);

}  // namespace heed::widgets
