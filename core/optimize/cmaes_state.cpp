// Cmaes::save / Cmaes::restore: the complete optimizer state as JSON. Every double is
// written as a C99 hex float string ("0x1.999999999999ap-4", "inf", "-inf", "nan") so
// the round trip is exact, and so are the RNG words (hex strings, safe for readers
// whose JSON numbers are doubles). Derived constants (weights, learning rates) are not
// stored: they are recomputed from N and lambda by the same code, hence identical.
#include <nlohmann/json.hpp>

#include <charconv>
#include <climits>
#include <cmath>

#include "optimize/cmaes.h"

namespace pronk::optimize {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "pronk-cmaes-state";
constexpr int kVersion = 1;

std::string hex_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const bool negative = std::signbit(v);
  const auto r = std::to_chars(buf, buf + sizeof buf, std::fabs(v), std::chars_format::hex);
  return std::string(negative ? "-0x" : "0x") + std::string(buf, r.ptr);
}

std::string hex_u64(std::uint64_t v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, 16);
  return "0x" + std::string(buf, r.ptr);
}

json vec_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(hex_double(v[i]));
  return a;
}

template <class Range>
json list_json(const Range& r) {
  json a = json::array();
  for (double d : r) a.push_back(hex_double(d));
  return a;
}

json mat_json(const Eigen::MatrixXd& m) {
  json a = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) a.push_back(vec_json(m.row(r).transpose()));
  return a;
}

// Reading: every accessor names the JSON path of what is wrong.
[[noreturn]] void bad(const std::string& path, const std::string& expected) {
  throw CmaesError("cmaes state: " + path + " " + expected);
}

const json& field(const json& obj, const std::string& path, const char* key) {
  if (!obj.is_object()) bad(path, "must be an object");
  const auto it = obj.find(key);
  if (it == obj.end()) bad(path.empty() ? std::string(key) : path + "." + key, "is missing");
  return *it;
}

double read_double(const json& j, const std::string& path) {
  if (!j.is_string()) bad(path, "must be a hex float string such as \"0x1.8p+1\"");
  const std::string s = j.get<std::string>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  const bool negative = !s.empty() && s[0] == '-';
  const std::size_t start = negative ? 3 : 2;
  if (s.size() <= start || s.compare(start - 2, 2, "0x") != 0)
    bad(path, "must be a hex float string such as \"0x1.8p+1\", got \"" + s + "\"");
  double v = 0.0;
  const auto r = std::from_chars(s.data() + start, s.data() + s.size(), v, std::chars_format::hex);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    bad(path, "must be a hex float string such as \"0x1.8p+1\", got \"" + s + "\"");
  return negative ? -v : v;
}

std::uint64_t read_u64(const json& j, const std::string& path) {
  const std::string s = j.is_string() ? j.get<std::string>() : std::string();
  std::uint64_t v = 0;
  if (s.size() < 3 || s.compare(0, 2, "0x") != 0) bad(path, "must be a hex string such as \"0x2a\"");
  const auto r = std::from_chars(s.data() + 2, s.data() + s.size(), v, 16);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) bad(path, "must be a hex string such as \"0x2a\"");
  return v;
}

std::int64_t read_int(const json& j, const std::string& path, std::int64_t lo, std::int64_t hi) {
  if (!j.is_number_integer()) bad(path, "must be an integer");
  const auto v = j.get<std::int64_t>();
  if (v < lo || v > hi) bad(path, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

bool read_bool(const json& j, const std::string& path) {
  if (!j.is_boolean()) bad(path, "must be true or false");
  return j.get<bool>();
}

std::vector<double> read_list(const json& j, const std::string& path) {
  if (!j.is_array()) bad(path, "must be an array of hex float strings");
  std::vector<double> v;
  for (std::size_t i = 0; i < j.size(); ++i) v.push_back(read_double(j[i], path + "[" + std::to_string(i) + "]"));
  return v;
}

// size < 0: any size.
Eigen::VectorXd read_vec(const json& j, const std::string& path, Eigen::Index size) {
  const std::vector<double> v = read_list(j, path);
  if (size >= 0 && static_cast<Eigen::Index>(v.size()) != size)
    bad(path, "must have " + std::to_string(size) + " entries, has " + std::to_string(v.size()));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::MatrixXd read_mat(const json& j, const std::string& path, Eigen::Index n) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != n) bad(path, "must be an array of " + std::to_string(n) + " rows");
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index r = 0; r < n; ++r) m.row(r) = read_vec(j[r], path + "[" + std::to_string(r) + "]", n).transpose();
  return m;
}

StopReason read_stop(const json& j, const std::string& path) {
  for (StopReason r : {StopReason::none, StopReason::target, StopReason::budget, StopReason::tol_fun,
                       StopReason::tol_x, StopReason::stagnation, StopReason::condition, StopReason::numerical})
    if (j.is_string() && j.get<std::string>() == to_string(r)) return r;
  bad(path, "must be one of none, target, budget, tol_fun, tol_x, stagnation, condition, numerical");
}

}  // namespace

