#include "widgets/map_layer.h"

#include <algorithm>

namespace heed::widgets {

MapStyle defaultStyle(MapKind kind) {
  MapStyle s;
  switch (kind) {
    case MapKind::Occupancy:
      s.colormap = ColormapKind::Inferno;
      s.auto_range = true;
      s.lo = 0;
      s.hi = 0.01;
      break;
    case MapKind::Height:
      s.auto_range = false;
      s.lo = 0.5;
      s.hi = 2.3;
      break;
    case MapKind::Likelihood:
      s.auto_range = false;
      s.lo = 0;
      s.hi = 1;
      break;
  }
  return s;
}

QString mapTitle(MapKind kind) {
  switch (kind) {
    case MapKind::Occupancy:
      return QStringLiteral("Occupancy");
    case MapKind::Height:
      return QStringLiteral("Height");
    case MapKind::Likelihood:
      return QStringLiteral("Likelihood");
  }
  return {};
}

QString unitLabel(MapKind kind, const MapStyle& style) {
  switch (kind) {
    case MapKind::Occupancy:
      return style.normalised ? QStringLiteral("occupancy (area seen / cell area)")
                              : QStringLiteral("occupancy (m²)");
    case MapKind::Height:
      return QStringLiteral("height (m)");
    case MapKind::Likelihood:
      return QStringLiteral("likelihood (unitless)");
  }
  return {};
}

const cv::Mat& mapOf(const core::PlanViewMaps& maps, MapKind kind) {
  switch (kind) {
    case MapKind::Occupancy:
      return maps.occupancy;
    case MapKind::Height:
      return maps.height;
    case MapKind::Likelihood:
      return maps.likelihood;
  }
  return maps.likelihood;
}

double displayScale(const core::PlanViewMaps& maps, MapKind kind, const MapStyle& style) {
  if (kind != MapKind::Occupancy || !style.normalised || maps.grid.cell <= 0) return 1.0;
  return 1.0 / (maps.grid.cell * maps.grid.cell);
}

DisplayRange displayRange(const core::PlanViewMaps& maps, MapKind kind, const MapStyle& style) {
  if (!style.auto_range) return {style.lo, std::max(style.hi, style.lo + 1e-9)};
  const ValueRange r = finiteRange(mapOf(maps, kind), 1e-9);
  const double k = displayScale(maps, kind, style);
  // Zero means "nothing seen" for occupancy and likelihood: keep it at the lowest colour.
  const double lo = kind == MapKind::Height ? std::min(r.lo, maps.h_min) : 0.0;
  return {lo * k, std::max(r.hi * k, lo * k + 1e-9)};
}

}  // namespace heed::widgets
