#pragma once
// The maglev case (study "maglev", validation/cases/maglev.toml) as the name -> value map the
// audit program maglev_modal_control reads (the names of its former parameter table).

#include "case.hpp"

#include <map>
#include <string>

namespace walters::cli {

std::map<std::string, double> maglev_values(const Case& c);

} // namespace walters::cli