nlohmann::json Cmaes::save() const {
  json problem = {{"x0", vec_json(problem_.x0)},
                  {"lower", vec_json(problem_.lower)},
                  {"upper", vec_json(problem_.upper)},
                  {"free", problem_.free},
                  {"sigma0", hex_double(problem_.sigma0)}};
  json options = {{"population", options_.population},
                  {"seed", hex_u64(options_.seed)},
                  {"max_evaluations", options_.max_evaluations},
                  {"target_cost", hex_double(options_.target_cost)},
                  {"tol_fun", hex_double(options_.tol_fun)},
                  {"tol_x", hex_double(options_.tol_x)},
                  {"stop_on_stagnation", options_.stop_on_stagnation},
                  {"max_condition", hex_double(options_.max_condition)},
                  {"max_restarts", options_.max_restarts},
                  {"max_resamples", options_.max_resamples},
                  {"penalty_weight", hex_double(options_.penalty_weight)}};
  const random::Random::State& r = rng_.state();
  json words = json::array();
  for (auto w : r.words) words.push_back(hex_u64(w));
  json samples = json::array();
  for (const auto& y : samples_) samples.push_back(vec_json(y));
  json state = {{"lambda", lambda_},
                {"mean", vec_json(m_)},
                {"sigma", hex_double(sigma_)},
                {"C", mat_json(C_)},
                {"B", mat_json(B_)},
                {"D", vec_json(D_)},
                {"pc", vec_json(pc_)},
                {"ps", vec_json(ps_)},
                {"run_generation", run_generation_},
                {"run_evaluations", run_evaluations_},
                {"eigen_evaluations", eigen_evaluations_},
                {"best_history", list_json(best_history_)},
                {"median_history", list_json(median_history_)},
                {"rng", {{"words", words}, {"has_spare", r.has_spare}, {"spare", hex_double(r.spare)}}},
                {"evaluations", evaluations_},
                {"generation", generation_},
                {"restarts", restarts_},
                {"best_x", vec_json(best_x_)},
                {"best_cost", hex_double(best_cost_)},
                {"stop", to_string(stop_)},
                {"asked", asked_},
                {"samples", samples},
                {"last_penalties", list_json(last_penalties_)}};
  return {{"format", kFormat}, {"version", kVersion}, {"problem", problem}, {"options", options}, {"state", state}};
}

