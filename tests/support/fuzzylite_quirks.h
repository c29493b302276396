#pragma once
// The documented ways fuzzylite 6.0 (the oracle of the agreement tests) departs from what heed
// computes on purpose, as rewrites of an EngineSpec, so a test can compare everything else
// exactly and show that the quirk explains the whole difference.
#include <QStringList>

#include "core/fuzzy/engine_spec.h"

namespace heed::test {

// fuzzylite 6.0 applies a conclusion's hedges to the rule's degree in place
// (Consequent::modify), so every later conclusion of the same rule inherits them: in
// "then A is very X and B is Y", B gets very(w), not w. heed gives each conclusion its own
// hedges. To compare the rest of the engine, the oracle run rewrites heed's rules the way
// fuzzylite 6.0 reads them ("B is very Y"); true = some rule changed.
inline bool inheritConsequentHedges(core::fuzzy::EngineSpec& spec) {
  bool changed = false;
  for (auto& b : spec.blocks) {
    for (auto& r : b.rules) {
      const size_t then = r.text.find(" then ");
      if (then == std::string::npos) continue;
      std::string head = r.text.substr(0, then + 6), tail = r.text.substr(then + 6), with;
      if (const size_t w = tail.find(" with "); w != std::string::npos) {
        with = tail.substr(w);
        tail = tail.substr(0, w);
      }
      QStringList conclusions = QString::fromStdString(tail).split(" and ");
      QStringList inherited;  // hedges of the earlier conclusions, innermost last
      for (QString& c : conclusions) {
        QStringList w = c.simplified().split(' ');  // Var is h1 h2 … Term
        const QStringList own = w.mid(2, w.size() - 3);
        if (!inherited.isEmpty()) {
          c = (QStringList{w[0], w[1]} + own + inherited + QStringList{w.last()}).join(' ');
          changed = true;
        }
        inherited = own + inherited;
      }
      r.text = head + conclusions.join(" and ").toStdString() + with;
    }
  }
  return changed;
}

}  // namespace heed::test
