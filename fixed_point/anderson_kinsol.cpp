#include "fixed_point/anderson_kinsol.hpp"

#include <fmt/format.h>
#include <kinsol/kinsol.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>

#include "core/run_record.hpp"
#include "fixed_point/kinsol_nvector.hpp"

namespace fsilab::fixed_point {

namespace {

/// What the callback needs; KINSOL passes it through as user data.
struct Iteration {
  const FixedPointMap& H;
  const AndersonSettings& settings;
  ConvergenceMonitor& monitor;
  IterationReport& report;
  Vector last_x;             ///< the last x given to H
  bool stopped = false;      ///< the monitor ended the step
  std::exception_ptr error;  ///< an exception of H other than fsilab::Diverged
  std::chrono::steady_clock::time_point returned_from_kinsol;
};

/// What KINSOL's update that produced the iterate of evaluation `evaluation` (0-based, ≥ 1)
/// was: a (damped) fixed-point update x + β r for the first `delay` + 1 updates, then Anderson
/// on up to m columns.
AccelerationInfo update_info(const AndersonSettings& s, int evaluation) {
  AccelerationInfo info;
  const int anderson_iteration = evaluation - 1 - s.delay;
  if (anderson_iteration <= 0) info.omega = s.damping;
  else info.columns = std::min(anderson_iteration, s.m);
  return info;
}

/// KINSOL's fixed-point function: g = H(u). A non-zero return stops KINSOL (−1: for good).
int fixed_point_function(N_Vector u, N_Vector g, void* user_data) {
  auto& it = *static_cast<Iteration*>(user_data);
  const auto now = std::chrono::steady_clock::now();
  it.report.acceleration_seconds += std::chrono::duration<double>(now - it.returned_from_kinsol).count();
  const Vector& x = vector_of(u);
  Vector& x_tilde = vector_of(g);
  if (it.report.iterations > 0) it.report.updates.push_back(update_info(it.settings, it.report.iterations));
  it.last_x = x;
  try {
    it.H(x, x_tilde);
    if (it.monitor.record(norm(x_tilde - x), norm(x_tilde))) it.stopped = true;
  } catch (const fsilab::Diverged& e) {
    it.monitor.diverged(fmt::format("the fixed-point map failed at iteration {}: {}", it.report.iterations, e.what()));
    it.stopped = true;
  } catch (...) {
    it.error = std::current_exception();
    it.stopped = true;
  }
  it.returned_from_kinsol = std::chrono::steady_clock::now();
  return it.stopped ? -1 : 0;
}

/// KINSOL's messages go to the report's reason instead of stderr.
void capture_message(int, const char* module, const char* function, char* message, void* data) {
  *static_cast<std::string*>(data) = fmt::format("{} {}: {}", module, function, message);
}

void check(int flag, const char* call) {
  if (flag != KIN_SUCCESS) throw std::runtime_error(fmt::format("anderson: {} failed with flag {}", call, flag));
}

/// The SUNDIALS objects of one KINSol call, freed in any case.
struct KinsolObjects {
  SUNContext context = nullptr;
  N_Vector u = nullptr, scale = nullptr;
  void* memory = nullptr;
  ~KinsolObjects() {
    if (memory) KINFree(&memory);
    if (scale) N_VDestroy(scale);
    if (u) N_VDestroy(u);
    if (context) SUNContext_Free(&context);
  }
};

}  // namespace

AndersonKinsol::AndersonKinsol(const AndersonSettings& settings) : settings_(settings) {
  if (settings.m < 1) throw std::invalid_argument(fmt::format("anderson: m must be >= 1, got {}", settings.m));
  if (!(settings.damping > 0.0 && settings.damping <= 1.0))
    throw std::invalid_argument(fmt::format("anderson: damping must be in (0, 1], got {}", settings.damping));
  if (settings.delay < 0)
    throw std::invalid_argument(fmt::format("anderson: delay must be >= 0, got {}", settings.delay));
}

nlohmann::json AndersonKinsol::settings() const {
  return {{"m", settings_.m}, {"damping", settings_.damping}, {"delay", settings_.delay}};
}

AccelerationInfo AndersonKinsol::accelerate(Vector&, const Vector&) {
  throw std::logic_error("anderson: KINSOL drives its own iteration; call solve_step");
}

IterationReport AndersonKinsol::solve_step(const FixedPointMap& H, Vector& x, const ConvergenceCriteria& criteria) {
  IterationReport report;
  report.scheme = name();
  ConvergenceMonitor monitor(criteria, report);
  Iteration it{H, settings_, monitor, report, x, false, nullptr, std::chrono::steady_clock::now()};
  std::string kinsol_message;

  KinsolObjects k;
  check(SUNContext_Create(nullptr, &k.context), "SUNContext_Create");
  k.u = make_fixed_point_nvector(x, k.context);
  k.scale = N_VClone(k.u);
  N_VConst(1.0, k.scale);
  k.memory = KINCreate(k.context);
  if (k.memory == nullptr) throw std::runtime_error("anderson: KINCreate failed");
  check(KINSetMAA(k.memory, settings_.m), "KINSetMAA");  // before KINInit, which allocates
  check(KINInit(k.memory, fixed_point_function, k.u), "KINInit");
  check(KINSetUserData(k.memory, &it), "KINSetUserData");
  check(KINSetErrHandlerFn(k.memory, capture_message, &kinsol_message), "KINSetErrHandlerFn");
  check(KINSetNumMaxIters(k.memory, criteria.max_iterations + 1), "KINSetNumMaxIters");
  check(KINSetFuncNormTol(k.memory, 1e-300), "KINSetFuncNormTol");  // our monitor decides
  check(KINSetDelayAA(k.memory, settings_.delay), "KINSetDelayAA");
  if (settings_.damping < 1.0) {
    check(KINSetDampingAA(k.memory, settings_.damping), "KINSetDampingAA");
    // SUNDIALS 6.4.1 damps the first Anderson iteration as (1 − β_fp) x_0 + β_aa g(x_0), with
    // β_fp the plain fixed-point damping (default 1, so x_1 = β g(x_0)); set both to β so
    // that x_1 = x_0 + β r_0 (the damped fixed-point steps of `delay` use β_fp as well).
    check(KINSetDamping(k.memory, settings_.damping), "KINSetDamping");
  }

  it.returned_from_kinsol = std::chrono::steady_clock::now();
  const int flag = KINSol(k.memory, k.u, KIN_FP, k.scale, k.scale);
  report.acceleration_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - it.returned_from_kinsol).count();
  if (it.error) std::rethrow_exception(it.error);
  x = it.last_x;
  if (!it.stopped)  // KINSOL stopped by itself: its update no longer moved the iterate
    monitor.stalled(fmt::format("KINSOL stopped (flag {}) before the coupling criteria were met: {}", flag,
                                kinsol_message.empty() ? "the update did not change x" : kinsol_message));
  return report;
}

}  // namespace fsilab::fixed_point
