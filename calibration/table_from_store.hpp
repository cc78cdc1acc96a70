#pragma once
// A surrogate table from every finished point of a sweep database (`pcrit table`), whatever
// binary reads it: the points carry their own scene, run options and code version, so the
// table's provenance is the runs', not the reader's. One configuration per table: points that
// differ in anything but T, w, G_s and κ (resolution, run options, tolerance, code version)
// are refused. A point that was rerun after a failure (e.g. from another first pressure, or
// with more undecided retries) is taken from its converged result, and the table says so.
// The undecided retries are not part of the configuration (table_from_store.cpp says why);
// points that used another number than most are named in the notes. Points that differ only in
// the cell's mesh turn (Scene::cell_turn_deg) are one node, the mean of its turns; every node must
// hold the same turns, and the provenance line `mesh_turns` names them with the standard error.
#include <string>
#include <vector>

#include "calibration/surrogate_table.hpp"
#include "solver/critical/result_store.hpp"

namespace pcrit::calib {

struct TableFromStore {
  SurrogateTable table;
  std::vector<std::string> notes;  // retried points, points with more than one converged result, censored points
  int points = 0;                  // distinct (T, w, G_s, κ) points used
  int censored = 0;                // censored results among them, one per mesh turn (see below)
};

// InputError (exit 2) for mixed configurations, rows whose key was never described, or a grid
// that is not full; NumericalError (exit 3) naming every point with no converged result.
// `command` goes into the provenance (sweep_table_provenance).
// `censor_guards` (e.g. {"membrane_stretch"}): a point with no converged result whose latest
// attempt tripped one of these guards, after a blocked run, becomes a censored node at its highest
// blocked pressure (surrogate_table.hpp): the model's "no passage without tearing the membrane"
// (docs/model.md). Only what the caller names: a guard is a physical outcome only where a study
// showed it is one (docs/results.md shows it for the membrane-stretch guard at the tight-pore corner).
TableFromStore table_from_store(const std::vector<StoredCriticalRow>& rows, const std::string& command,
                                const std::vector<std::string>& censor_guards = {});

}  // namespace pcrit::calib
