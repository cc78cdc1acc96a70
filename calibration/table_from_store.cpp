#include "calibration/table_from_store.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "solver/common/errors.hpp"

namespace pcrit::calib {

namespace {
using nlohmann::json;

// The scene keys a table spans, and the cell's mesh turn, over which a node averages; everything
// else must be the same for every point.
constexpr const char* kAxes[] = {"t-um", "w-um", "gs-n-per-m", "kappa-j", "cell-turn-deg"};

// Absent from stores written before the turn was a scene key: those cells were not turned.
double turn_of(const json& scene) { return scene.value("cell-turn-deg", 0.0); }

std::string label(const json& scene) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "T %g µm, w %g µm, G_s %g N/m, κ %g J", scene["t-um"].get<double>(),
                scene["w-um"].get<double>(), scene["gs-n-per-m"].get<double>(), scene["kappa-j"].get<double>());
  std::string s = buf;
  if (turn_of(scene) != 0.0) {
    std::snprintf(buf, sizeof buf, ", mesh turn %g°", turn_of(scene));
    s += buf;
  }
  return s;
}

// The node a point belongs to: its coordinates without the mesh turn, printed exactly.
std::string node_key(const json& s) {
  char key[160];
  std::snprintf(key, sizeof key, "%.12g %.12g %.12g %.12g", s["t-um"].get<double>(), s["w-um"].get<double>(),
                s["gs-n-per-m"].get<double>(), s["kappa-j"].get<double>());
  return key;
}

// What a point's ΔP_c depends on besides its coordinates. The first pressure and the bracket's
// growth factor only change the path of the bisection, not what it converges to. The number of
// undecided retries only bounds how long a run is watched (t_max, 2 t_max, 4 t_max, … with the
// same growth): a point that converged with fewer retries had every run decided within the
// shorter watch, and a run's trajectory does not depend on the watch (CellRun), so more retries
// would have given the same runs and the same ΔP_c. The retries are reported, not compared.
//
// The membrane sub-step's safety factor is the integrator's accuracy, not the model: a point
// whose runs trip a guard at the default (0.5 · 2/ω_max) may be rerun with a finer sub-step
// (docs/model.md, "Surrogate tables"). It is compared apart (sub_step_safety()): finer
// than most points is named, coarser is refused.
const json::json_pointer kSubstepSafety("/run/run/substep_safety");

double sub_step_safety(const json& evaluation) {
  return evaluation.contains(kSubstepSafety) && evaluation.at(kSubstepSafety).is_number()
             ? evaluation.at(kSubstepSafety).get<double>()
             : 0.0;  // runs without a sub-stepped membrane
}

json configuration(json evaluation, json bisection) {
  for (const char* a : kAxes) evaluation["scene"].erase(a);
  if (evaluation.contains(kSubstepSafety)) evaluation.at(kSubstepSafety.parent_pointer()).erase("substep_safety");
  for (const char* k : {"evaluation_key", "initial_dp_pa", "expand_factor", "undecided_retries"}) bisection.erase(k);
  evaluation["bisection"] = std::move(bisection);
  return evaluation;
}

// The guard a failure tripped ("guard 'mach' tripped at step …" → "mach"), "" if none.
std::string guard_of(const std::string& status) {
  const auto g = status.find("guard '");
  if (g == std::string::npos) return {};
  return status.substr(g + 7, status.find('\'', g + 7) - (g + 7));
}

// "guard 'mach' tripped at step …" → "guard 'mach'", to name a failure in one line.
std::string short_status(const std::string& status) {
  const std::string guard = guard_of(status);
  return guard.empty() ? status.substr(0, 60) : "guard '" + guard + "'";
}

struct Point {
  json scene;
  std::vector<const StoredCriticalRow*> converged;
  int used_retries = -1;  // undecided retries of the latest converged row (the one used)
  double used_safety = 0.0;  // membrane sub-step safety of the latest converged row
  std::vector<const StoredCriticalRow*> failures;
  int failure_retries = -1;  // undecided retries of the latest failed row
  double failure_safety = 0.0;
};

