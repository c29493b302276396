#pragma once
// One colour per track id, the same in every view (map, camera, people table, charts), from a
// qualitative palette that stays distinguishable on the dark and light colormap ends.
// Pure function; any thread.
#include <QColor>

namespace heed::widgets {

QColor trackColor(int track_id);

}  // namespace heed::widgets
