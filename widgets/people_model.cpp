#include "widgets/people_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "widgets/clothes_swatch.h"
#include "widgets/cv_image.h"
#include "widgets/track_palette.h"

namespace heed::widgets {

namespace {
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr int kFaceSize = 40;  // px, the face thumbnail's height

QString number(double v, int decimals) {
  QString s = QString::number(v, 'f', decimals);
  if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
  return s;
}
}  // namespace

PeopleModel::PeopleModel(QObject* parent) : QAbstractTableModel(parent) {}

PeopleModel::Person PeopleModel::makePerson(const core::Track& t) const {
  Person p;
  p.id = t.id;
  p.state = t.state;
  p.distance = t.base.norm();
  p.angle_deg = std::atan2(t.base.y(), t.base.x()) * kRadToDeg;
  p.attention = t.attention;
  p.interest = t.interest;
  p.swatch = clothesSwatch(t.color, layout_);
  return p;
}

void PeopleModel::setPeople(const std::vector<core::Track>& tracks,
                            const std::vector<core::FaceCrop>& faces) {
  std::set<int> ids;
  for (const auto& t : tracks) ids.insert(t.id);
  for (int row = static_cast<int>(rows_.size()) - 1; row >= 0; --row) {
    if (ids.count(rows_[size_t(row)].id)) continue;
    beginRemoveRows({}, row, row);
    faces_.erase(rows_[size_t(row)].id);
    rows_.erase(rows_.begin() + row);
    endRemoveRows();
  }
  for (const auto& f : faces) {
    if (f.track_id < 0 || f.bgr.empty()) continue;
    faces_[f.track_id] = toQImage(f.bgr).scaledToHeight(kFaceSize, Qt::SmoothTransformation);
  }
  std::vector<const core::Track*> added;
  for (const auto& t : tracks) {
    const int row = rowOf(t.id);
    if (row < 0) {
      added.push_back(&t);
      continue;
    }
    rows_[size_t(row)] = makePerson(t);
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
  }
  if (added.empty()) return;
  const int first = static_cast<int>(rows_.size());
  beginInsertRows({}, first, first + static_cast<int>(added.size()) - 1);
  for (const core::Track* t : added) rows_.push_back(makePerson(*t));
  endInsertRows();
}

int PeopleModel::rowOf(int track_id) const {
  const auto it =
      std::find_if(rows_.begin(), rows_.end(), [&](const Person& p) { return p.id == track_id; });
  return it == rows_.end() ? -1 : static_cast<int>(it - rows_.begin());
}

int PeopleModel::trackId(int row) const {
  return row >= 0 && row < static_cast<int>(rows_.size()) ? rows_[size_t(row)].id : -1;
}

int PeopleModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int PeopleModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant PeopleModel::display(const Person& p, int column) const {
  switch (column) {
    case Id:
      return QString::number(p.id);
    case State:
      return QString::fromLatin1(core::toString(p.state)).toLower();
    case Distance:
      return number(p.distance, 2);
    case Angle:
      return number(p.angle_deg, 0);
    case Attention:
      return p.attention < 0 ? QStringLiteral("—") : number(p.attention, 2);
    case Interest:
      return p.interest < 0 ? QStringLiteral("—") : number(p.interest, 2);
    default:
      return {};
  }
}

QVariant PeopleModel::sortValue(const Person& p, int column) const {
  switch (column) {
    case Id:
      return p.id;
    case State:
      return static_cast<int>(p.state);
    case Distance:
      return p.distance;
    case Angle:
      return p.angle_deg;
    case Attention:
      return p.attention;
    case Interest:
      return p.interest;
    case Face:
      return faces_.count(p.id) ? 1 : 0;
    default:
      return p.id;
  }
}

QVariant PeopleModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return {};
  const Person& p = rows_[size_t(index.row())];
  const int c = index.column();
  switch (role) {
    case Qt::DisplayRole:
      return display(p, c);
    case SortRole:
      return sortValue(p, c);
    case TrackIdRole:
      return p.id;
    case Qt::DecorationRole:
      if (c == Id) return trackColor(p.id);
      if (c == Clothes && !p.swatch.isNull()) return p.swatch;
      if (c == Face) {
        const auto f = faces_.find(p.id);
        if (f != faces_.end()) return f->second;
      }
      return {};
    case Qt::TextAlignmentRole:
      return c >= Distance && c <= Interest ? QVariant(Qt::AlignRight | Qt::AlignVCenter)
                                            : QVariant();
    case Qt::ToolTipRole:
      if (c == Clothes) return tr("strongest bins of the clothes' HSV colour model");
      if (c == Attention)
        return tr("face attention (skin share of the face box); — = no face seen yet");
      if (c == Interest) return tr("fuzzy interest in interacting; — = not confirmed yet");
      return {};
    default:
      return {};
  }
}

QVariant PeopleModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Id:
      return tr("Id");
    case State:
      return tr("State");
    case Distance:
      return tr("Distance (m)");
    case Angle:
      return tr("Angle (°)");
    case Attention:
      return tr("Attention");
    case Interest:
      return tr("Interest");
    case Clothes:
      return tr("Clothes");
    case Face:
      return tr("Face");
    default:
      return {};
  }
}

}  // namespace heed::widgets
