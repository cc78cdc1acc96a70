#pragma once
// The messages a computing process sends about its point, one JSON object per line: each
// evaluation with the bracket so far, then the end. A forked child writes them to its pipe and
// an MPI worker forwards them unchanged, so the sweep decodes both the same way.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "solver/sweep/point_executor.hpp"

namespace pcrit {

std::string evaluation_message(const Evaluation& ev, const CriticalResult& so_far);
std::string end_message(const PointEnd& end);
std::string error_message(const std::string& what);  // an exception that ended the computation

// Turns one slot's messages back into events; call exit() once its process is gone.
class PointMessageDecoder {
 public:
  void line(int slot, const std::string& text, const PointEvents& events);
  // death: "" when the process ended normally; else why it did not. With no end message, or an
  // error message, the point died.
  void exit(int slot, const std::string& death, const PointEvents& events);

 private:
  void decode(int slot, const nlohmann::json& j, const PointEvents& events);
  std::optional<PointEnd> end_;
  CriticalResult so_far_;
  std::string error_;
};

}  // namespace pcrit
