#pragma once
// SceneBuilder: turns a Scenario into renderer materials and primitives — the static scenery
// once, each person's body (legs, torso, shoulders, arms, neck, head) every frame from the
// person's state. Not shared between threads.
#include <string>
#include <vector>

#include "core/common/result.h"
#include "robot/sim/person_script.h"
#include "robot/sim/primitive.h"
#include "robot/sim/scenario.h"
#include "robot/sim/scene_renderer.h"

namespace heed::robot::sim {

// Body geometry of a person, for the ground truth (face box) and the renderer.
struct BodyDims {
  double s = 1, w = 1, height = 1.75;
  double head_cz = 0, head_rx = 0, head_ry = 0, head_rz = 0;
  double face_top = 0, face_chin = 0;  // z of brow line and chin (world, absolute)
};
BodyDims bodyDims(const PersonSpec& p);

class SceneBuilder {
 public:
  // Loads textures and faces into the renderer; errors name the file.
  core::Status build(const Scenario& sc, SceneRenderer& renderer);
  const std::vector<Primitive>& scenery() const { return scenery_; }
  const std::string& sceneryName(size_t i) const {
    return scenery_names_[i];
  }  // "wall 'room-east'"
  void addPerson(int id, const PersonSpec& spec, const PersonState& st,
                 std::vector<Primitive>& out) const;

 private:
  struct PersonMaterials {
    int16_t legs, torso, shoulders, arms, neck, head;
  };
  class Materials;  // the textures and materials of one build()
  core::Status addRoom(const Scenario& sc, Materials& m);
  core::Status addBox(const BoxSpec& b, Materials& m);
  core::Result<PersonMaterials> personMaterials(const PersonSpec& p, Materials& m);
  std::vector<Primitive> scenery_;
  std::vector<std::string> scenery_names_;
  std::vector<PersonMaterials> people_;
};

}  // namespace heed::robot::sim
