#include "core/run_record.hpp"

#include "core/collective.hpp"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <fstream>

namespace fsilab {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double cpu_seconds_now() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

// Written to a temporary file in the same directory and renamed over the old one: rename is
// atomic, so readers see either the previous summary or the new one, never a half of either.
void write_atomically(const fs::path& target, const std::string& text) {
  const fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".tmp");
  std::FILE* f = std::fopen(temporary.c_str(), "w");
  if (f == nullptr)
    throw std::runtime_error(fmt::format("cannot write {}: {}", temporary.string(), std::strerror(errno)));
  const bool written =
      std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 && fsync(fileno(f)) == 0;
  const int saved_errno = errno;
  std::fclose(f);
  if (!written) {
    std::remove(temporary.c_str());  // the file it would have replaced stays as it was
    throw std::runtime_error(fmt::format("cannot write {}: {}", temporary.string(), std::strerror(saved_errno)));
  }
  fs::rename(temporary, target);
}

/// At the end of a resumed run that wrote no row of its own (it stopped in its first step): the
/// rows it resumed after (header, rows) stay the history.
void keep_earlier_history(const fs::path& directory, const std::pair<std::string, std::vector<std::string>>& rows) {
  if (rows.first.empty()) return;
  std::string text = rows.first + "\n";
  for (const std::string& line : rows.second) text += line + "\n";
  write_atomically(directory / "history.csv", text);
  std::error_code ec;
  fs::remove(directory / "history.csv.earlier", ec);
}

void check_column_name(const std::string& name) {
  if (name.empty() || name.find_first_of(",\"\n\r") != std::string::npos)
    throw std::logic_error("history.csv: column name '" + name + "' is empty or needs quoting");
}

}  // namespace

std::string to_string(RunStatus status) {
  switch (status) {
    case RunStatus::completed:
      return "completed";
    case RunStatus::diverged:
      return "diverged";
    case RunStatus::interrupted:
      return "interrupted";
    case RunStatus::failed:
      break;
  }
  return "failed";
}

void RunRecord::Counter::add(long n) {
  total += n;
  max = std::max(max, n);
}

RunRecord::RunRecord(MPI_Comm comm, fs::path directory)
    : comm_(comm),
      directory_(std::move(directory)),
      start_(std::chrono::steady_clock::now()),
      cpu_start_(cpu_seconds_now()),
      started_(utc_now()) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  if (rank_ != 0) return;
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec)
    throw std::runtime_error(fmt::format("cannot create the output directory {}: {} (output.directory, or -o)",
                                         directory_.string(), ec.message()));
  // The first summary is this directory's write test: a directory the run cannot write is
  // refused now, before the mesh and the first step, not at the first checkpoint hours later.
  try {
    write_summary(make_summary(RunStatus::failed,
                               "the run did not finish: the process ended before writing its "
                               "summary (killed, or crashed)",
                               local_cost()));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("the output directory {} cannot be written: {} (output.directory, or -o)",
                                         directory_.string(), e.what()));
  }
  // An earlier run's history is not this run's — unless this run resumes it (resume()), so it
  // is kept aside until the first row is written.
  fs::rename(directory_ / "history.csv", directory_ / "history.csv.earlier", ec);
}

RunRecord::~RunRecord() {
  try {
    if (!finished_) fail("the run ended without finishing (an error was not handled)");
  } catch (...) {
    // A destructor must not throw; the provisional summary (status "failed") stays.
  }
  if (history_ != nullptr) std::fclose(history_);
}

void RunRecord::set_case(std::string name, std::string strategy, json settings) {
  case_name_ = std::move(name);
  strategy_ = std::move(strategy);
  settings_ = std::move(settings);
}

void RunRecord::set_mesh(long long cells, long long vertices, std::map<std::string, long long> dofs) {
  mesh_ = {{"cells", cells}, {"vertices", vertices}, {"dofs", dofs}};
}

void RunRecord::set_quantity(const std::string& name, json quantity) { quantities_[name] = std::move(quantity); }

