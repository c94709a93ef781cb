// `holostep plan`: footprint plans (holostep.plan/1) for one goal (--to), for the repositioning of
// captured takes (--like), or for a CSV of requests (--requests). Every mode builds a request JSON
// object and plans it through runtime::plan_json_for_request, the function the C plugin's
// holostep_plan_json() calls, so the bytes are the same for the same request.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/io/atomic_file.h"
#include "runtime/model/model_loader.h"
#include "runtime/planner/plan_json.h"
#include "runtime/planner/plan_service.h"
#include "samples/cli/commands.h"
#include "samples/cli/like_request.h"
#include "samples/cli/obstacles_file.h"

namespace holostep::cli {
namespace {

using nlohmann::json;

struct PlanArgs {
  std::string to;
  std::string to_world;
  std::string from;
  std::vector<std::string> like;
  std::vector<std::string> request;
  std::vector<std::string> check_plan;
  std::string requests;
  std::string out;
  std::string model;
  bool no_model = false;
  double body_height_m = 1.75;
  std::string foot = "auto";
  std::string steps = "auto";
  std::string strategy = "auto";
  std::string placement = "auto";
  std::string subject;
  std::uint64_t seed = 0;
  double variability = 0.0;
  std::string obstacles;  // holostep.obstacles/1 file, added to every request
  nlohmann::json obstacle_items;
};

// A whole-string decimal number, or false.
bool parse_number(const std::string& text, double& v) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size();
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(text);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  if (!text.empty() && text.back() == sep) parts.emplace_back();
  return parts;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// "A,B,C,..." -> n numbers into a JSON array.
bool numbers(const std::string& text, std::size_t n, json& out, std::string& error,
             const char* what) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != n) {
    error = std::string(what) + ": expected " + std::to_string(n) + " comma-separated numbers";
    return false;
  }
  out = json::array();
  for (const std::string& p : parts) {
    double v = 0.0;
    if (!parse_number(trim(p), v)) {
      error = std::string(what) + ": '" + p + "' is not a number";
      return false;
    }
    out.push_back(v);
  }
  return true;
}

// A step count option: "auto" or an integer as JSON.
json steps_value(const std::string& s) {
  double v = 0.0;
  // Only a whole number in range becomes a count (a cast of inf or 1e300 would be undefined).
  if (s != "auto" && parse_number(s, v) && v >= -1e6 && v <= 1e6 && v == std::floor(v)) {
    return static_cast<long long>(v);
  }
  return s;  // the request parser names it if it is neither
}

// The options every mode shares, as request keys.
void add_options(const PlanArgs& a, json& req) {
  req["foot"] = a.foot;
  req["steps"] = steps_value(a.steps);
  req["strategy"] = a.strategy;
  req["placement"] = a.placement;
  req["seed"] = a.seed;
  req["variability"] = a.variability;
  if (!a.subject.empty()) req["subject"] = a.subject;
  if (!a.obstacles.empty()) req["obstacles"] = a.obstacle_items;
}

// The request that replans a captured take (like_request.h), with the options.
bool request_like(const std::string& path, const PlanArgs& a, json& req, std::string& error) {
  if (!like_request(path, req, error)) return false;
  add_options(a, req);
  return true;
}

// Columns of --requests (docs/formats.md).
const char* const kNumberColumns[] = {"dx_m",
                                      "dy_m",
                                      "gamma_deg",
                                      "body_height_m",
                                      "seed",
                                      "variability",
                                      "from_pelvis_x_m",
                                      "from_pelvis_y_m",
                                      "from_pelvis_heading_deg",
                                      "from_left_x_m",
                                      "from_left_y_m",
                                      "from_left_heading_deg",
                                      "from_right_x_m",
                                      "from_right_y_m",
                                      "from_right_heading_deg"};
const char* const kTextColumns[] = {"id", "foot", "steps", "strategy", "placement", "subject"};

bool known_column(const std::string& c) {
  for (const char* k : kNumberColumns) {
    if (c == k) return true;
  }
  for (const char* k : kTextColumns) {
    if (c == k) return true;
  }
  return false;
}

