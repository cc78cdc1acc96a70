#include "calibration/critical_pressure_model.hpp"

#include <iostream>

namespace pcrit::calib {

double CriticalPressureModel::dp_c_pa(const DesignPoint& p) const {
  Prediction r = predict(p);
  if (r.has_note()) {
    const std::string msg = "warning: " + name() + ": " + r.note;
    if (sink_)
      sink_(msg);
    else
      std::cerr << "pcrit: " << msg << "\n";
  }
  return r.dp_c_pa;
}

}  // namespace pcrit::calib
