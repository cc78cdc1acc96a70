// pcrit table: a surrogate table from every finished point of a sweep database.
#include <cstdio>

#include "apps/cli_common.hpp"
#include "calibration/table_from_store.hpp"
#include "solver/common/errors.hpp"

namespace pcrit::cli {

Command register_table(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "table",
      "Write the surrogate table F = ΔP_c R0/G_s over (T/R0, w/R0, κ̂) from every finished point stored in a sweep "
      "database, for `--model surrogate`. Works with any pcrit binary: the provenance is the stored runs' (code "
      "version, resolution). The points must be of one configuration and fill a full grid; a point that failed and "
      "was rerun (`pcrit critical`, or `pcrit sweep` over that one point, with another --dp-guess-pa or more "
      "--undecided-retries and the same --db) is taken from its converged "
      "result and named in the table. With --censor GUARD, a point that has no converged result because its "
      "runs tripped that guard after a blocked run is written as a censored node: a lower bound at its highest "
      "blocked pressure (the model's 'no passage without lysis', docs/model.md).");
  auto db = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto json_path = std::make_shared<std::string>();
  sub->add_option("--db", *db, "sweep database (SQLite, `pcrit sweep --db`)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", *out, "the table to write (CSV with provenance comments)")->required();
  auto censor = std::make_shared<std::vector<std::string>>();
  sub->add_option("--censor", *censor,
                  "guard whose trip after a blocked run is the physical outcome (the membrane tears before the cell "
                  "passes): such points become censored nodes. Only the membrane's own limits qualify; the other "
                  "guards are numerical failures")
      ->check(CLI::IsMember({"membrane_stretch", "area_drift"}));
  add_json_option(sub, *json_path);
  return {sub, [=]() {
            const ResultStore store(*db);
            const calib::TableFromStore t = calib::table_from_store(store.critical_rows(), command_line(), *censor);
            calib::write_surrogate_table(*out, t.table);
            const std::string censored = t.censored ? " (" + std::to_string(t.censored) + " censored)" : "";
            std::fprintf(stderr, "surrogate table %s: %d points%s, %zu × %zu × %zu nodes (T/R0 × w/R0 × κ̂), code %s\n",
                         out->c_str(), t.points, censored.c_str(), t.table.t_hat.size(), t.table.w_hat.size(),
                         t.table.kappa_hat.size(), t.table.provenance.at("code_version").c_str());
            for (const auto& n : t.notes) std::fprintf(stderr, "  note: %s\n", n.c_str());
            write_json(*json_path, {{"table", *out},
                                    {"points", t.points},
                                    {"censored", t.censored},
                                    {"code_version", t.table.provenance.at("code_version")},
                                    {"notes", t.notes}});
            return kExitOk;
          }};
}

}  // namespace pcrit::cli
