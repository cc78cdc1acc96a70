#include "solver/critical/result_store.hpp"

#include <sqlite3.h>

#include <nlohmann/json.hpp>

#include "solver/common/errors.hpp"

namespace pcrit {

namespace {
// RAII prepared statement.
class Stmt {
 public:
  Stmt(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK)
      throw InputError(std::string("result database: ") + sqlite3_errmsg(db));
  }
  ~Stmt() { sqlite3_finalize(s_); }
  Stmt& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.c_str(), -1, SQLITE_TRANSIENT);
    return *this;
  }
  Stmt& bind(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  Stmt& bind(int i, int v) {
    sqlite3_bind_int(s_, i, v);
    return *this;
  }
  Stmt& reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw InputError(std::string("result database: ") + sqlite3_errmsg(db_));
  }
  double real(int c) const { return sqlite3_column_double(s_, c); }
  int integer(int c) const { return sqlite3_column_int(s_, c); }
  std::string text(int c) const {
    const unsigned char* t = sqlite3_column_text(s_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};
}  // namespace

ResultStore::ResultStore(const std::string& path) : path_(path) {
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError("--db '" + path + "': cannot open result database: " + msg);
  }
  sqlite3_busy_timeout(db_, 60000);  // several sweep processes may share one file
  exec("PRAGMA journal_mode=WAL");
  // In WAL mode NORMAL syncs at checkpoints, not at every commit: a killed process loses no
  // committed row, a power cut may lose the last ones, and the file is never corrupt. A commit then
  // costs tens of µs instead of an fsync, which is what rank 0 of an MPI sweep pays per message.
  exec("PRAGMA synchronous=NORMAL");
  exec(
      "CREATE TABLE IF NOT EXISTS keys (key TEXT PRIMARY KEY, inputs_json TEXT NOT NULL);"
      "CREATE TABLE IF NOT EXISTS evaluations (key TEXT NOT NULL, dp_pa REAL NOT NULL, t_max_factor REAL NOT NULL,"
      " outcome TEXT NOT NULL, t_sim_s REAL, wall_s REAL, warm_start INTEGER,"
      " created_utc TEXT DEFAULT CURRENT_TIMESTAMP, density_scale REAL NOT NULL DEFAULT 0, reynolds REAL,"
      " mach REAL, PRIMARY KEY (key, dp_pa, t_max_factor, density_scale));"
      "CREATE TABLE IF NOT EXISTS critical (key TEXT PRIMARY KEY, inputs_json TEXT NOT NULL, dp_c_pa REAL,"
      " lo_pa REAL, hi_pa REAL, converged INTEGER, status TEXT, evaluations INTEGER, wall_s REAL,"
      " created_utc TEXT DEFAULT CURRENT_TIMESTAMP);");
  Stmt columns(db_, "SELECT COUNT(*) FROM pragma_table_info('evaluations') WHERE name = 'density_scale'");
  columns.step();
  scaled_evaluations_ = columns.integer(0) > 0;
}

// A store whose evaluations table lacks the density-scale columns gets them at its first write,
// not when it is only read. Its primary key stays (key, ΔP, t_max factor): two runs at
// one ΔP and two scales then keep the later, and the other is run again if asked for.
void ResultStore::add_scale_columns() {
  if (scaled_evaluations_) return;
  exec("ALTER TABLE evaluations ADD COLUMN density_scale REAL NOT NULL DEFAULT 0;"
       "ALTER TABLE evaluations ADD COLUMN reynolds REAL; ALTER TABLE evaluations ADD COLUMN mach REAL;");
  scaled_evaluations_ = true;
}

ResultStore::~ResultStore() { sqlite3_close(db_); }

void ResultStore::exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw InputError("result database '" + path_ + "': " + msg);
  }
}

void ResultStore::describe_key(const std::string& key, const std::string& inputs_json) {
  Stmt(db_, "INSERT OR IGNORE INTO keys (key, inputs_json) VALUES (?, ?)").bind(1, key).bind(2, inputs_json).step();
}

