// pcrit sweep: ΔP_c over a grid of scenes, stored in SQLite and resumable.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "apps/cli_common.hpp"
#include "calibration/first_guess.hpp"
#include "calibration/surrogate_table.hpp"
#include "pcrit_version.hpp"
#include "solver/common/errors.hpp"
#include "solver/common/format.hpp"
#include "solver/scene/scene_fields.hpp"
#include "solver/sweep/run_sweep.hpp"
#ifdef PCRIT_WITH_MPI
#include "solver/sweep/mpi/mpi_sweep.hpp"
#endif

namespace pcrit::cli {

namespace {
// "kappa-j=2e-19 t-um=3 w-um=2.4 " : a grid point in progress lines and messages.
std::string point_label(const GridPoint& p) {
  std::string s;
  for (const auto& [k, v] : p.coordinates) s += k + "=" + short_number(v) + " ";
  return s;
}

// "12 min", "1.5 h": a time left, as a person reads it.
std::string duration_label(double s) {
  char buf[32];
  if (s < 90) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 5400) std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

void print_point(const SweepPointResult& r, const SweepProgress& p) {
  std::fprintf(stderr, "[%d/%d] %s ΔP_c = %.4f Pa [%.4f, %.4f] %s%s; %d failed, %d running%s\n", p.done, p.total,
               point_label(r.point).c_str(), r.dp_c_pa, r.lo_pa, r.hi_pa, r.status.c_str(),
               r.from_store ? " (stored)" : "", p.failed, p.running,
               p.eta_s >= 0 ? (", about " + duration_label(p.eta_s) + " left").c_str() : "");
}

calib::CriticalPressureSample sample_at(const GridPoint& p, double dp_c_pa) {
  const Scene& s = p.scene;
  return {s.geometry.t_m, s.geometry.w_m, s.membrane.gs_n_per_m, s.membrane.kappa_j, dp_c_pa, false, s.cell_turn_deg};
}

// Before any run: the grid must fill a full (T/R0, w/R0, κ̂) table (the same check as the
// table's, on a placeholder ΔP_c), so that a sweep of hours does not end without one.
void check_table_grid(const std::vector<GridPoint>& points, const Scene& base) {
  std::vector<calib::CriticalPressureSample> samples;
  for (const auto& p : points) samples.push_back(sample_at(p, 1.0));
  try {
    calib::make_surrogate_table(samples, base.membrane.shape.r0_m, {});
  } catch (const InputError& e) {
    throw InputError(std::string("--surrogate-table with this --grid: ") + e.what());
  }
}

// The sweep as a surrogate table (calibration/surrogate_table.hpp), with its provenance.
void write_table(const std::string& path, const Scene& base, const CriticalCliOptions& opts,
                 const std::vector<SweepPointResult>& results, const std::string& command) {
  std::vector<calib::CriticalPressureSample> samples;
  for (const auto& r : results) {
    if (!r.converged)
      throw NumericalError("sweep_not_converged", r.evaluations,
                           "--surrogate-table: a point ended with status '" + r.status + "' (bracket [" +
                               std::to_string(r.lo_pa) + ", " + std::to_string(r.hi_pa) + "] Pa); no table written");
    samples.push_back(sample_at(r.point, r.dp_c_pa));
  }
  double spread = 0;
  const calib::SurrogateTable t = calib::make_surrogate_table(
      samples, base.membrane.shape.r0_m,
      calib::sweep_table_provenance(opts.method != "quasi-static", base.d_over_r0, opts.critical.bisection.rel_tol,
                                    base.membrane.shape.r0_m, kCodeVersion, command),
      &spread);
  calib::write_surrogate_table(path, t);
  std::fprintf(stderr, "surrogate table %s: %zu × %zu × %zu nodes (T/R0 × w/R0 × κ̂)%s\n", path.c_str(),
               t.t_hat.size(), t.w_hat.size(), t.kappa_hat.size(),
               spread > 0 ? (", largest spread at a shared node " + std::to_string(spread)).c_str() : "");
}
}  // namespace

Command register_sweep(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "sweep",
      "ΔP_c [Pa] over a grid of scene keys, e.g. --grid \"t_um=3.0,3.6 w_um=1.8:3.0:0.3\" (lists or "
      "start:stop:step, inclusive). Every point and every run is stored in --db; rerun the same command after an "
      "interruption and finished work is not recomputed. Takes every option of `critical`. Under `mpirun -np N` "
      "(a build with -DPCRIT_WITH_MPI=ON) rank 0 hands the points out to all N ranks and alone writes --db.");
  auto scene = std::make_shared<Scene>();
  auto opts = std::make_shared<CriticalCliOptions>();
  auto json_path = std::make_shared<std::string>();
  auto grid = std::make_shared<std::string>();
  auto csv_path = std::make_shared<std::string>();
  auto table_path = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);

  add_scene_options(sub, scene);
  add_run_options(sub, opts->coupled.run);
  add_critical_options(sub, *opts);
  add_quasi_static_options(sub, opts->quasi_static);
  add_json_option(sub, *json_path);
  sub->add_option("--grid", *grid, "grid over scene keys (see above)")->required();
  sub->add_flag("--dp-guess-learn", opts->dp_guess_learn,
                "each point's first pressure: --dp-guess-table's ΔP_c × (ΔP_c / table value) of the nearest "
                "point finished so far, instead of × --dp-guess-scale")
      ->needs(sub->get_option("--dp-guess-table"))->group("Bisection");
  sub->add_option("--threads", *threads,
                  "OpenMP threads of each point's computation; 0: OpenMP's default (OMP_NUM_THREADS, else every "
                  "core), except under mpirun, where it is 1 unless OMP_NUM_THREADS is set, so that ranks × threads "
                  "fits the node")
      ->check(CLI::Range(0, 1024))->capture_default_str();
  sub->add_option("--csv", *csv_path, "also write the points as CSV");
  sub->add_option("--surrogate-table", *table_path,
                  "also write the points as a surrogate table F = ΔP_c R0/G_s over (T/R0, w/R0, κ̂) for "
                  "`--model surrogate` (the grid must cover a full T × w × κ̂ grid, every point converged)");
  return {sub, [=]() {
            validate_scene(*scene);
            finish_critical_options(*opts, *sub);
            if (opts->critical.db_path.empty()) throw InputError("--db FILE is required for a sweep");
            const auto points = expand_grid(*scene, parse_grid(*grid));
            if (!table_path->empty()) check_table_grid(points, *scene);
            const auto t0 = std::chrono::steady_clock::now();
            const EvaluatorFactory factory = evaluator_factory(*opts);
            SweepCallbacks tell;
            tell.evaluation = [&](const GridPoint& p, const Evaluation& e, const CriticalResult& so_far) {
              std::fprintf(stderr, "%s", point_label(p).c_str());
              print_evaluation(e, so_far);
            };
            tell.point = [&](const SweepPointResult& r, const SweepProgress& p) {
              print_point(r, p);
              if (opts->dp_guess_learn && r.converged) opts->table_guess->learn(r.point.scene, r.dp_c_pa);
            };
            tell.death = [](const GridPoint& p, const std::string& death, const std::string& slot, bool retried) {
              std::fprintf(stderr, "%s: the computation on %s died (%s); %s\n", point_label(p).c_str(), slot.c_str(),
                           death.c_str(), retried ? "the point goes to another slot" : "the point is given up");
            };
            std::vector<SweepPointResult> results;
            bool swept = false;
#ifdef PCRIT_WITH_MPI
            std::optional<MpiWorld> mpi;
            if (started_by_mpirun()) {
              if (opts->dp_guess_learn)
                throw InputError("--dp-guess-learn cannot run under mpirun: each point's first guess would depend on "
                                 "which points other ranks finished first, and a rerun would not find them");
              mpi.emplace();
              if (*threads == 0 && !std::getenv("OMP_NUM_THREADS")) *threads = 1;
            }
            if (mpi && mpi->size() > 1) {
              if (mpi->rank() != 0) {
                serve_points(points, factory, *threads);
                return 0;
              }
              MpiPointExecutor ranks(*mpi, points, factory, *threads);
              std::fprintf(stderr, "sweep: %zu points on %d ranks, %d thread(s) each\n", points.size(), mpi->size(),
                           *threads > 0 ? *threads : omp_get_max_threads());
              results = run_sweep(points, opts->critical, factory, ranks, tell);
              swept = true;
            }
#endif
            if (!swept) {
              if (*threads > 0) omp_set_num_threads(*threads);
              InProcessExecutor here(points, factory);
              results = run_sweep(points, opts->critical, factory, here, tell);
            }
            nlohmann::json out = nlohmann::json::array();
            FILE* csv = csv_path->empty() ? nullptr : std::fopen(csv_path->c_str(), "w");
            if (!csv_path->empty() && !csv) throw InputError("--csv: cannot write '" + *csv_path + "'");
            bool header = false;
            for (const auto& r : results) {
              nlohmann::json p;
              for (const auto& [k, v] : r.point.coordinates) p[k] = v;
              out.push_back({{"point", p},
                             {"dp_c_pa", r.dp_c_pa},
                             {"bracket_pa", {r.lo_pa, r.hi_pa}},
                             {"converged", r.converged},
                             {"status", r.status},
                             {"evaluations", r.evaluations},
                             {"wall_s", r.wall_s},
                             {"from_store", r.from_store}});
              if (csv) {
                if (!header) {
                  for (const auto& [k, v] : r.point.coordinates) std::fprintf(csv, "%s,", k.c_str());
                  std::fprintf(csv, "dp_c_pa,lo_pa,hi_pa,converged,status,evaluations,wall_s\n");
                  header = true;
                }
                for (const auto& [k, v] : r.point.coordinates) std::fprintf(csv, "%.6g,", v);
                std::string status = r.status;  // a failure's message may hold commas
                std::replace(status.begin(), status.end(), ',', ';');
                std::fprintf(csv, "%.6g,%.6g,%.6g,%d,%s,%d,%.3f\n", r.dp_c_pa, r.lo_pa, r.hi_pa, r.converged ? 1 : 0,
                             status.c_str(), r.evaluations, r.wall_s);
              }
            }
            if (csv) std::fclose(csv);
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            write_json(*json_path, {{"points", out}, {"wall_s", wall}, {"run_options", factory.run_options}});
            std::printf("%zu points, %.1f s\n", results.size(), wall);
            // Points whose runs blew up, or given up after their computations died: every other point
            // ran and is in the CSV/JSON, but the sweep is not a result (exit 3), and no table is made.
            std::string failed;
            int n_failed = 0;
            for (const auto& r : results)
              if (is_failure(r)) {
                ++n_failed;
                failed += point_label(r.point) + "; ";
              }
            if (n_failed > 0)
              throw NumericalError("sweep_points_failed", n_failed,
                                   std::to_string(n_failed) + " point(s) failed (" + failed +
                                       "see the status in --json/--csv); no table written");
            if (!table_path->empty()) write_table(*table_path, *scene, *opts, results, command_line());
            return 0;
          }};
}

}  // namespace pcrit::cli
