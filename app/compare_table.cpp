// The table of a sweep: one row per run directory under DIR/runs/, read from the summary.json
// that every run leaves (DESIGN §5) and the request.json that compare wrote beside it. The
// columns are what a comparison needs (what ran, its status, its size and cost) and, for each
// quantity of interest, its statistics and their relative error against the reference; the
// chart scripts read table.csv, people read table.md.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "app/compare.hpp"

namespace fsilab::app::compare {

namespace fs = std::filesystem;
using nlohmann::json;

std::string settings_hash(json settings) {
  if (settings.is_object()) {
    settings.erase("description");  // prose: editing it changes no result
    if (settings.contains("output") && settings["output"].is_object())
      settings["output"].erase("directory");  // where a run writes is not what it computes
  }
  // Not std::hash: its values may differ between standard libraries, and the names must last.
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : settings.dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

namespace {

// The statistics a quantity may carry (DESIGN §5): a steady value or a periodic signal's.
const std::vector<std::string> statistics = {"value", "mean", "amplitude", "frequency"};

// A file that is missing or unreadable reads as null: RunRecord replaces summary.json by a
// rename, so a run that was killed leaves its provisional summary or none, never half a file.
json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return nullptr;
  }
}

// j[k0][k1]..., or null where any step is missing.
json lookup(const json& j, std::initializer_list<const char*> path) {
  const json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
  }
  return *node;
}

std::optional<double> as_number(const json& j) {
  if (j.is_number()) return j.get<double>();
  return std::nullopt;
}

// The relative error of one statistic against the reference, however the solver wrote it:
// per statistic ("error": {"mean": ...}, periodic quantities), as "error": {"relative"} for a
// steady value, or as a norm error's own "relative" (the l2/h1 errors of the verification
// problems, whose value is itself the error); otherwise from the reference, where there is one.
std::optional<double> relative_error(const json& q, const std::string& statistic) {
  const json error = lookup(q, {"error"});
  if (auto e = as_number(lookup(error, {statistic.c_str()}))) return e;
  if (statistic == "value") {
    if (auto e = as_number(lookup(error, {"relative"}))) return e;
    if (auto e = as_number(error)) return e;
  }
  const json reference = lookup(q, {"reference"});
  std::optional<double> r = as_number(lookup(reference, {statistic.c_str()}));
  if (!r && statistic == "value") r = as_number(reference);
  const std::optional<double> v = as_number(lookup(q, {statistic.c_str()}));
  if (r && v && *r != 0.0) return (*v - *r) / std::abs(*r);
  if (statistic == "value") return as_number(lookup(q, {"relative"}));
  return std::nullopt;
}

struct RunFiles {
  std::string name;  ///< the run's directory name: its settings hash
  json summary, request;
};

std::vector<RunFiles> read_runs(const fs::path& runs_dir) {
  std::vector<RunFiles> runs;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(runs_dir, ec)) {
    if (!entry.is_directory()) continue;
    RunFiles run{entry.path().filename().string(), read_json(entry.path() / "summary.json"),
                 read_json(entry.path() / request_file)};
    if (!run.summary.is_null() || !run.request.is_null()) runs.push_back(std::move(run));
  }
  return runs;
}

// A setting as a table shows it: strings bare, everything else as JSON.
std::string setting_text(const json& value) { return value.is_string() ? value.get<std::string>() : value.dump(); }

// The --set keys of every run, less the grid's own axes: a run's values for them tell its
// curve apart from the others' ("fem.degree=2"), also for a run that left one at its default.
std::set<std::string> variant_keys(const std::vector<RunFiles>& runs) {
  static const std::set<std::string> axes = {"strategy", "geometry.level", "time.dt"};
  std::set<std::string> keys;
  for (const RunFiles& run : runs)
    for (const json& key : lookup(run.request, {"sets"}))
      if (key.is_string() && axes.count(key.get<std::string>()) == 0) keys.insert(key.get<std::string>());
  return keys;
}

using Row = std::map<std::string, json>;