std::vector<Evaluation> ResultStore::evaluations(const std::string& key) const {
  Stmt s(db_, scaled_evaluations_
                  ? "SELECT dp_pa, t_max_factor, outcome, t_sim_s, wall_s, warm_start, density_scale, reynolds, mach "
                    "FROM evaluations WHERE key = ? ORDER BY rowid"
                  : "SELECT dp_pa, t_max_factor, outcome, t_sim_s, wall_s, warm_start, 0, 0, 0 FROM evaluations "
                    "WHERE key = ? ORDER BY rowid");
  s.bind(1, key);
  std::vector<Evaluation> out;
  while (s.step()) {
    Evaluation ev;
    ev.dp_pa = s.real(0);
    ev.t_max_factor = s.real(1);
    ev.outcome = outcome_from_string(s.text(2));
    ev.t_sim_s = s.real(3);
    ev.wall_s = s.real(4);
    ev.warm_start = s.integer(5) != 0;
    ev.density_scale = s.real(6);
    ev.reynolds = s.real(7);
    ev.mach = s.real(8);
    ev.cached = true;
    out.push_back(ev);
  }
  return out;
}

void ResultStore::store_evaluation(const std::string& key, const Evaluation& ev) {
  add_scale_columns();
  Stmt(db_,
       "INSERT OR REPLACE INTO evaluations (key, dp_pa, t_max_factor, outcome, t_sim_s, wall_s, warm_start, "
       "density_scale, reynolds, mach) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, key)
      .bind(2, ev.dp_pa)
      .bind(3, ev.t_max_factor)
      .bind(4, std::string(to_string(ev.outcome)))
      .bind(5, ev.t_sim_s)
      .bind(6, ev.wall_s)
      .bind(7, ev.warm_start ? 1 : 0)
      .bind(8, ev.density_scale)
      .bind(9, ev.reynolds)
      .bind(10, ev.mach)
      .step();
}

std::optional<StoredCritical> ResultStore::find_critical(const std::string& key) const {
  Stmt s(db_, "SELECT dp_c_pa, lo_pa, hi_pa, converged, status, evaluations, wall_s FROM critical WHERE key = ?");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return StoredCritical{s.real(0), s.real(1), s.real(2), s.integer(3) != 0, s.text(4), s.integer(5), s.real(6)};
}

void ResultStore::store_critical(const std::string& key, const std::string& inputs_json, const CriticalResult& r,
                                 double wall_s) {
  Stmt(db_,
       "INSERT OR REPLACE INTO critical (key, inputs_json, dp_c_pa, lo_pa, hi_pa, converged, status, evaluations, "
       "wall_s) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, key)
      .bind(2, inputs_json)
      .bind(3, r.dp_c_pa)
      .bind(4, r.lo_pa)
      .bind(5, r.hi_pa)
      .bind(6, r.converged ? 1 : 0)
      .bind(7, r.status)
      .bind(8, static_cast<int>(r.evaluations.size()))
      .bind(9, wall_s)
      .step();
}

std::vector<StoredCriticalRow> ResultStore::critical_rows() const {
  std::vector<StoredCriticalRow> rows;
  Stmt s(db_,
         "SELECT inputs_json, dp_c_pa, lo_pa, hi_pa, converged, status, evaluations, wall_s, created_utc FROM critical "
         "ORDER BY created_utc, rowid");
  while (s.step())
    rows.push_back({s.text(0), "",
                    StoredCritical{s.real(1), s.real(2), s.real(3), s.integer(4) != 0, s.text(5), s.integer(6), s.real(7)},
                    s.text(8)});
  Stmt k(db_, "SELECT inputs_json FROM keys WHERE key = ?");
  for (auto& r : rows) {
    const auto j = nlohmann::json::parse(r.bisection_json, nullptr, false);
    if (j.is_discarded() || !j.contains("evaluation_key")) continue;
    k.reset().bind(1, j["evaluation_key"].get<std::string>());
    if (k.step()) r.evaluation_json = k.text(0);
  }
  return rows;
}

int ResultStore::count_evaluations(const std::string& key) const {
  Stmt s(db_, "SELECT COUNT(*) FROM evaluations WHERE key = ?");
  s.bind(1, key);
  s.step();
  return s.integer(0);
}

}  // namespace pcrit
