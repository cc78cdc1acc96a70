#include "calibration/default_table.hpp"

namespace pcrit::calib {

extern const char* const kDefaultTableText;  // generated from the CSV (calibration/CMakeLists.txt)

const SurrogateTable& default_surrogate_table() {
  static const SurrogateTable table = parse_surrogate_table(std::string(kDefaultTableName) + " (built in)",
                                                            kDefaultTableText);
  return table;
}

}  // namespace pcrit::calib
