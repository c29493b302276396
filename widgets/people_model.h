#pragma once
// The tracked people as a table: id, state, distance, angle, face attention, interest, a
// swatch of the clothes colour model and the last face crop (both as DecorationRole images).
// Rows follow the tracks by id: an update changes, inserts and removes rows in place, so
// selections and sort order survive frames. SortRole gives numbers for sorting, TrackIdRole
// the id of a row. GUI thread only.
#include <map>
#include <vector>

#include <QAbstractTableModel>
#include <QImage>

#include "core/color/color_model.h"
#include "core/pipeline/perception_result.h"

namespace heed::widgets {

class PeopleModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Id, State, Distance, Angle, Attention, Interest, Clothes, Face, ColumnCount };
  enum Role { SortRole = Qt::UserRole + 1, TrackIdRole };

  explicit PeopleModel(QObject* parent = nullptr);

  // The layout the tracker's colour models use (to draw the swatches).
  void setColorLayout(const core::ColorModelOptions& layout) { layout_ = layout; }
  // One frame: the tracks and the face crops that came with them. A person keeps the last
  // face crop seen until their track is gone.
  void setPeople(const std::vector<core::Track>& tracks, const std::vector<core::FaceCrop>& faces);
  void setResult(const core::PerceptionResult& result) { setPeople(result.tracks, result.faces); }

  int rowOf(int track_id) const;  // -1 if not listed
  int trackId(int row) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  struct Person {
    int id = 0;
    core::TrackState state = core::TrackState::Tentative;
    double distance = 0, angle_deg = 0, attention = -1, interest = -1;
    QImage swatch;
  };
  Person makePerson(const core::Track& t) const;
  QVariant display(const Person& p, int column) const;
  QVariant sortValue(const Person& p, int column) const;

  std::vector<Person> rows_;
  std::map<int, QImage> faces_;  // last face crop per track id
  core::ColorModelOptions layout_;
};

}  // namespace heed::widgets
