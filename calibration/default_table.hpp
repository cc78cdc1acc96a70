#pragma once
// The table `--model surrogate` answers from when no --table is given: data/surrogate/static_d02.csv
// (the static threshold at the converged settings, docs/model.md, "The default table"), compiled
// into the binary so that it answers wherever the binary runs. CMake reads the file at configure
// time and reconfigures when it changes.
#include <string>

#include "calibration/surrogate_table.hpp"

namespace pcrit::calib {

// The repository path the built-in table was compiled from: what messages and JSON call it.
extern const char* const kDefaultTableName;

// Parsed once; validated as any table file is.
const SurrogateTable& default_surrogate_table();

}  // namespace pcrit::calib
