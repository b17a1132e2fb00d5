// The sweep database on SQLite (lash/sweep/database.hpp).
#include "lash/sweep/database.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <ostream>
#include <set>

#include "lash/io/error.hpp"
#include "lash/version.hpp"
#include "value_text.hpp"

namespace lash::sweep {
namespace {

using io::ConfigError;
using io::OutputError;

constexpr const char* kFormat = "lash-sweep 1";

/// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) fail("cannot prepare a statement");
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const noexcept { return s_; }
  /// SQLITE_ROW or SQLITE_DONE; anything else throws.
  int step() {
    const int rc = sqlite3_step(s_);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) fail("cannot read or write");
    return rc;
  }
  void reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  void bind(int i, const std::string& t) {
    sqlite3_bind_text(s_, i, t.c_str(), static_cast<int>(t.size()), SQLITE_TRANSIENT);
  }
  void bind(int i, std::int64_t v) { sqlite3_bind_int64(s_, i, v); }
  std::string text(int col) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(s_, col));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(s_, col))) : std::string();
  }
  [[noreturn]] void fail(const char* what) const {
    throw OutputError("--db", what, path_ + ": " + sqlite3_errmsg(db_));
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
  std::string path_;
};

void exec(sqlite3* db, const char* sql, const std::string& path) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string m = err ? err : sqlite3_errmsg(db);
    sqlite3_free(err);
    throw OutputError("--db", "cannot read or write", path + ": " + m);
  }
}

sqlite3* open_raw(const std::string& path, int flags) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string m = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw OutputError("--db", "cannot open", path + ": " + m);
  }
  sqlite3_busy_timeout(db, 10000);
  return db;
}

std::string meta(sqlite3* db, const std::string& path, const char* key) {
  Statement s(db, "SELECT value FROM meta WHERE key = ?1", path);
  s.bind(1, std::string(key));
  if (s.step() != SQLITE_ROW) return {};
  return s.text(0);
}

/// A JSON value as a CSV field: numbers shortest round-trip, strings quoted when needed, null empty.
std::string csv_field(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) return float_text(v.get<double>());
  if (v.is_number() || v.is_boolean()) return v.dump();
  std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

struct SweepDatabase::Impl {
  sqlite3* db = nullptr;
  std::string path;
  ~Impl() { sqlite3_close(db); }

