#pragma once
/// `fsilab compare`: one case over a grid of strategies x mesh levels x time steps (DESIGN §5).
/// compare_command.cpp expands the grid and runs it, one `fsilab run` child per point, each in
/// DIR/runs/<hash of its resolved settings>; compare_table.cpp gathers what the runs left into
/// DIR/table.csv and DIR/table.md, which the chart scripts in benchmarks/charts/ read.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace fsilab::app::compare {

/// Written by compare beside each run it launches, so that the table can say what was asked
/// for even when the run failed before recording its settings:
///   {"case", "case_file", "settings" (resolved), "sets" (the --set keys), "hash"}.
inline constexpr const char* request_file = "request.json";

/// FNV-1a (64 bit, hex) of the settings as they decide the result: the canonical dump
/// (nlohmann::json keeps object keys sorted) without output.directory and description.
std::string settings_hash(nlohmann::json settings);

/// Writes DIR/table.csv and DIR/table.md, one row for every run under DIR/runs/ (those of
/// earlier sweeps into DIR included), and returns the Markdown. Throws std::runtime_error when
/// a table cannot be written.
std::string write_tables(const std::filesystem::path& dir);

}  // namespace fsilab::app::compare
