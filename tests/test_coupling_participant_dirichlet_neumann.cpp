// The Dirichlet–Neumann map over two participants: each evaluation redoes the step of both
// from t^{n-1} and hands the data on in the Dirichlet–Neumann order, so that a scheme
// iterating it finds the coupled state of the step.
#include "coupling/dirichlet_neumann.hpp"
#include "fixed_point/factory.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace fsilab;
using coupling::InterfaceLoad;
using coupling::InterfaceVector;
using coupling::Participant;
using coupling::ParticipantReport;

/// A flow whose load is f0 - k x for the interface motion x, and a structure whose motion is
/// c times its load: H(x) = c (f0 - k x), the coupled state x* = c f0 / (1 + c k).
struct Log {
  std::vector<std::string> calls;
};

class SpringFlow final : public Participant {
 public:
  SpringFlow(Log& log, double k, double f0) : log_(&log), k_(k), f0_(f0) {}
  void begin_step(long, double, double) override { report_ = {}; }
  void redo_step() override { log_->calls.push_back("flow.redo"); }
  void set_interface_motion(const InterfaceVector& x) override {
    log_->calls.push_back("flow.motion");
    x_ = x.local();
  }
  void solve() override {
    log_->calls.push_back("flow.solve");
    load_ = (f0_ - k_ * x_.array()).matrix();
    report_.iterations += 1;
  }
  void interface_load(InterfaceLoad& load) const override {
    log_->calls.push_back("flow.load");
    load = load_;
  }
  const ParticipantReport& report() const override { return report_; }

 private:
  Log* log_;
  double k_, f0_;
  Eigen::VectorXd x_, load_;
  ParticipantReport report_;
};

class SpringStructure final : public Participant {
 public:
  SpringStructure(Log& log, double c) : log_(&log), c_(c) {}
  void begin_step(long, double, double) override { report_ = {}; }
  void redo_step() override { log_->calls.push_back("structure.redo"); }
  void set_interface_load(const InterfaceLoad& load) override {
    log_->calls.push_back("structure.load");
    load_ = load;
  }
  void solve() override {
    log_->calls.push_back("structure.solve");
    report_.iterations += 2;
  }
  void interface_motion(InterfaceVector& x) const override {
    log_->calls.push_back("structure.motion");
    x.local() = c_ * load_;
  }
  const ParticipantReport& report() const override { return report_; }

 private:
  Log* log_;
  double c_;
  Eigen::VectorXd load_;
  ParticipantReport report_;
};

TEST(DirichletNeumann, OneEvaluationRedoesBothAndPassesTheDataOn) {
  Log log;
  SpringFlow flow(log, 2.0, 1.0);
  SpringStructure structure(log, 0.25);
  coupling::DirichletNeumann dn(flow, structure);
  dn.begin_step(1, 0.1, 0.1);
  InterfaceVector x(MPI_COMM_SELF, Eigen::VectorXd::Constant(3, 0.5)), x_tilde(MPI_COMM_SELF, 3);
  dn.map()(x, x_tilde);
  const std::vector<std::string> order = {"flow.redo", "structure.redo", "flow.motion",     "flow.solve",
                                          "flow.load", "structure.load", "structure.solve", "structure.motion"};
  EXPECT_EQ(log.calls, order);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(x_tilde.local()[i], 0.25 * (1.0 - 2.0 * 0.5));
}

TEST(DirichletNeumann, ASchemeFindsTheCoupledState) {
  Log log;
  const double k = 3.0, f0 = 2.0, c = 0.5;  // H contracts by c k = 1.5: plain iteration diverges
  SpringFlow flow(log, k, f0);
  SpringStructure structure(log, c);
  coupling::DirichletNeumann dn(flow, structure);
  const auto scheme = fixed_point::make_acceleration("aitken", nlohmann::json::object());
  fixed_point::ConvergenceCriteria criteria;
  criteria.relative_tolerance = 1e-12;
  dn.begin_step(1, 0.1, 0.1);
  InterfaceVector x(MPI_COMM_SELF, 2);
  const fixed_point::IterationReport report = scheme->solve_step(dn.map(), x, criteria);
  ASSERT_TRUE(report.converged()) << report.reason;
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(x.local()[i], c * f0 / (1.0 + c * k), 1e-10);
  // Each evaluation is one solve of each, summed over the step in their reports.
  EXPECT_EQ(flow.report().iterations, report.iterations);
  EXPECT_EQ(structure.report().iterations, 2 * report.iterations);
}

TEST(Participant, ARoleItDoesNotPlayIsRefused) {
  Log log;
  SpringFlow flow(log, 1.0, 0.0);
  SpringStructure structure(log, 1.0);
  InterfaceVector x(MPI_COMM_SELF, 1);
  InterfaceLoad load(1);
  EXPECT_THROW(flow.set_interface_load(load), std::logic_error);
  EXPECT_THROW(flow.interface_motion(x), std::logic_error);
  EXPECT_THROW(structure.set_interface_motion(x), std::logic_error);
  EXPECT_THROW(structure.interface_load(load), std::logic_error);
}

TEST(ParticipantReport, SecondsAddUpPerPhaseInTheOrderFirstSpent) {
  ParticipantReport r;
  r.add_seconds("mesh_motion", 0.5);
  r.add_seconds("fluid", 1.0);
  r.add_seconds("mesh_motion", 0.25);
  ASSERT_EQ(r.seconds.size(), 2u);
  EXPECT_EQ(r.seconds[0].first, "mesh_motion");
  EXPECT_EQ(r.seconds_in("mesh_motion"), 0.75);
  EXPECT_EQ(r.seconds_in("fluid"), 1.0);
  EXPECT_EQ(r.seconds_in("solid"), 0.0);
  { const auto timer = r.time("solid"); }
  ASSERT_EQ(r.seconds.size(), 3u);  // a timed scope is a phase spent, however short
  EXPECT_GE(r.seconds_in("solid"), 0.0);
}

}  // namespace
