// `fsilab restat RUN_DIR`: the quantities of interest of a finished run recomputed from its
// history.csv by the same code the solvers use (core/quantity.hpp: steady value, or the last
// full period's mean, amplitude and frequency, as the case's reference says). For runs whose
// summary was written by an older build, or to read a recorded run with today's statistics,
// without running it again.
#include "app/commands.hpp"

#include "core/quantity.hpp"
#include "core/run_record.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>

namespace fsilab::app {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string restat_dir;

// The case's references: the coupling section's for FSI, the fluid's for a flow.
json references_of(const json& settings) {
  for (const char* section : {"coupling", "fluid", "solid"})
    if (settings.contains(section) && settings[section].contains("reference")) return settings[section]["reference"];
  return json::object();
}

}  // namespace

CLI::App* add_restat_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "restat", "recompute a finished run's quantities from its history.csv (the run's summary.json is rewritten)");
  cmd->add_option("run", restat_dir, "run directory (summary.json and history.csv)")->required();
  return cmd;
}

int restat_run() {
  try {
    const fs::path dir = restat_dir, summary_file = dir / "summary.json";
    std::ifstream in(summary_file);
    if (!in) throw std::runtime_error(fmt::format("{}: cannot read", summary_file.string()));
    json summary = json::parse(in);
    const auto history = read_history(dir / "history.csv");
    const json references = references_of(summary.value("settings", json::object()));
    const std::vector<double>& t = history.at("time");
    for (const auto& [name, reference] : references.items()) {
      if (history.count(name) == 0) continue;
      json q = series_quantity(t, history.at(name), reference);
      const json old = summary["quantities"].value(name, json::object());
      for (const char* kept : {"max", "t_max", "min", "t_min"})  // over the whole run: unchanged
        if (old.contains(kept)) q[kept] = old[kept];
      if (old.contains("reference") && old["reference"].contains("source") && q.contains("reference"))
        q["reference"]["source"] = old["reference"]["source"];
      summary["quantities"][name] = q;
      std::cout << fmt::format("  {}: {}\n", name, q.dump());
    }
    summary["restat"] = "quantities recomputed from history.csv by fsilab restat";
    const fs::path temporary = dir / "summary.json.tmp";
    std::ofstream(temporary) << summary.dump(2) << "\n";
    fs::rename(temporary, summary_file);
    return exit_completed;
  } catch (const std::exception& e) {
    report_error(std::string("restat: ") + e.what());
    return exit_failed;
  }
}

}  // namespace fsilab::app
