// The unified solver's step controller on its own, with a stand-in attempt: a step is time
// integration of a counter that fails above a largest step size, so which sub-steps it tries,
// in what order, what it rewinds and what it reports can be said beforehand.
#include "core/run_record.hpp"
#include "unified/step_controller.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace fsilab;
using unified::StepController;

namespace {

/// A state that an attempt advances from t - k to t, and spoils before it fails when k is too
/// large, so that a missing rewind shows.
struct Counter {
  double time = 0.0;
  double largest_step = 0.3;
  std::vector<std::pair<double, double>> tried;  ///< (t, k) of every attempt, in order

  StepController::Stepped stepped() {
    return {[this](double t, double k) {
              tried.push_back({t, k});
              if (time != t - k) throw std::logic_error("an attempt did not start where its step starts");
              time = t;
              if (k > largest_step) {
                time = -1.0;  // a half-advanced state
                throw Diverged("step " + std::to_string(k) + " too large");
              }
            },
            [this] {
              const double saved = time;
              return StepController::Rewind([this, saved] { time = saved; });
            }};
  }
};

}  // namespace

TEST(UnifiedStepController, AStepThatFitsIsOneAttempt) {
  Counter counter;
  const StepController::Outcome o = StepController(3).step(counter.stepped(), 0.2, 0.2);
  EXPECT_EQ(o.sub_steps, 1);
  EXPECT_EQ(o.cut_backs, 0);
  EXPECT_TRUE(o.causes.empty());
  EXPECT_DOUBLE_EQ(counter.time, 0.2);
}

TEST(UnifiedStepController, AFailedStepIsRedoneAsHalfStepsFromItsStart) {
  Counter counter;
  counter.time = 1.0;
  const StepController::Outcome o = StepController(3).step(counter.stepped(), 2.0, 1.0);
  // 1.0 fails, both halves of 0.5 fail, the four quarters succeed.
  EXPECT_EQ(o.sub_steps, 4);
  EXPECT_EQ(o.cut_backs, 2);
  const std::vector<std::pair<double, double>> expected = {{2.0, 1.0}, {1.5, 0.5},   {1.25, 0.25}, {1.5, 0.25},
                                                           {2.0, 0.5}, {1.75, 0.25}, {2.0, 0.25}};
  EXPECT_EQ(counter.tried, expected);
  // The causes in the order the failed attempts were tried: the whole step, then its halves.
  ASSERT_EQ(o.causes.size(), 3u);
  EXPECT_NE(o.causes[0].find("1.0"), std::string::npos) << o.causes[0];
  EXPECT_NE(o.causes[1].find("0.5"), std::string::npos) << o.causes[1];
  EXPECT_NE(o.causes[2].find("0.5"), std::string::npos) << o.causes[2];
  EXPECT_DOUBLE_EQ(counter.time, 2.0);
}

TEST(UnifiedStepController, WhenTheCutBacksAreSpentTheStepIsRewoundAndTheCauseThrown) {
  Counter counter;
  counter.time = 1.0;
  std::string message;
  try {
    StepController(1).step(counter.stepped(), 2.0, 1.0);
  } catch (const Diverged& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("too large"), std::string::npos) << message;
  EXPECT_NE(message.find("after 1 cut-backs of the step to 5.000e-01"), std::string::npos) << message;
  EXPECT_DOUBLE_EQ(counter.time, 1.0);  // not the failed attempt's, nor a half step's
}

TEST(UnifiedStepController, OtherErrorsRewindTheStepAndPassThrough) {
  Counter counter;
  StepController::Stepped stepped = counter.stepped();
  stepped.attempt = [&counter](double t, double) {
    counter.time = t;
    throw std::runtime_error("not a divergence");
  };
  EXPECT_THROW(StepController(3).step(stepped, 0.5, 0.5), std::runtime_error);
  EXPECT_DOUBLE_EQ(counter.time, 0.0);
}
