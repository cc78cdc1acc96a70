#include "solver/sweep/point_messages.hpp"

#include <nlohmann/json.hpp>

namespace pcrit {

std::string evaluation_message(const Evaluation& ev, const CriticalResult& so_far) {
  return nlohmann::json{{"evaluation", to_json(ev)}, {"lo_pa", so_far.lo_pa}, {"hi_pa", so_far.hi_pa}}.dump();
}

std::string end_message(const PointEnd& end) {
  const CriticalResult& r = end.result;
  return nlohmann::json{{"end",
                         {{"dp_c_pa", r.dp_c_pa},
                          {"lo_pa", r.lo_pa},
                          {"hi_pa", r.hi_pa},
                          {"converged", r.converged},
                          {"status", r.status}}},
                        {"wall_s", end.wall_s}}
      .dump();
}

std::string error_message(const std::string& what) { return nlohmann::json{{"error", what}}.dump(); }

void PointMessageDecoder::line(int slot, const std::string& text, const PointEvents& events) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error_ = "unreadable message '" + text.substr(0, 80) + "'";
    return;
  }
  try {
    decode(slot, j, events);
  } catch (const nlohmann::json::exception& e) {
    error_ = std::string("malformed message: ") + e.what();
  }
}

void PointMessageDecoder::decode(int slot, const nlohmann::json& j, const PointEvents& events) {
  if (j.contains("evaluation")) {
    const Evaluation ev = evaluation_from_json(j["evaluation"]);
    so_far_.lo_pa = j.at("lo_pa");
    so_far_.hi_pa = j.at("hi_pa");
    so_far_.evaluations.push_back(ev);
    events.evaluation(slot, ev, so_far_);
  } else if (j.contains("end")) {
    const auto& e = j["end"];
    PointEnd end;
    end.result.dp_c_pa = e.at("dp_c_pa");
    end.result.lo_pa = e.at("lo_pa");
    end.result.hi_pa = e.at("hi_pa");
    end.result.converged = e.at("converged");
    end.result.status = e.at("status");
    end.wall_s = j.at("wall_s");
    end_ = end;
  } else if (j.contains("error")) {
    error_ = j["error"].get<std::string>();
  }
}

void PointMessageDecoder::exit(int slot, const std::string& death, const PointEvents& events) {
  PointEnd end;
  if (end_ && error_.empty() && death.empty()) {
    end = *end_;
  } else {
    end.died = true;
    end.death = !error_.empty() ? error_ : !death.empty() ? death : "ended without a result";
  }
  end_.reset();
  so_far_ = {};
  error_.clear();
  events.end(slot, end);
}

}  // namespace pcrit
