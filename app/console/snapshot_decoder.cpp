#include "app/console/snapshot_decoder.h"

#include "net/codec/perception_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/protocol.h"

namespace heed::app::console {

namespace {

// Decodes into an optional slot (latest wins) or appends to a bounded list.
template <class T>
bool latest(std::optional<T>& slot, core::Result<T> r) {
  if (!r) return false;
  slot = std::move(*r);
  return true;
}
template <class T>
bool append(std::vector<T>& list, core::Result<T> r) {
  if (!r) return false;
  if (list.size() < kKeepEvents) list.push_back(std::move(*r));
  return true;
}

}  // namespace

bool decodeInto(ConsoleSnapshot& box, std::string_view t, std::string_view payload) {
  namespace topics = net::topics;
  if (t == topics::kPerception) return latest(box.perception, net::decodePerception(payload));
  if (t == topics::kMaps) return latest(box.maps, net::decodePlanViewMaps(payload));
  if (t == topics::kImage) return latest(box.image, net::decodeCameraImage(payload));
  if (t == topics::kFaces) return latest(box.faces, net::decodeFaceCrops(payload));
  if (t == topics::kRobotState) return latest(box.state, net::decodeRobotState(payload));
  if (t == topics::kStats) return latest(box.stats, net::decodeStats(payload));
  if (t == topics::kEvent) return append(box.events, net::decodeEvent(payload));
  if (t == topics::kCommandNotice) return append(box.notices, net::decodeCommandNotice(payload));
  if (t == topics::kLog) return append(box.logs, net::decodeLog(payload));
  return true;
}

}  // namespace heed::app::console