// One CSV row as a request; empty cells take the defaults.
bool request_of_row(const std::vector<std::string>& header, const std::vector<std::string>& cells,
                    json& req, std::string& error) {
  if (cells.size() != header.size()) {
    error =
        std::to_string(cells.size()) + " cells for " + std::to_string(header.size()) + " columns";
    return false;
  }
  req = json::object();
  json to = json::array({0.0, 0.0, 0.0});
  json from = {{"pelvis", {0.0, 0.0, 0.0}}, {"left", {0.0, 0.0, 0.0}}, {"right", {0.0, 0.0, 0.0}}};
  int from_cells = 0;
  bool has_to[3] = {false, false, false};
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& c = header[i];
    const std::string v = trim(cells[i]);
    if (v.empty() || c == "id") continue;
    bool is_number = false;
    for (const char* k : kNumberColumns) is_number = is_number || c == k;
    if (!is_number) {
      req[c] = c == "steps" ? steps_value(v) : json(v);
      continue;
    }
    double x = 0.0;
    if (!parse_number(v, x)) {
      error = c;
      error += ": '" + v + "' is not a number";
      return false;
    }
    if (c == "dx_m" || c == "dy_m" || c == "gamma_deg") {
      const int k = c == "dx_m" ? 0 : c == "dy_m" ? 1 : 2;
      to[k] = x;
      has_to[k] = true;
    } else if (c == "seed") {
      if (!(x >= 0.0 && x < 1.8446744073709552e19) ||
          x != static_cast<double>(static_cast<std::uint64_t>(x))) {
        error = "seed: '" + v + "' is not a non-negative integer";
        return false;
      }
      req["seed"] = static_cast<std::uint64_t>(x);
    } else if (c.rfind("from_", 0) == 0) {
      const std::string part = c.substr(5, c.find('_', 5) - 5);  // pelvis, left, right
      const int k = c.find("_x_m") != std::string::npos   ? 0
                    : c.find("_y_m") != std::string::npos ? 1
                                                          : 2;
      from[part][k] = x;
      ++from_cells;
    } else {
      req[c] = x;
    }
  }
  if (!has_to[0] || !has_to[1] || !has_to[2]) {
    error = "dx_m, dy_m and gamma_deg are required";
    return false;
  }
  if (from_cells != 0 && from_cells != 9) {
    error = "give all nine from_* cells or none";
    return false;
  }
  req["to"] = to;
  if (from_cells == 9) req["from"] = from;
  return true;
}