  /// Check that this is a lash sweep database (ConfigError otherwise).
  void check_format() {
    Statement s(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name IN ('meta', 'samples')", path);
    s.step();
    if (sqlite3_column_int(s.get(), 0) != 2 || meta(db, path, "format") != kFormat)
      throw ConfigError("--db", "is not a lash sweep database", path);
  }
};

SweepDatabase::SweepDatabase(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SweepDatabase::SweepDatabase(SweepDatabase&&) noexcept = default;
SweepDatabase& SweepDatabase::operator=(SweepDatabase&&) noexcept = default;
SweepDatabase::~SweepDatabase() = default;

SweepDatabase SweepDatabase::open(const std::filesystem::path& path, const SweepDefinition& def) {
  const std::string p = path.string();
  const std::string definition = def.canonical().dump();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    // Created complete under a temporary name, then renamed: a database either holds its definition
    // or does not exist.
    const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
    std::filesystem::remove(tmp, ec);
    {
      Impl t;
      t.path = tmp.string();
      t.db = open_raw(t.path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
      exec(t.db,
           "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
           "CREATE TABLE samples(idx INTEGER PRIMARY KEY, status TEXT NOT NULL, message TEXT NOT NULL,"
           " parameters TEXT NOT NULL, baseline TEXT, compensated TEXT);",
           t.path);
      nlohmann::json keys = nlohmann::json::array();
      for (const auto& q : def.parameters) keys.push_back(q.key);
      Statement ins(t.db, "INSERT INTO meta(key, value) VALUES (?1, ?2)", t.path);
      const std::pair<const char*, std::string> rows[] = {
          {"format", kFormat}, {"lash_version", version_string}, {"definition", definition},
          {"parameters", keys.dump()}, {"name", def.name}, {"samples", std::to_string(def.samples)}};
      for (const auto& [k, v] : rows) {
        ins.reset();
        ins.bind(1, std::string(k));
        ins.bind(2, v);
        ins.step();
      }
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
      std::filesystem::remove(tmp);
      throw OutputError("--db", "cannot create", p + ": " + ec.message());
    }
  }
  auto impl = std::make_unique<Impl>();
  impl->path = p;
  impl->db = open_raw(p, SQLITE_OPEN_READWRITE);
  impl->check_format();
  if (meta(impl->db, p, "definition") != definition)
    throw ConfigError("--db", "holds a different sweep (the sweep file, its base scenario or the preset changed); "
                      "use another --out/--db or remove it", p);
  exec(impl->db, "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;", p);
  return SweepDatabase(std::move(impl));
}

SweepDatabase SweepDatabase::open_existing(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw ConfigError("--db", "no sweep database", path.string());
  auto impl = std::make_unique<Impl>();
  impl->path = path.string();
  impl->db = open_raw(impl->path, SQLITE_OPEN_READONLY);
  impl->check_format();
  return SweepDatabase(std::move(impl));
}

std::vector<std::uint64_t> SweepDatabase::missing(std::uint64_t n) const {
  std::vector<std::uint64_t> out;
  Statement s(impl_->db, "SELECT idx FROM samples ORDER BY idx", impl_->path);
  std::uint64_t next = 0;
  while (s.step() == SQLITE_ROW) {
    const auto idx = static_cast<std::uint64_t>(sqlite3_column_int64(s.get(), 0));
    for (; next < idx && next < n; ++next) out.push_back(next);
    next = idx + 1;
  }
  for (; next < n; ++next) out.push_back(next);
  return out;
}

std::uint64_t SweepDatabase::count() const {
  Statement s(impl_->db, "SELECT count(*) FROM samples", impl_->path);
  s.step();
  return static_cast<std::uint64_t>(sqlite3_column_int64(s.get(), 0));
}

std::map<std::string, std::uint64_t> SweepDatabase::status_counts() const {
  std::map<std::string, std::uint64_t> out;
  Statement s(impl_->db, "SELECT status, count(*) FROM samples GROUP BY status", impl_->path);
  while (s.step() == SQLITE_ROW) out[s.text(0)] = static_cast<std::uint64_t>(sqlite3_column_int64(s.get(), 1));
  return out;
}

void SweepDatabase::insert(const std::vector<SampleResult>& batch) {
  if (batch.empty()) return;
  const std::vector<std::string> keys = parameter_keys();
  exec(impl_->db, "BEGIN IMMEDIATE", impl_->path);
  try {
    Statement s(impl_->db,
                "INSERT INTO samples(idx, status, message, parameters, baseline, compensated) VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
                impl_->path);
    for (const auto& r : batch) {
      nlohmann::json params = nlohmann::json::object();
      for (std::size_t d = 0; d < keys.size() && d < r.values.size(); ++d) params[keys[d]] = r.values[d];
      s.reset();
      s.bind(1, static_cast<std::int64_t>(r.index));
      s.bind(2, std::string(to_string(r.status)));
      s.bind(3, r.message);
      s.bind(4, params.dump());
      if (!r.baseline.is_null()) s.bind(5, r.baseline.dump());
      if (!r.compensated.is_null()) s.bind(6, r.compensated.dump());
      s.step();
    }
    exec(impl_->db, "COMMIT", impl_->path);
  } catch (...) {
    sqlite3_exec(impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

nlohmann::json SweepDatabase::definition() const {
  return nlohmann::json::parse(meta(impl_->db, impl_->path, "definition"));
}

std::vector<std::string> SweepDatabase::parameter_keys() const {
  return nlohmann::json::parse(meta(impl_->db, impl_->path, "parameters")).get<std::vector<std::string>>();
}

namespace {

/// Calls f(idx, status, message, parameters, baseline, compensated) for every row by index.
template <class F>
void each_row(sqlite3* db, const std::string& path, F&& f) {
  Statement s(db, "SELECT idx, status, message, parameters, baseline, compensated FROM samples ORDER BY idx", path);
  auto js = [&s](int c) {
    return sqlite3_column_type(s.get(), c) == SQLITE_NULL ? nlohmann::json(nullptr) : nlohmann::json::parse(s.text(c));
  };
  while (s.step() == SQLITE_ROW) f(sqlite3_column_int64(s.get(), 0), s.text(1), s.text(2), js(3), js(4), js(5));
}

/// o[key], or null when o is not an object or has no such key.
const nlohmann::json& field(const nlohmann::json& o, const std::string& key) {
  static const nlohmann::json null;
  if (!o.is_object()) return null;
  const auto it = o.find(key);
  return it == o.end() ? null : *it;
}

constexpr const char* kRuns[] = {"baseline", "compensated"};
constexpr const char* kRunFields[] = {"status", "t_end", "diverged_state", "envelope_growth"};

}  // namespace

void SweepDatabase::export_csv(std::ostream& out) const {
  const std::vector<std::string> keys = parameter_keys();
  // The metric names any row holds, in first-seen order (new metrics need no schema change).
  std::vector<std::string> metrics;
  std::set<std::string> seen;
  each_row(impl_->db, impl_->path, [&](auto, const auto&, const auto&, const auto&, const nlohmann::json& b, const nlohmann::json& c) {
    for (const auto* run : {&b, &c})
      if (field(*run, "metrics").is_object())
        for (const auto& [k, v] : run->at("metrics").items())
          if (seen.insert(k).second) metrics.push_back(k);
  });
  out << "idx,status,message";
  for (const auto& k : keys) out << ',' << k;
  for (const char* run : kRuns) {
    for (const char* f : kRunFields) out << ',' << run << '.' << f;
    for (const auto& m : metrics) out << ',' << run << '.' << m;
  }
  out << '\n';
  each_row(impl_->db, impl_->path,
           [&](std::int64_t idx, const std::string& status, const std::string& msg, const nlohmann::json& params,
               const nlohmann::json& b, const nlohmann::json& c) {
             out << idx << ',' << status << ',' << csv_field(msg);
             for (const auto& k : keys) out << ',' << csv_field(field(params, k));
             for (const auto* run : {&b, &c}) {
               for (const char* f : kRunFields) out << ',' << csv_field(field(*run, f));
               const nlohmann::json& m = field(*run, "metrics");
               for (const auto& name : metrics) out << ',' << csv_field(field(m, name));
             }
             out << '\n';
           });
}

void SweepDatabase::export_json(std::ostream& out) const {
  nlohmann::json j;
  j["definition"] = definition();
  nlohmann::json rows = nlohmann::json::array();
  each_row(impl_->db, impl_->path,
           [&](std::int64_t idx, const std::string& status, const std::string& msg, const nlohmann::json& params,
               const nlohmann::json& b, const nlohmann::json& c) {
             rows.push_back({{"idx", idx}, {"status", status}, {"message", msg}, {"parameters", params},
                             {"baseline", b}, {"compensated", c}});
           });
  j["samples"] = std::move(rows);
  out << j.dump(1) << '\n';
}

}  // namespace lash::sweep
