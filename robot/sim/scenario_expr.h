#pragma once
// Numeric expressions in scenario values: numbers, parameters, + - * / ^, parentheses and
// the functions sind cosd tand atan2d sqrt abs floor mod min max rand(a,b). rand draws from the
// generator passed in (seeded per scenario run), so a run is reproducible. Pure, not shared.
#include <functional>
#include <map>
#include <random>
#include <string>

#include "core/common/result.h"

namespace heed::robot::sim {

core::Result<double> evalExpression(const std::string& text,
                                    const std::map<std::string, std::string>& params,
                                    std::mt19937_64& rng);

}  // namespace heed::robot::sim