// A request's text. A cell or option that is not UTF-8 becomes U+FFFD (dump() would throw), so
// the request parser names that field instead of the command failing.
std::string request_text(const json& req) {
  return req.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string error_line(const std::string& source, const std::string& error) {
  json e = {{"schema", "holostep.plan-error/1"}, {"source", source}, {"error", error}};
  // A parse error may quote the bad bytes of the input: invalid UTF-8 becomes U+FFFD.
  return e.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

int write_output(const PlanArgs& a, const std::string& text) {
  if (a.out.empty()) {
    std::cout << text;
    return 0;
  }
  const auto written = io::write_atomically(a.out, text);
  if (!written) {
    std::cerr << "holostep plan: " << written.error().message() << "\n";
    return 1;
  }
  return 0;
}

bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return static_cast<bool>(in) || in.eof();
}

// --check-plan: every plan (one JSON per line, or one JSON document) read back with the parser
// the motion stage uses; each error names the file, the line and the field.
int check_plans(const std::vector<std::string>& files) {
  int bad = 0;
  int plans = 0;
  for (const std::string& path : files) {
    std::string text;
    if (!read_file(path, text)) {
      std::cerr << "holostep plan: " << path << ": cannot open\n";
      ++bad;
      continue;
    }
    // JSON lines when the first line is a whole object ({...}), else one document.
    std::vector<std::string> docs = split(text, '\n');
    const std::string first = docs.empty() ? std::string() : trim(docs.front());
    if (first.size() < 2 || first.front() != '{' || first.back() != '}') docs = {text};
    int line = 0;
    for (const std::string& d : docs) {
      ++line;
      if (trim(d).empty()) continue;
      runtime::Plan plan;
      const runtime::PlanParseResult r = runtime::parse_plan_json(d, plan);
      ++plans;
      if (!r.ok) {
        ++bad;
        std::cerr << "holostep plan: " << path << ":" << line << ": " << r.error << "\n";
      }
    }
  }
  std::cout << plans << " plans read, " << bad << " refused\n";
  return bad > 0 ? 1 : 0;
}

// A request file's text with --obstacles added (the file must not carry its own).
bool with_obstacles(const PlanArgs& a, const std::string& text, std::string& out,
                    std::string& error) {
  if (a.obstacles.empty()) {
    out = text;
    return true;
  }
  json req;
  try {
    req = json::parse(text);
  } catch (const std::exception& e) {
    error = std::string("request: not JSON: ") + e.what();
    return false;
  }
  if (!add_obstacles(req, a.obstacle_items, error)) return false;
  out = request_text(req);
  return true;
}

int run_plan(PlanArgs& a) {
  if (!a.check_plan.empty()) return check_plans(a.check_plan);
  if (!a.obstacles.empty()) {
    std::string error;
    if (!read_obstacles_file(a.obstacles, a.obstacle_items, error)) {
      std::cerr << "holostep plan: " << error << "\n";
      return 2;
    }
  }
  const int modes = (!a.to.empty() || !a.to_world.empty() ? 1 : 0) + (a.like.empty() ? 0 : 1) +
                    (a.requests.empty() ? 0 : 1) + (a.request.empty() ? 0 : 1);
  if (modes != 1) {
    std::cerr << "holostep plan: give one of --to/--to-world, --request FILE.json, --like "
                 "TAKE.json... or --requests FILE.csv\n";
    return 2;
  }
  if (!a.model.empty() && a.no_model) {
    std::cerr << "holostep plan: give --model or --no-model, not both\n";
    return 2;
  }
  runtime::ModelPtr loaded;
  if (!a.no_model) {
    auto m = a.model.empty() ? runtime::load_default_model() : runtime::load_model_file(a.model);
    if (!m.ok()) {
      std::cerr << "holostep plan: " << m.error().message() << "\n";
      return 1;
    }
    loaded = m.value();
  }
  const runtime::SteppingModel* model = loaded.get();
  const runtime::PlannerSettings settings;

  if (a.request.size() == 1) {
    // The request as the C plugin's holostep_plan_json() takes it, byte for byte.
    std::string text;
    if (!read_file(a.request[0], text)) {
      std::cerr << "holostep plan: " << a.request[0] << ": cannot open\n";
      return 1;
    }
    std::string error;
    if (!with_obstacles(a, text, text, error)) {
      std::cerr << "holostep plan: " << a.request[0] << ": " << error << "\n";
      return 1;
    }
    const runtime::JsonPlanOutcome r = runtime::plan_json_for_request(text, model, settings);
    if (!r.ok) {
      std::cerr << "holostep plan: " << a.request[0] << ": " << r.error << "\n";
      return 1;
    }
    return write_output(a, r.json);
  }

  if (!a.to.empty() || !a.to_world.empty()) {
    json req = json::object();
    std::string error;
    if (!a.to.empty() && !a.to_world.empty()) {
      std::cerr << "holostep plan: give --to or --to-world, not both\n";
      return 2;
    }
    if (!numbers(a.to.empty() ? a.to_world : a.to, 3, req[a.to.empty() ? "to_world" : "to"], error,
                 a.to.empty() ? "--to-world" : "--to")) {
      std::cerr << "holostep plan: " << error << "\n";
      return 2;
    }
    if (!a.from.empty()) {
      json v;
      if (!numbers(a.from, 9, v, error, "--from")) {
        std::cerr << "holostep plan: " << error << "\n";
        return 2;
      }
      req["from"] = {{"pelvis", {v[0], v[1], v[2]}},
                     {"left", {v[3], v[4], v[5]}},
                     {"right", {v[6], v[7], v[8]}}};
    }
    req["body_height_m"] = a.body_height_m;
    add_options(a, req);
    const runtime::JsonPlanOutcome r =
        runtime::plan_json_for_request(request_text(req), model, settings);
    if (!r.ok) {
      std::cerr << "holostep plan: " << r.error << "\n";
      return 1;
    }
    return write_output(a, r.json);
  }

  std::string lines;
  int failed = 0;
  int total = 0;
  const auto plan_one = [&](const std::string& source, const json& req) {
    const runtime::JsonPlanOutcome r =
        runtime::plan_json_for_request(request_text(req), model, settings);
    if (r.ok) {
      lines += r.json;
    } else {
      ++failed;
      std::cerr << "holostep plan: " << source << ": " << r.error << "\n";
      lines += error_line(source, r.error);
    }
  };

  if (a.request.size() > 1) {
    for (const std::string& path : a.request) {
      ++total;
      std::string text;
      if (!read_file(path, text)) {
        ++failed;
        std::cerr << "holostep plan: " << path << ": cannot open\n";
        lines += error_line(path, "cannot open");
        continue;
      }
      std::string error;
      if (!with_obstacles(a, text, text, error)) {
        ++failed;
        std::cerr << "holostep plan: " << path << ": " << error << "\n";
        lines += error_line(path, error);
        continue;
      }
      const runtime::JsonPlanOutcome r = runtime::plan_json_for_request(text, model, settings);
      if (r.ok) {
        lines += r.json;
      } else {
        ++failed;
        std::cerr << "holostep plan: " << path << ": " << r.error << "\n";
        lines += error_line(path, r.error);
      }
    }
  } else if (!a.like.empty()) {
    for (const std::string& path : a.like) {
      ++total;
      json req;
      std::string error;
      if (!request_like(path, a, req, error)) {
        ++failed;
        std::cerr << "holostep plan: " << path << ": " << error << "\n";
        lines += error_line(path, error);
        continue;
      }
      plan_one(path, req);
    }
  } else {
    if (a.out.empty()) {
      std::cerr << "holostep plan: --requests needs --out PLANS.jsonl\n";
      return 2;
    }
    std::ifstream in(a.requests, std::ios::binary);
    if (!in) {
      std::cerr << "holostep plan: " << a.requests << ": cannot open\n";
      return 1;
    }
    std::string line;
    std::vector<std::string> header;
    int row = 0;
    while (std::getline(in, line)) {
      ++row;
      const std::string t = trim(line);
      if (t.empty() || t[0] == '#') continue;
      std::vector<std::string> cells = split(t, ',');
      if (header.empty()) {
        for (std::string& c : cells) c = trim(c);
        for (const std::string& c : cells) {
          if (!known_column(c)) {
            std::cerr << "holostep plan: " << a.requests << ": line " << row << ": unknown column '"
                      << c << "' (docs/formats.md lists them)\n";
            return 1;
          }
        }
        header = cells;
        continue;
      }
      ++total;
      const std::string source = a.requests + ":" + std::to_string(row);
      json req;
      std::string error;
      if (!request_of_row(header, cells, req, error)) {
        ++failed;
        std::cerr << "holostep plan: " << source << ": " << error << "\n";
        lines += error_line(source, error);
        continue;
      }
      if (!a.obstacles.empty()) req["obstacles"] = a.obstacle_items;
      plan_one(source, req);
    }
    if (header.empty()) {
      std::cerr << "holostep plan: " << a.requests << ": no header line\n";
      return 1;
    }
  }
  if (write_output(a, lines) != 0) return 1;
  if (failed > 0) {
    std::cerr << "holostep plan: " << failed << " of " << total << " requests failed\n";
    return 1;
  }
  return 0;
}

}  // namespace