Cmaes Cmaes::restore(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
    throw CmaesError(std::string("cmaes state: format must be \"") + kFormat + "\"");
  if (read_int(field(j, "", "version"), "version", 0, INT32_MAX) != kVersion)
    throw CmaesError("cmaes state: version must be " + std::to_string(kVersion));

  const json& jp = field(j, "", "problem");
  CmaesProblem p;
  p.x0 = read_vec(field(jp, "problem", "x0"), "problem.x0", -1);
  p.lower = read_vec(field(jp, "problem", "lower"), "problem.lower", -1);
  p.upper = read_vec(field(jp, "problem", "upper"), "problem.upper", -1);
  const json& jfree = field(jp, "problem", "free");
  if (!jfree.is_array()) bad("problem.free", "must be an array of booleans");
  for (std::size_t i = 0; i < jfree.size(); ++i) p.free.push_back(read_bool(jfree[i], "problem.free[" + std::to_string(i) + "]"));
  p.sigma0 = read_double(field(jp, "problem", "sigma0"), "problem.sigma0");

  const json& jo = field(j, "", "options");
  CmaesOptions o;
  o.population = static_cast<int>(read_int(field(jo, "options", "population"), "options.population", 0, INT32_MAX));
  o.seed = read_u64(field(jo, "options", "seed"), "options.seed");
  o.max_evaluations = read_int(field(jo, "options", "max_evaluations"), "options.max_evaluations", 0, INT64_MAX);
  o.target_cost = read_double(field(jo, "options", "target_cost"), "options.target_cost");
  o.tol_fun = read_double(field(jo, "options", "tol_fun"), "options.tol_fun");
  o.tol_x = read_double(field(jo, "options", "tol_x"), "options.tol_x");
  o.stop_on_stagnation = read_bool(field(jo, "options", "stop_on_stagnation"), "options.stop_on_stagnation");
  o.max_condition = read_double(field(jo, "options", "max_condition"), "options.max_condition");
  o.max_restarts = static_cast<int>(read_int(field(jo, "options", "max_restarts"), "options.max_restarts", 0, 30));
  o.max_resamples = static_cast<int>(read_int(field(jo, "options", "max_resamples"), "options.max_resamples", 0, INT32_MAX));
  o.penalty_weight = read_double(field(jo, "options", "penalty_weight"), "options.penalty_weight");

  Cmaes es(std::move(p), o);  // validates problem and options, sets up the coordinates
  const json& js = field(j, "", "state");
  const auto get = [&](const char* key) -> const json& { return field(js, "state", key); };
  const auto path = [](const char* key) { return std::string("state.") + key; };
  const Eigen::Index n = es.n_;
  const Eigen::Index nx = es.problem_.x0.size();

  es.restarts_ = static_cast<int>(read_int(get("restarts"), path("restarts"), 0, o.max_restarts));
  // lambda is the first run's doubled once per restart; anything else is not this run.
  std::int64_t lambda = es.lambda_;
  for (int r = 0; r < es.restarts_; ++r) lambda *= 2;
  if (lambda > INT32_MAX || read_int(get("lambda"), path("lambda"), 2, INT32_MAX) != lambda)
    bad(path("lambda"), "must be " + std::to_string(lambda) + " (the first population doubled per restart)");
  es.lambda_ = static_cast<int>(lambda);
  es.set_strategy();

  es.m_ = read_vec(get("mean"), path("mean"), n);
  es.sigma_ = read_double(get("sigma"), path("sigma"));
  es.C_ = read_mat(get("C"), path("C"), n);
  es.B_ = read_mat(get("B"), path("B"), n);
  es.D_ = read_vec(get("D"), path("D"), n);
  es.pc_ = read_vec(get("pc"), path("pc"), n);
  es.ps_ = read_vec(get("ps"), path("ps"), n);
  es.run_generation_ = static_cast<int>(read_int(get("run_generation"), path("run_generation"), 0, INT32_MAX));
  es.run_evaluations_ = read_int(get("run_evaluations"), path("run_evaluations"), 0, INT64_MAX);
  es.eigen_evaluations_ = read_int(get("eigen_evaluations"), path("eigen_evaluations"), 0, es.run_evaluations_);
  const std::vector<double> best_h = read_list(get("best_history"), path("best_history"));
  const std::vector<double> median_h = read_list(get("median_history"), path("median_history"));
  if (best_h.size() != median_h.size() || best_h.size() > static_cast<std::size_t>(es.run_generation_))
    bad(path("median_history"), "must have as many entries as state.best_history, at most state.run_generation");
  es.best_history_.assign(best_h.begin(), best_h.end());
  es.median_history_.assign(median_h.begin(), median_h.end());

  const json& jr = get("rng");
  random::Random::State rs;
  const json& jw = field(jr, path("rng"), "words");
  if (!jw.is_array() || jw.size() != 4) bad(path("rng.words"), "must be an array of 4 hex strings");
  for (std::size_t i = 0; i < 4; ++i) rs.words[i] = read_u64(jw[i], path("rng.words[") + std::to_string(i) + "]");
  if (rs.words == std::array<std::uint64_t, 4>{}) bad(path("rng.words"), "must not be all zero");
  rs.has_spare = read_bool(field(jr, path("rng"), "has_spare"), path("rng.has_spare"));
  rs.spare = read_double(field(jr, path("rng"), "spare"), path("rng.spare"));
  es.rng_.set_state(rs);

  es.evaluations_ = read_int(get("evaluations"), path("evaluations"), es.run_evaluations_, INT64_MAX);
  es.generation_ = static_cast<int>(read_int(get("generation"), path("generation"), es.run_generation_, INT32_MAX));
  es.best_x_ = read_vec(get("best_x"), path("best_x"), nx);
  es.best_cost_ = read_double(get("best_cost"), path("best_cost"));
  es.stop_ = read_stop(get("stop"), path("stop"));
  es.asked_ = read_bool(get("asked"), path("asked"));
  const json& jsamples = get("samples");
  if (!jsamples.is_array()) bad(path("samples"), "must be an array");
  if (es.asked_ && jsamples.size() != static_cast<std::size_t>(es.lambda_))
    bad(path("samples"), "must hold the " + std::to_string(es.lambda_) + " samples handed out by ask()");
  es.samples_.clear();
  es.candidates_.clear();
  if (es.asked_) {
    for (std::size_t k = 0; k < jsamples.size(); ++k) {
      es.samples_.push_back(read_vec(jsamples[k], path("samples[") + std::to_string(k) + "]", n));
      es.candidates_.push_back(es.to_problem(es.clip(es.samples_.back())));
    }
  }
  es.last_penalties_ = read_list(get("last_penalties"), path("last_penalties"));
  if (es.last_penalties_.size() > static_cast<std::size_t>(es.lambda_))
    bad(path("last_penalties"), "must have at most one entry per candidate");
  if (!(es.sigma_ > 0.0) || !std::isfinite(es.sigma_)) bad(path("sigma"), "must be finite and > 0");
  if (!(es.D_.minCoeff() > 0.0) || !es.D_.allFinite()) bad(path("D"), "must be finite and > 0");
  return es;
}

}  // namespace pronk::optimize
