// `fsilab cases` lists the built-in cases; `fsilab keys` lists every key a case file may hold.
#include "app/commands.hpp"

#include "core/case_file.hpp"
#include "core/case_schema.hpp"

#include <mpi.h>

#include <iostream>
#include <sstream>

namespace fsilab::app {

namespace {

bool is_root() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank == 0;
}

// Wraps a paragraph to `width` columns, each line indented.
std::string wrap(const std::string& text, std::size_t indent, std::size_t width = 80) {
  std::istringstream words(text);
  std::string out, line, word;
  while (words >> word) {
    if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
      out += std::string(indent, ' ') + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += std::string(indent, ' ') + line + "\n";
  return out;
}

}  // namespace

CLI::App* add_cases_command(CLI::App& app) {
  return app.add_subcommand("cases", "list the built-in cases (run one with 'fsilab run NAME')");
}

int list_builtin_cases() {
  const std::filesystem::path dir = cases_directory();
  const std::vector<CaseInfo> cases = list_cases(dir);
  if (!is_root()) return exit_completed;
  if (cases.empty()) {
    report_error("no built-in cases found under " + dir.string());
    return exit_failed;
  }
  for (const CaseInfo& c : cases)
    std::cout << c.name << "\n" << wrap(c.description.empty() ? "(no description)" : c.description, 4);
  return exit_completed;
}

CLI::App* add_keys_command(CLI::App& app) {
  return app.add_subcommand("keys", "list every key a case file may hold, with its type and default");
}

int list_case_keys() {
  if (is_root()) std::cout << describe_schema(case_schema());
  return exit_completed;
}

}  // namespace fsilab::app