// rho_s / rho_f: the added-mass parameter of every FSI case, the axis of the stability map.
json density_ratio(const json& settings) {
  const json rho_s = lookup(settings, {"solid", "rho"}), rho_f = lookup(settings, {"fluid", "rho"});
  if (rho_s.is_number() && rho_f.is_number() && rho_f.get<double>() > 0.0)
    return rho_s.get<double>() / rho_f.get<double>();
  return lookup(settings, {"model", "density_ratio"});  // the added-mass model names it itself
}

Row make_row(const RunFiles& run, const std::set<std::string>& keys) {
  const json& s = run.summary;
  json settings = lookup(s, {"settings"});
  if (!settings.is_object()) settings = lookup(run.request, {"settings"});

  Row row;
  row["run"] = run.name;
  row["case"] = settings.is_object() ? settings["name"] : lookup(run.request, {"case"});
  row["strategy"] = lookup(settings, {"strategy"});
  row["level"] = lookup(settings, {"geometry", "level"});
  // A steady solve (time.steady) takes no time step: the case's dt is not its.
  row["dt"] = lookup(settings, {"time", "steady"}) == json(true) ? json() : lookup(settings, {"time", "dt"});
  std::string variant;
  for (const std::string& key : keys) {
    std::string pointer = "/" + key;
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    const json::json_pointer at(pointer);
    if (settings.is_object() && settings.contains(at))
      variant += (variant.empty() ? "" : " ") + key + "=" + setting_text(settings[at]);
  }
  row["variant"] = variant;
  row["density_ratio"] = density_ratio(settings);
  row["status"] = s.is_object() ? lookup(s, {"status"}) : json("failed");
  row["reason"] = s.is_object() ? lookup(s, {"reason"}) : json("no summary.json (see run.log)");
  row["cells"] = lookup(s, {"mesh", "cells"});
  const json dofs = lookup(s, {"mesh", "dofs"});
  if (dofs.is_object()) {
    long long total = 0;
    for (const json& n : dofs) total += n.is_number() ? n.get<long long>() : 0;
    row["dofs"] = total;
  }
  row["steps"] = lookup(s, {"cost", "steps"});
  row["coupling_per_step"] = lookup(s, {"iterations", "coupling", "mean"});
  row["nonlinear_per_step"] = lookup(s, {"iterations", "nonlinear", "mean"});
  row["linear_per_step"] = lookup(s, {"iterations", "linear", "mean"});
  row["wall_seconds"] = lookup(s, {"cost", "wall_seconds"});
  row["cpu_seconds"] = lookup(s, {"cost", "cpu_seconds"});
  row["peak_rss_mb"] = lookup(s, {"cost", "peak_rss_mb"});
  const json quantities = lookup(s, {"quantities"});
  if (quantities.is_object())
    for (const auto& [name, q] : quantities.items())
      for (const std::string& statistic : statistics) {
        if (!lookup(q, {statistic.c_str()}).is_number()) continue;
        row[name + "." + statistic] = q[statistic];
        if (auto e = relative_error(q, statistic)) row[name + "." + statistic + ".rel_error"] = *e;
      }
  return row;
}

const std::vector<std::string> fixed_columns = {"run",
                                                "case",
                                                "strategy",
                                                "level",
                                                "dt",
                                                "variant",
                                                "density_ratio",
                                                "status",
                                                "cells",
                                                "dofs",
                                                "steps",
                                                "coupling_per_step",
                                                "nonlinear_per_step",
                                                "linear_per_step",
                                                "wall_seconds",
                                                "cpu_seconds",
                                                "peak_rss_mb"};

