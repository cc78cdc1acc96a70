#pragma once
// Numbers in messages and shown defaults: the shortest stream form, 6 significant digits
// (0.1, 5e-06, 1e-09), where std::to_string would print 1e-9 as 0.000000.
#include <sstream>
#include <string>

namespace pcrit {

inline std::string short_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace pcrit
