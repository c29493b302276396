#pragma once
// The membership functions of a .fis file: the value of one MFk='name':'type',[parameters]
// line as a heed term. The types are MATLAB's (trimf, gaussmf …), fuzzylite 6's extensions
// (binarymf, rampmf, function …) or fuzzylite's class names (Triangle …). MATLAB orders some
// parameters differently from FLL: gaussmf [sigma mean] → Gaussian mean sigma, gbellmf
// [a b c] → Bell c a b, sigmf [a c] → Sigmoid c a, gauss2mf, dsigmf, psigmf likewise; one
// extra parameter is the height. Internal to the FIS importer.
#include <optional>
#include <string>
#include <vector>

#include "core/fuzzy/engine_spec.h"
#include "core/fuzzy/fis/fis_line.h"
#include "core/fuzzy/term/term.h"

namespace heed::core::fuzzy::fis {

// The value starting at l.text[value_at] ('name':'type',[parameters], the quotes already gone)
// as a term. `label` names the MF in messages ("MF2 of [Input1] 'service'"). nullopt after a
// problem, which is appended to `problems` with its column.
std::optional<Term> readMembership(const Line& l, size_t value_at, const std::string& label,
                                   std::vector<Diagnostic>& problems);

}  // namespace heed::core::fuzzy::fis