// Quantity columns by quantity name, each quantity's statistics in their usual order; then
// the reason, which is long and last. Columns that no row fills are left out.
std::vector<std::string> columns_of(const std::vector<Row>& rows) {
  std::map<std::string, std::vector<std::string>> by_quantity;
  std::set<std::string> seen;
  for (const Row& row : rows)
    for (const auto& [column, value] : row) {
      if (value.is_null() || (value.is_string() && value.get<std::string>().empty())) continue;
      seen.insert(column);
    }
  for (const std::string& column : seen) {
    if (std::find(fixed_columns.begin(), fixed_columns.end(), column) != fixed_columns.end() || column == "reason")
      continue;
    by_quantity[column.substr(0, column.find('.'))].push_back(column);
  }
  std::vector<std::string> columns;
  for (const std::string& c : fixed_columns)
    if (seen.count(c)) columns.push_back(c);
  for (auto& [quantity, list] : by_quantity) {
    const auto rank = [&](const std::string& column) {  // value, value.rel_error, mean, ...
      const std::string rest = column.substr(quantity.size() + 1);
      const std::string statistic = rest.substr(0, rest.find('.'));
      const auto at = std::find(statistics.begin(), statistics.end(), statistic);
      return 2 * (at - statistics.begin()) + (rest.size() > statistic.size() ? 1 : 0);
    };
    std::sort(list.begin(), list.end(), [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
    columns.insert(columns.end(), list.begin(), list.end());
  }
  if (seen.count("reason")) columns.push_back("reason");
  return columns;
}

std::string csv_cell(const json& value) {
  if (value.is_null()) return "";
  if (value.is_number_float()) return fmt::format("{}", value.get<double>());  // round-trips
  if (!value.is_string()) return value.dump();
  const std::string text = value.get<std::string>();
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string markdown_cell(const json& value) {
  if (value.is_number_float()) return fmt::format("{:.4g}", value.get<double>());
  const std::string text = value.is_string() ? value.get<std::string>() : csv_cell(value);
  std::string escaped;
  for (const char c : text) escaped += c == '|' ? std::string("\\|") : c == '\n' ? " " : std::string(1, c);
  return escaped;
}

// Written beside the target and renamed into place, so a reader never sees half a table.
void write_atomically(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".tmp");
  {
    std::ofstream out(tmp);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw std::runtime_error("cannot write " + file.string() + ": " + ec.message());
}

// Rows in the order a reader scans them: by case, variant and strategy, then finer meshes
// and, within a mesh, smaller time steps.
std::vector<Row> sorted_rows(const fs::path& dir) {
  const std::vector<RunFiles> runs = read_runs(dir / "runs");
  const std::set<std::string> keys = variant_keys(runs);
  std::vector<Row> rows;
  for (const RunFiles& run : runs) rows.push_back(make_row(run, keys));
  const auto key = [](const Row& r) {
    const auto num = [](const json& j) { return j.is_number() ? j.get<double>() : -1.0; };
    return std::make_tuple(csv_cell(r.at("case")), csv_cell(r.at("variant")), csv_cell(r.at("strategy")),
                           num(r.at("level")), -num(r.at("dt")), r.at("run").get<std::string>());
  };
  std::sort(rows.begin(), rows.end(), [&](const Row& a, const Row& b) { return key(a) < key(b); });
  return rows;
}

json cell(const Row& row, const std::string& column) {
  const auto it = row.find(column);
  return it == row.end() ? json() : it->second;
}

// The runs that did not complete, with their reasons, as a list under a Markdown table.
std::string reasons_list(const std::vector<Row>& rows) {
  std::string reasons;
  for (const Row& row : rows)
    if (cell(row, "status") != "completed" && cell(row, "reason").is_string())
      reasons += fmt::format("* `{}` {}: {}\n", csv_cell(row.at("run")), csv_cell(row.at("status")),
                             markdown_cell(row.at("reason")));
  return reasons.empty() ? "" : "\nNot completed (runs/<run>/run.log has the run's output):\n\n" + reasons;
}

}  // namespace

std::string write_tables(const fs::path& dir) {
  const std::vector<Row> rows = sorted_rows(dir);
  const std::vector<std::string> columns = columns_of(rows);
  std::string csv, md;
  for (std::size_t i = 0; i < columns.size(); ++i) csv += (i ? "," : "") + columns[i];
  csv += "\n";
  for (const Row& row : rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) csv += (i ? "," : "") + csv_cell(cell(row, columns[i]));
    csv += "\n";
  }
  write_atomically(dir / "table.csv", csv);

  // The Markdown table leaves the reasons out (they are long) and lists them under it.
  std::vector<std::string> md_columns = columns;
  md_columns.erase(std::remove(md_columns.begin(), md_columns.end(), "reason"), md_columns.end());
  for (const std::string& c : md_columns) md += "| " + c + " ";
  md += "|\n";
  for (std::size_t i = 0; i < md_columns.size(); ++i) md += "|---";
  md += "|\n";
  for (const Row& row : rows) {
    for (const std::string& c : md_columns) md += "| " + markdown_cell(cell(row, c)) + " ";
    md += "|\n";
  }
  md += reasons_list(rows);
  write_atomically(dir / "table.md", md);
  return md;
}

std::string brief_table(const fs::path& dir, const std::vector<std::string>& quantities) {
  std::vector<Row> rows = sorted_rows(dir);
  if (rows.empty()) return "(no runs)\n";
  // The monolithic solver first, then the schemes from the weakest coupling to the strongest,
  // as the charts list them (benchmarks/charts/table.py).
  static const std::vector<std::string> order = {"unified", "explicit", "constant", "aitken", "iqn-ils", "anderson"};
  const auto rank = [](const Row& r) {
    const json s = cell(r, "strategy");
    return std::find(order.begin(), order.end(), s.is_string() ? s.get<std::string>() : "") - order.begin();
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const Row& a, const Row& b) { return rank(a) < rank(b); });
  const auto filled = [&](const std::string& column) {
    return std::any_of(rows.begin(), rows.end(), [&](const Row& r) { return !cell(r, column).is_null(); });
  };
  const bool variants = std::any_of(rows.begin(), rows.end(),
                                    [&](const Row& r) { return cell(r, "variant") != cell(rows.front(), "variant"); });
  struct Column {
    std::string title, key;
    bool quantity = false;
  };
  std::vector<Column> columns = {{"strategy", "strategy"}, {"level", "level"}};
  if (filled("dt")) columns.push_back({"dt", "dt"});
  if (variants) columns.push_back({"variant", "variant"});
  columns.push_back({"status", "status"});
  columns.push_back({"steps", "steps"});
  // Both counts: a partitioned scheme's cost is its coupling iterations, and its nonlinear
  // ones (the fluid's and solid's Newton iterations, summed) are not the monolithic solver's.
  if (filled("nonlinear_per_step")) columns.push_back({"nonlinear its/step", "nonlinear_per_step"});
  if (filled("coupling_per_step")) columns.push_back({"coupling its/step", "coupling_per_step"});
  columns.push_back({"wall [s]", "wall_seconds"});
  for (const std::string& q : quantities) columns.push_back({q + " (error)", q + ".value", true});

  std::string md;
  for (const Column& c : columns) md += "| " + c.title + " ";
  md += "|\n";
  for (const Column& c : columns)
    md += c.key == "strategy" || c.key == "status" ? "|---" : "|---:";  // numbers to the right
  md += "|\n";
  for (const Row& row : rows) {
    for (const Column& c : columns) {
      const json value = cell(row, c.key);
      std::string text = value.is_null() ? "–" : markdown_cell(value);
      if (value.is_number() &&
          (c.key == "wall_seconds" || c.key == "nonlinear_per_step" || c.key == "coupling_per_step"))
        text = fmt::format("{:.1f}", value.get<double>());
      if (value == 0 && c.key == "coupling_per_step") text = "–";  // the monolithic solver
      if (value.is_number() && c.quantity) {
        text = fmt::format("{:.4g}", value.get<double>());
        const json error = cell(row, c.key + ".rel_error");
        if (error.is_number()) text += fmt::format(" ({:+.1f} %)", 100.0 * error.get<double>());
      }
      md += "| " + text + " ";
    }
    md += "|\n";
  }
  return md + reasons_list(rows);
}

}  // namespace fsilab::app::compare
