#pragma once
// One undoable edit of the membership editor's working rule base: the whole spec before and
// after (a few kB), so a vertex drag, a typed number, an FLL import and a revert undo alike.
// Consecutive typed changes of the same parameter merge into one step. GUI thread only.
#include <functional>

#include <QUndoCommand>

#include "core/fuzzy/engine_spec.h"

namespace heed::widgets {

class SpecEditCommand : public QUndoCommand {
 public:
  using Apply = std::function<void(const core::fuzzy::EngineSpec&)>;
  // merge_key: edits with the same non-negative key merge (e.g. variable·term·parameter).
  SpecEditCommand(core::fuzzy::EngineSpec before, core::fuzzy::EngineSpec after,
                  const QString& text, Apply apply, int merge_key = -1)
      : QUndoCommand(text),
        before_(std::move(before)),
        after_(std::move(after)),
        apply_(std::move(apply)),
        key_(merge_key) {}

  void undo() override { apply_(before_); }
  void redo() override { apply_(after_); }
  int id() const override { return key_ < 0 ? -1 : 1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const SpecEditCommand*>(other);
    if (o->key_ != key_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  core::fuzzy::EngineSpec before_, after_;
  Apply apply_;
  int key_;
};

}  // namespace heed::widgets