RunRecord::PhaseTimer::PhaseTimer(RunRecord& record, std::string name)
    : record_(&record), name_(std::move(name)), start_(std::chrono::steady_clock::now()) {}

RunRecord::PhaseTimer::PhaseTimer(PhaseTimer&& other) noexcept
    : record_(other.record_), name_(std::move(other.name_)), start_(other.start_) {
  other.record_ = nullptr;
}

RunRecord::PhaseTimer::~PhaseTimer() {
  if (record_ == nullptr) return;
  Phase& phase = record_->phases_[name_];
  phase.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  ++phase.calls;
}

void RunRecord::add_phase_seconds(const std::string& name, double seconds) {
  Phase& phase = phases_[name];
  phase.wall_seconds += seconds;
  ++phase.calls;
}

void RunRecord::end_step(const StepReport& report) {
  ++steps_;
  nonlinear_.add(report.iterations.nonlinear);
  linear_.add(report.iterations.linear);
  coupling_.add(report.iterations.coupling);
  // A row that cannot be written (a full disk) stops the run on every rank, not rank 0 alone.
  std::string error;
  if (rank_ == 0) {
    try {
      write_history_row(report);
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
  }
  throw_on_every_rank(comm_, error);
}

void RunRecord::keep_earlier_rows(long step) {
  std::ifstream in(directory_ / "history.csv.earlier");
  std::string line;
  if (!in || !std::getline(in, line)) return;
  earlier_rows_.first = line;
  while (std::getline(in, line)) {
    const long row_step = std::strtol(line.c_str(), nullptr, 10);
    if (row_step > step) break;  // rows of steps the checkpoint does not cover are redone
    earlier_rows_.second.push_back(line);
  }
}

void RunRecord::write_history_row(const StepReport& report) {
  if (history_ == nullptr) {
    for (const auto& value : report.values) {
      check_column_name(value.first);
      if (std::count(columns_.begin(), columns_.end(), value.first) > 0)
        throw std::logic_error("history.csv: column '" + value.first + "' given twice");
      columns_.push_back(value.first);
    }
    const fs::path file = directory_ / "history.csv";
    history_ = std::fopen(file.c_str(), "w");
    if (history_ == nullptr)
      throw std::runtime_error(fmt::format("cannot write {}: {}", file.string(), std::strerror(errno)));
    std::string header = "step,time,nonlinear_iterations,linear_iterations,coupling_iterations,wall_seconds";
    for (const std::string& c : columns_) header += "," + c;
    std::string head = header + "\n";
    if (earlier_rows_.first == header)
      for (const std::string& line : earlier_rows_.second) head += line + "\n";
    append_to_history(head, "its header");
    std::error_code ec;
    fs::remove(directory_ / "history.csv.earlier", ec);
  }
  for (const auto& value : report.values)
    if (std::find(columns_.begin(), columns_.end(), value.first) == columns_.end())
      throw std::logic_error("history.csv: column '" + value.first +
                             "' was not in the first row; the columns are fixed by it");

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string row = fmt::format("{},{},{},{},{},{}", report.step, report.time, report.iterations.nonlinear,
                                report.iterations.linear, report.iterations.coupling, wall);
  for (const std::string& c : columns_) {
    row += ",";
    const auto it =
        std::find_if(report.values.begin(), report.values.end(), [&](const auto& v) { return v.first == c; });
    if (it != report.values.end()) row += fmt::format("{}", it->second);
  }
  append_to_history(row + "\n", fmt::format("the row of step {}", report.step));
}

void RunRecord::append_to_history(const std::string& text, const std::string& what) {
  // Flushed at once, so that a run that dies later keeps every step it finished. A write that
  // fails part-way (a full disk) is cut back to the rows before it: the file never ends in
  // half a row.
  const bool written = std::fwrite(text.data(), 1, text.size(), history_) == text.size() && std::fflush(history_) == 0;
  if (written) {
    history_bytes_ += static_cast<long>(text.size());
    return;
  }
  const int saved_errno = errno;
  std::clearerr(history_);
  const bool cut = ftruncate(fileno(history_), history_bytes_) == 0;
  throw std::runtime_error(fmt::format("cannot write {} to {}: {}{}", what, (directory_ / "history.csv").string(),
                                       std::strerror(saved_errno), cut ? " (the rows before it are complete)" : ""));
}

RunRecord::Cost RunRecord::local_cost() const {
  Cost cost;
  cost.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  cost.cpu_seconds = cpu_seconds_now() - cpu_start_;
  cost.peak_rss_mb = peak_rss_mb();
  cost.phases = phases_;
  return cost;
}

// Wall time and memory are the slowest/largest rank's, CPU time the sum over ranks. The phase
// names may differ between ranks, so the phases travel as JSON text and are merged on rank 0.
RunRecord::Cost RunRecord::reduced_cost() const {
  const Cost mine = local_cost();
  Cost cost = mine;
  MPI_Reduce(&mine.wall_seconds, &cost.wall_seconds, 1, MPI_DOUBLE, MPI_MAX, 0, comm_);
  MPI_Reduce(&mine.cpu_seconds, &cost.cpu_seconds, 1, MPI_DOUBLE, MPI_SUM, 0, comm_);
  MPI_Reduce(&mine.peak_rss_mb, &cost.peak_rss_mb, 1, MPI_DOUBLE, MPI_MAX, 0, comm_);

  json phases = json::object();
  for (const auto& [name, phase] : mine.phases) phases[name] = {phase.wall_seconds, phase.calls};
  const std::string text = phases.dump();
  const int length = static_cast<int>(text.size());
  std::vector<int> lengths(size_), offsets(size_, 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm_);
  for (int r = 1; r < size_; ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
  std::vector<char> all(rank_ == 0 ? offsets.back() + lengths.back() : 0);
  MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, comm_);
  if (rank_ == 0) {
    for (int r = 1; r < size_; ++r) {
      const json other = json::parse(all.begin() + offsets[r], all.begin() + offsets[r] + lengths[r]);
      for (const auto& item : other.items()) {
        Phase& phase = cost.phases[item.key()];
        phase.wall_seconds = std::max(phase.wall_seconds, item.value()[0].get<double>());
        phase.calls = std::max(phase.calls, item.value()[1].get<long>());
      }
    }
  }
  return cost;
}

RunRecord::Cost RunRecord::with_earlier(Cost cost) const {
  cost.wall_seconds += earlier_.wall_seconds;
  cost.cpu_seconds += earlier_.cpu_seconds;
  cost.peak_rss_mb = std::max(cost.peak_rss_mb, earlier_.peak_rss_mb);
  for (const auto& [name, phase] : earlier_.phases) {
    cost.phases[name].wall_seconds += phase.wall_seconds;
    cost.phases[name].calls += phase.calls;
  }
  return cost;
}

json RunRecord::carried() const {
  const Cost cost = with_earlier(reduced_cost());
  std::string text;
  if (rank_ == 0) {
    json phases = json::object();
    for (const auto& [name, phase] : cost.phases) phases[name] = {phase.wall_seconds, phase.calls};
    const auto counter = [](const Counter& c) { return json{c.total, c.max}; };
    text = json{{"steps", steps_},
                {"nonlinear", counter(nonlinear_)},
                {"linear", counter(linear_)},
                {"coupling", counter(coupling_)},
                {"wall_seconds", cost.wall_seconds},
                {"cpu_seconds", cost.cpu_seconds},
                {"peak_rss_mb", cost.peak_rss_mb},
                {"phases", phases}}
               .dump();
  }
  int length = static_cast<int>(text.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm_);
  text.resize(static_cast<std::size_t>(length));
  MPI_Bcast(text.data(), length, MPI_CHAR, 0, comm_);
  return json::parse(text);
}

void RunRecord::resume(long step, const json& earlier) {
  resumed_after_ = step;
  if (rank_ == 0) keep_earlier_rows(step);
  whole_run_ = !earlier.is_null();
  if (!whole_run_) return;
  steps_ += earlier.at("steps").get<long>();
  const auto add = [](Counter& c, const json& j) {
    c.total += j.at(0).get<long>();
    c.max = std::max(c.max, j.at(1).get<long>());
  };
  add(nonlinear_, earlier.at("nonlinear"));
  add(linear_, earlier.at("linear"));
  add(coupling_, earlier.at("coupling"));
  earlier_.wall_seconds = earlier.at("wall_seconds");
  earlier_.cpu_seconds = earlier.at("cpu_seconds");
  earlier_.peak_rss_mb = earlier.at("peak_rss_mb");
  for (const auto& item : earlier.at("phases").items())
    earlier_.phases[item.key()] = {item.value().at(0).get<double>(), item.value().at(1).get<long>()};
}

json RunRecord::make_summary(RunStatus status, const std::string& reason, const Cost& cost) const {
  const auto iterations = [this](const Counter& c) {
    return json{{"total", c.total}, {"mean", steps_ > 0 ? static_cast<double>(c.total) / steps_ : 0.0}, {"max", c.max}};
  };
  json phases = json::object();
  for (const auto& [name, phase] : cost.phases)
    phases[name] = {{"wall_seconds", phase.wall_seconds}, {"calls", phase.calls}};
  return json{
      {"case", case_name_},
      {"strategy", strategy_.empty() ? json(nullptr) : json(strategy_)},
      {"settings", settings_},
      {"mesh", mesh_},
      {"mpi_ranks", size_},
      {"status", to_string(status)},
      {"reason", reason.empty() ? json(nullptr) : json(reason)},
      {"started", started_},
      {"steps", steps_},
      {"iterations",
       {{"nonlinear", iterations(nonlinear_)}, {"linear", iterations(linear_)}, {"coupling", iterations(coupling_)}}},
      {"cost",
       {{"wall_seconds", cost.wall_seconds},
        {"cpu_seconds", cost.cpu_seconds},
        {"peak_rss_mb", cost.peak_rss_mb},
        {"steps", steps_},
        {"phases", phases}}},
      {"quantities", quantities_},
      {"resumed", resumed_after_ < 0 ? json(nullptr) : json{{"after_step", resumed_after_}, {"whole_run", whole_run_}}},
      {"resume", resume_},
      {"last_good", last_good_},
  };
}

json RunRecord::summary(RunStatus status, const std::string& reason) const {
  return make_summary(status, reason, with_earlier(local_cost()));
}

void RunRecord::write_summary(const json& summary) const {
  if (rank_ == 0) write_atomically(directory_ / "summary.json", summary.dump(2) + "\n");
}

void RunRecord::finish(RunStatus status, const std::string& reason) {
  if (finished_) return;  // the first ending stands (a solver may have recorded "diverged")
  const Cost cost = with_earlier(reduced_cost());
  finished_ = true;
  status_ = status;
  std::string error;
  try {
    if (rank_ == 0 && history_ == nullptr) keep_earlier_history(directory_, earlier_rows_);
    write_summary(make_summary(status, reason, cost));
  } catch (const std::exception& e) {
    error = e.what();
  }
  throw_on_every_rank(comm_, error);
}

void RunRecord::fail(const std::string& reason) {
  if (finished_) return;
  finished_ = true;
  status_ = RunStatus::failed;
  if (rank_ == 0 && history_ == nullptr) keep_earlier_history(directory_, earlier_rows_);
  write_summary(make_summary(RunStatus::failed, reason, with_earlier(local_cost())));
}

std::map<std::string, std::vector<double>> read_history(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read (a run directory holds history.csv)");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream header(line); std::getline(header, line, ',');) names.push_back(line);
  std::map<std::string, std::vector<double>> columns;
  for (const std::string& name : names) columns[name];
  for (long row = 2; std::getline(in, line); ++row) {
    std::istringstream cells(line);
    std::string cell;
    for (const std::string& name : names) {
      if (!std::getline(cells, cell, ',')) cell.clear();  // trailing empty cells
      try {
        columns[name].push_back(cell.empty() ? std::nan("") : std::stod(cell));
      } catch (const std::exception&) {
        throw std::runtime_error(
            fmt::format("{}:{}: column '{}': '{}' is not a number", file.string(), row, name, cell));
      }
    }
  }
  return columns;
}

}  // namespace fsilab