// The value most of `by_value`'s keys map to (the table's own), ties to the first.
template <class K>
const K& most_common(const std::map<K, std::vector<std::string>>& by_value) {
  return std::max_element(by_value.begin(), by_value.end(),
                          [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); })
      ->first;
}

std::string joined(const std::vector<std::string>& labels) {
  std::string out;
  for (const auto& l : labels) out += (out.empty() ? "" : ", ") + l;
  return out;
}
}  // namespace

TableFromStore table_from_store(const std::vector<StoredCriticalRow>& rows, const std::string& command,
                                const std::vector<std::string>& censor_guards) {
  if (rows.empty()) throw InputError("--db: the database holds no finished point");
  json config0;
  std::map<std::string, Point> points;  // keyed by the coordinates, printed exactly
  for (const auto& r : rows) {
    const json bisection = json::parse(r.bisection_json, nullptr, false);
    const json evaluation = json::parse(r.evaluation_json, nullptr, false);
    if (bisection.is_discarded() || evaluation.is_discarded() || !evaluation.contains("scene"))
      throw InputError("--db: a finished point has no stored inputs (bisection " + r.bisection_json +
                       "); the table cannot say what it holds");
    for (const char* a : {"t-um", "w-um", "gs-n-per-m", "kappa-j", "r0-um", "d-over-r0"})
      if (!evaluation["scene"].contains(a) || !evaluation["scene"][a].is_number())
        throw InputError(std::string("--db: a finished point's stored scene has no number '") + a + "' (" +
                         r.evaluation_json.substr(0, 200) + ")");
    if (!bisection.contains("rel_tol") || !bisection["rel_tol"].is_number())
      throw InputError("--db: a finished point's bisection inputs have no number 'rel_tol' (" + r.bisection_json + ")");
    const json config = configuration(evaluation, bisection);
    if (config0.is_null()) {
      config0 = config;
    } else if (config != config0) {
      const std::string path = json::diff(config0, config).at(0).at("path");
      const json::json_pointer p(path);
      throw InputError("--db: the points are not of one configuration: " + path + " is " +
                       (config0.contains(p) ? config0.at(p).dump() : "absent") + " at one point and " +
                       (config.contains(p) ? config.at(p).dump() : "absent") + " at " + label(evaluation["scene"]) +
                       "; a table holds one model, resolution and code version");
    }
    const json& s = evaluation["scene"];
    char turn[40];
    std::snprintf(turn, sizeof turn, " %.12g", turn_of(s));
    Point& pt = points[node_key(s) + turn];
    pt.scene = s;
    if (r.result.converged) {
      pt.converged.push_back(&r);
      pt.used_retries = bisection.value("undecided_retries", -1);
      pt.used_safety = sub_step_safety(evaluation);
    } else {
      pt.failures.push_back(&r);
      pt.failure_retries = bisection.value("undecided_retries", -1);
      pt.failure_safety = sub_step_safety(evaluation);
    }
  }

  TableFromStore out;
  auto sample = [](const json& s, double dp_pa, bool censored) {
    return CriticalPressureSample{s["t-um"].get<double>() * 1e-6, s["w-um"].get<double>() * 1e-6,
                                  s["gs-n-per-m"].get<double>(), s["kappa-j"].get<double>(), dp_pa, censored,
                                  turn_of(s)};
  };
  std::map<int, std::vector<std::string>> by_retries;  // undecided retries of the rows used → their points
  std::map<double, std::vector<std::string>> by_safety;  // their membrane sub-step safety → their points
  std::vector<CriticalPressureSample> samples;
  std::set<std::string> nodes;  // the samples' nodes (a node holds one sample per mesh turn)
  std::string missing;
  int n_missing = 0;
  for (const auto& [key, pt] : points) {
    if (pt.converged.empty()) {
      const StoredCriticalRow* last = pt.failures.empty() ? nullptr : pt.failures.back();
      const std::string guard = last ? guard_of(last->result.status) : std::string();
      // Highest blocked pressure over every attempt: a blocked run is an outcome whichever attempt ran it.
      double blocked_pa = 0.0;
      for (const auto* f : pt.failures) blocked_pa = std::max(blocked_pa, f->result.lo_pa);
      if (!guard.empty() && blocked_pa > 0.0 &&
          std::find(censor_guards.begin(), censor_guards.end(), guard) != censor_guards.end()) {
        char note[200];
        std::snprintf(note, sizeof note, ": censored, blocked up to %.6g Pa, then guard '%s' (%zu attempt(s)); carried as a lower bound",
                      blocked_pa, guard.c_str(), pt.failures.size());
        out.notes.push_back(label(pt.scene) + note);
        by_retries[pt.failure_retries].push_back(label(pt.scene));
        by_safety[pt.failure_safety].push_back(label(pt.scene));
        samples.push_back(sample(pt.scene, blocked_pa, true));
        nodes.insert(node_key(pt.scene));
        ++out.censored;
        continue;
      }
      missing += "\n  " + label(pt.scene) + ": " + (last ? last->result.status : std::string("no result"));
      ++n_missing;
      continue;
    }
    const StoredCriticalRow& use = *pt.converged.back();  // rows are oldest first
    if (!pt.failures.empty())
      out.notes.push_back(label(pt.scene) + ": converged on a rerun after " + short_status(pt.failures.front()->result.status));
    if (pt.converged.size() > 1) {
      std::string values;
      for (const auto* c : pt.converged) {
        char v[32];
        std::snprintf(v, sizeof v, "%.6g", c->result.dp_c_pa);
        values += (values.empty() ? "" : ", ") + std::string(v);
      }
      out.notes.push_back(label(pt.scene) + ": " + std::to_string(pt.converged.size()) + " converged results (" + values +
                          " Pa), the latest used");
    }
    by_retries[pt.used_retries].push_back(label(pt.scene));
    by_safety[pt.used_safety].push_back(label(pt.scene));
    samples.push_back(sample(pt.scene, use.result.dp_c_pa, false));
    nodes.insert(node_key(pt.scene));
  }
  if (n_missing > 0)
    throw NumericalError("table_point_failed", n_missing,
                         std::to_string(n_missing) + " point(s) have no converged result; no table written (rerun them, "
                                                     "e.g. `pcrit sweep` over that one point with the same options and --db, and another --dp-guess-pa or, "
                                                     "if undecided, more --undecided-retries; or, where a study showed a guard's trip is "
                                                     "the physical outcome, --censor GUARD):" +
                             missing);
  out.points = static_cast<int>(nodes.size());
  const double table_safety = most_common(by_safety);
  for (const auto& [safety, labels] : by_safety) {
    if (safety == table_safety) continue;
    char v[120];
    std::snprintf(v, sizeof v, "membrane sub-step safety %g at ", safety);
    char common[60];
    std::snprintf(common, sizeof common, " (most points: %g)", table_safety);
    if (safety > table_safety)
      throw InputError("--db: the points are not of one configuration: " + std::string(v) + joined(labels) + common +
                       "; a point may be rerun with a finer membrane sub-step than the table's, not a coarser one");
    out.notes.push_back(v + joined(labels) + common);
  }

  const double r0_m = config0["scene"]["r0-um"].get<double>() * 1e-6;
  std::map<std::string, std::string> provenance = sweep_table_provenance(
      config0.value(json::json_pointer("/run/model"), std::string()) == "sph-membrane",
      config0["scene"]["d-over-r0"].get<double>(), config0["bisection"]["rel_tol"].get<double>(), r0_m,
      config0.value("code_version", "unknown"), command);
  // Name the points of every count but the most common one. The table stands for the largest
  // count (configuration() says why); the common one is what a reader checks the others against.
  const int common_retries = most_common(by_retries);
  for (const auto& [retries, labels] : by_retries)
    if (retries != common_retries)
      out.notes.push_back("undecided retries " + std::to_string(retries) + " at " + joined(labels) + " (most points: " +
                          std::to_string(common_retries) + ")");
  std::string notes;
  for (const auto& n : out.notes) notes += (notes.empty() ? "" : "; ") + n;
  if (!notes.empty()) provenance["notes"] = notes;
  out.table = make_surrogate_table(samples, r0_m, provenance);
  return out;
}

}  // namespace pcrit::calib
