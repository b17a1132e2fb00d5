#pragma once
// The typed real-time test that the unit tests of every alternative compensator share:
// RealtimeCompensator<T> for T = float and double (RealTypes), step() checked noexcept at compile time,
// and expect_allocation_free_steps(): configure(), reset() and the steps of run_compensation_steps()
// (support/compensation_steps.hpp) allocate nothing, configure() succeeds and every torque is finite.
//
//   template <typename T>
//   class KarnoppTyped : public lash::test_support::CompensatorStepTest<T> {};
//   TYPED_TEST_SUITE(KarnoppTyped, lash::test_support::RealTypes);
//   TYPED_TEST(KarnoppTyped, StepIsNoexceptAndAllocationFree) {
//     lash::RealtimeParams<TypeParam> p;
//     p.compensation.friction = lash::FrictionCompensation::karnopp;
//     this->expect_allocation_free_steps(p);
//   }
//
// Includes support/allocation_counter.hpp, which defines the counting operator new: include this
// header from the executable's one test file only (as every test in tests/unit is built).
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "lash/realtime/compensator.hpp"
#include "support/allocation_counter.hpp"
#include "support/compensation_steps.hpp"

namespace lash::test_support {

using RealTypes = ::testing::Types<float, double>;

template <typename T>
class CompensatorStepTest : public ::testing::Test {
 protected:
  static_assert(noexcept(std::declval<RealtimeCompensator<T>&>().step(
                    std::declval<const Measurement<T>&>(), std::declval<const ReferenceSample<T>&>(),
                    std::declval<Command<T>&>())),
                "step is noexcept");

  /// run_compensation_steps(c_, p, samples, on_step) inside a CountingScope that starts before
  /// configure(): no allocation, configure() ok, a finite sum of torques. Returns the run.
  template <typename OnStep>
  StepRun<T> expect_allocation_free_steps(const RealtimeParams<T>& p, OnStep&& on_step, int samples = 20000) {
    CountingScope scope;
    const StepRun<T> r = run_compensation_steps(c_, p, samples, std::forward<OnStep>(on_step));
    EXPECT_EQ(scope.count(), 0);
    EXPECT_TRUE(r.configured);
    EXPECT_TRUE(std::isfinite(r.sum_U));
    return r;
  }
  StepRun<T> expect_allocation_free_steps(const RealtimeParams<T>& p) {
    return expect_allocation_free_steps(p, [](const Command<T>&) {});
  }

  RealtimeCompensator<T> c_;  ///< the compensator under test (configured by each run)
};

}  // namespace lash::test_support
