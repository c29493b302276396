#include "net/detail/foxglove_mirror.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include "foxglove/schemas.pb.h"

namespace heed::net::detail {

namespace {
void stampTo(double s, google::protobuf::Timestamp* t) {
  const double sec = std::floor(s);
  t->set_seconds(static_cast<std::int64_t>(sec));
  t->set_nanos(static_cast<std::int32_t>(std::lround((s - sec) * 1e9) % 1000000000));
}
void identity(foxglove::Quaternion* q) { q->set_w(1); }
}  // namespace

std::string foxgloveGrid(const core::PlanViewMaps& maps, double stamp) {
  const cv::Mat* ref = !maps.likelihood.empty() ? &maps.likelihood : &maps.occupancy;
  if (ref->empty()) return {};
  const int rows = ref->rows, cols = ref->cols;  // rows along map x, cols along −y
  const cv::Mat* fields[3] = {&maps.likelihood, &maps.occupancy, &maps.height};
  foxglove::Grid g;
  stampTo(stamp, g.mutable_timestamp());
  g.set_frame_id(kMapFrame);
  auto* p = g.mutable_pose();
  p->mutable_position()->set_x(maps.grid.x_min);
  p->mutable_position()->set_y(maps.grid.y_max - cols * maps.grid.cell);
  identity(p->mutable_orientation());
  // Foxglove grid: columns along x (= our rows), rows along y (= our columns reversed).
  g.set_column_count(static_cast<unsigned>(rows));
  g.mutable_cell_size()->set_x(maps.grid.cell);
  g.mutable_cell_size()->set_y(maps.grid.cell);
  g.set_cell_stride(12);
  g.set_row_stride(static_cast<unsigned>(12 * rows));
  const char* names[3] = {"likelihood", "occupancy", "height"};
  for (int k = 0; k < 3; ++k) {
    auto* f = g.add_fields();
    f->set_name(names[k]);
    f->set_offset(static_cast<unsigned>(4 * k));
    f->set_type(foxglove::PackedElementField::FLOAT32);
  }
  std::string data(static_cast<std::size_t>(rows) * cols * 12, '\0');
  for (int gy = 0; gy < cols; ++gy) {
    const int c = cols - 1 - gy;
    for (int gx = 0; gx < rows; ++gx) {
      char* cell = data.data() + (static_cast<std::size_t>(gy) * rows + gx) * 12;
      for (int k = 0; k < 3; ++k) {
        const cv::Mat& m = *fields[k];
        float v = 0;
        if (!m.empty() && m.rows == rows && m.cols == cols && m.type() == CV_32FC1)
          v = m.at<float>(gx, c);
        std::memcpy(cell + 4 * k, &v, 4);
      }
    }
  }
  g.set_data(std::move(data));
  return g.SerializeAsString();
}

std::string foxgloveScene(const core::PerceptionResult& r) {
  foxglove::SceneUpdate u;
  auto* del = u.add_deletions();
  stampTo(r.stamp, del->mutable_timestamp());
  del->set_type(foxglove::SceneEntityDeletion::ALL);
  for (const auto& t : r.tracks) {
    auto* e = u.add_entities();
    stampTo(r.stamp, e->mutable_timestamp());
    e->set_frame_id("odom");
    e->set_id("track-" + std::to_string(t.id));
    const double h = t.height > 0.5 ? t.height : 1.7;
    auto* c = e->add_cylinders();
    c->mutable_pose()->mutable_position()->set_x(t.x[0]);
    c->mutable_pose()->mutable_position()->set_y(t.x[1]);
    c->mutable_pose()->mutable_position()->set_z(h / 2);
    identity(c->mutable_pose()->mutable_orientation());
    c->mutable_size()->set_x(0.4);
    c->mutable_size()->set_y(0.4);
    c->mutable_size()->set_z(h);
    c->set_bottom_scale(1);
    c->set_top_scale(1);
    auto* col = c->mutable_color();
    col->set_a(0.6);
    if (t.state == core::TrackState::Confirmed) {
      col->set_g(0.8);
      col->set_b(0.2);
    } else if (t.state == core::TrackState::Lost) {
      col->set_r(0.6);
      col->set_g(0.6);
      col->set_b(0.6);
    } else {
      col->set_r(1.0);
      col->set_g(0.7);
    }
    auto* txt = e->add_texts();
    txt->mutable_pose()->mutable_position()->set_x(t.x[0]);
    txt->mutable_pose()->mutable_position()->set_y(t.x[1]);
    txt->mutable_pose()->mutable_position()->set_z(h + 0.2);
    identity(txt->mutable_pose()->mutable_orientation());
    txt->set_billboard(true);
    txt->set_font_size(14);
    txt->set_scale_invariant(true);
    txt->mutable_color()->set_r(1);
    txt->mutable_color()->set_g(1);
    txt->mutable_color()->set_b(1);
    txt->mutable_color()->set_a(1);
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << "#" << t.id;
    if (t.interest >= 0) s << " interest " << t.interest;
    if (t.attention >= 0) s << " attention " << t.attention;
    txt->set_text(s.str());
  }
  return u.SerializeAsString();
}

std::string foxgloveTransform(double stamp, const char* parent, const char* child, double x,
                              double y, double z, double yaw) {
  foxglove::FrameTransform t;
  stampTo(stamp, t.mutable_timestamp());
  t.set_parent_frame_id(parent);
  t.set_child_frame_id(child);
  t.mutable_translation()->set_x(x);
  t.mutable_translation()->set_y(y);
  t.mutable_translation()->set_z(z);
  t.mutable_rotation()->set_z(std::sin(yaw / 2));
  t.mutable_rotation()->set_w(std::cos(yaw / 2));
  return t.SerializeAsString();
}

std::string foxgloveImage(const std::string& jpeg, double stamp, const char* frame_id) {
  foxglove::CompressedImage m;
  stampTo(stamp, m.mutable_timestamp());
  m.set_data(jpeg);
  m.set_format("jpeg");
  m.set_frame_id(frame_id);
  return m.SerializeAsString();
}

std::string foxgloveLog(const LogMessage& l) {
  foxglove::Log m;
  stampTo(l.stamp, m.mutable_timestamp());
  m.set_level(static_cast<foxglove::Log::Level>(static_cast<int>(l.level)));
  m.set_message(l.message);
  m.set_name(l.name);
  m.set_file(l.file);
  m.set_line(l.line);
  return m.SerializeAsString();
}

}  // namespace heed::net::detail