void register_plan(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan footprints (holostep.plan/1 JSON) for a repositioning: one goal, takes, or a CSV");
  cmd->add_option("--to", a->to,
                  "Goal pelvis DX,DY,GAMMA_DEG in the start pelvis frame (m, m, deg; x right, y "
                  "forward, gamma counter-clockwise)");
  cmd->add_option("--to-world", a->to_world, "Goal pelvis X,Y,HEADING_DEG in the world frame");
  cmd->add_option("--from", a->from,
                  "Start PX,PY,PH,LX,LY,LH,RX,RY,RH: pelvis, left and right foot (m, m, deg); "
                  "default: pelvis at the origin facing +y, feet side by side");
  cmd->add_option("--like", a->like,
                  "Replan captured takes (holostep.take/1): start = first stances and initial "
                  "pelvis, goal = final pelvis; one JSON line per take");
  cmd->add_option("--request", a->request,
                  "Plan request JSON files (docs/formats.md), as the C plugin takes them; one "
                  "JSON line per file when several");
  cmd->add_option("--requests", a->requests, "CSV of requests, one per row (docs/formats.md)");
  cmd->add_option("--check-plan", a->check_plan,
                  "Read plans (holostep.plan/1, JSON or JSON lines) back and report any error");
  cmd->add_option("--out", a->out, "Write here (atomically) instead of standard output");
  cmd->add_option("--model", a->model, "Stepping model (holostep.model/1); default: built in");
  cmd->add_flag("--no-model", a->no_model, "Rule-only planning (no model)");
  cmd->add_option("--body-height", a->body_height_m, "Body height in metres (default 1.75)");
  cmd->add_option("--foot", a->foot, "Starting foot: auto (default), left, right");
  cmd->add_option("--steps", a->steps, "Step count (foot moves): auto (default) or 0..16");
  cmd->add_option("--strategy", a->strategy, "auto (default), line_of_sight, shortest_path");
  cmd->add_option("--placement", a->placement,
                  "auto (default: exemplars where near, else rules), rule");
  cmd->add_option("--subject", a->subject, "Subject id of the model (default: the population)");
  cmd->add_option("--seed", a->seed, "Seed of the variability draws (default 0)");
  cmd->add_option("--variability", a->variability,
                  "0 (default): most likely choices; 1: drawn from the model's distributions");
  cmd->add_option("--obstacles", a->obstacles,
                  "Obstacles on the ground (holostep.obstacles/1, docs/formats.md) for every "
                  "request, in the request's frame: the plan keeps clear of them");
  cmd->callback([a, &exit_code] { exit_code = run_plan(*a); });
}

}  // namespace holostep::cli
