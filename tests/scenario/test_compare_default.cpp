// The comparison table of docs/compensators.md: scenarios/compare/default.toml run as `lash compare`
// runs it, and every ordering the docs state about it asserted here, so that the docs cannot drift
// from the numbers.
#include <gtest/gtest.h>

#include <string>

#include "lash/compare/definition.hpp"
#include "lash/compare/run.hpp"
#include "lash/compare/score.hpp"

namespace {

using namespace lash::compare;

/// The default comparison, run once (a full run takes 10-40 s on 2 cores); every ordering the docs
/// state is one section of the test below.
struct Default {
  CompareDefinition def = load_compare(std::string(LASH_SCENARIO_DIR) + "/compare/default.toml", LASH_SCENARIO_DIR);
  CompareResult res = run_compare(def);
  Scores sc = score(def, res);

  std::size_t method(const char* m) const {
    for (std::size_t i = 0; i < def.methods.size(); ++i)
      if (def.methods[i].name == m) return i;
    ADD_FAILURE() << "no method " << m;
    return 0;
  }
  /// A metric of run (case, sensor set, method), by names.
  double metric(const char* c, const char* s, const char* m, const char* name) const {
    const RunResult& r = res.at(def, def.case_index(c), def.sensor_index(s), method(m));
    EXPECT_TRUE(r.summary.completed()) << c << " " << s << " " << m;
    return metric_value(*r.summary.metrics, name).value_or(-1.0);
  }
};

TEST(DefaultComparison, TheOrderingsTheDocsState) {
  const Default d;
  auto metric = [&d](const char* c, const char* s, const char* m, const char* name) { return d.metric(c, s, m, name); };
  auto method = [&d](const char* m) { return d.method(m); };
  const CompareResult* res_ = &d.res;
  const Scores* sc_ = &d.sc;
  const CompareDefinition* def_ = &d.def;
  {
    SCOPED_TRACE("EveryRunCompletes");
    for (const auto& r : res_->runs) EXPECT_TRUE(r.summary.completed());
    ASSERT_EQ(res_->mismatch.size(), def_->methods.size());
    for (const auto& m : res_->mismatch) EXPECT_EQ(m.fraction_stable, 1.0) << def_->methods[m.method_index].name;
  }
  {
    SCOPED_TRACE("RegulationThePaperLawRemovesTheStaticErrorButOvershoots");
    for (const char* s : {"ideal", "encoders"}) {
      // observers_off stops about 0.28 rad short; the paper law within 0.012 rad
      EXPECT_GT(metric("regulation", s, "observers_off", "static_error"), 0.25) << s;
      EXPECT_LT(metric("regulation", s, "paper", "static_error"), 0.012) << s;
      EXPECT_LT(metric("regulation", s, "paper", "static_error"), 0.05 * metric("regulation", s, "observers_off", "static_error")) << s;
      // ... with an overshoot above 50 % of the step, where the two others do not overshoot
      EXPECT_GT(metric("regulation", s, "paper", "overshoot"), 50.0) << s;
      EXPECT_LT(metric("regulation", s, "pure_pd", "overshoot"), 1.0) << s;
      EXPECT_LT(metric("regulation", s, "observers_off", "overshoot"), 1.0) << s;
      // the PD on the motor alone ends closer still (below 0.004 rad)
      EXPECT_LT(metric("regulation", s, "pure_pd", "static_error"), metric("regulation", s, "paper", "static_error")) << s;
    }
  }
  {
    SCOPED_TRACE("TrackingThePaperLawHasTheSmallestError");
    for (const char* c : {"tracking", "low-velocity"})
      for (const char* s : {"ideal", "encoders"})
        for (const char* m : {"pure_pd", "observers_off", "backlash_only", "pid"}) {
          EXPECT_LT(metric(c, s, "paper", "rms_e_s"), metric(c, s, m, "rms_e_s")) << c << " " << s << " " << m;
          EXPECT_LT(metric(c, s, "paper", "max_abs_e_s"), metric(c, s, m, "max_abs_e_s")) << c << " " << s << " " << m;
          // at a higher torque activity
          EXPECT_GT(metric(c, s, "paper", "u_tv_per_s"), metric(c, s, m, "u_tv_per_s")) << c << " " << s << " " << m;
        }
    // with encoders the paper law tracks the paper's sine to 0.02 rad rms, against 0.16-0.17 rad without it
    EXPECT_LT(metric("tracking", "encoders", "paper", "rms_e_s"), 0.02);
    EXPECT_GT(metric("tracking", "encoders", "observers_off", "rms_e_s"), 0.15);
  }
  {
    SCOPED_TRACE("RegulationThePidRemovesMostOfTheStaticError");
    for (const char* s : {"ideal", "encoders"}) {
      // 0.031 rad: a ninth of the cascade's without estimates, seven times the paper law's
      EXPECT_LT(metric("regulation", s, "pid", "static_error"), 0.15 * metric("regulation", s, "observers_off", "static_error")) << s;
      EXPECT_GT(metric("regulation", s, "pid", "static_error"), metric("regulation", s, "paper", "static_error")) << s;
      EXPECT_LT(metric("regulation", s, "pid", "overshoot"), metric("regulation", s, "paper", "overshoot")) << s;
      // the backlash observer alone does not help at rest: the static error grows
      EXPECT_GT(metric("regulation", s, "backlash_only", "static_error"), metric("regulation", s, "observers_off", "static_error")) << s;
    }
  }
  {
    SCOPED_TRACE("HuntingThePidLimitCycle");
    for (const char* s : {"ideal", "encoders"}) {
      // ki = 100 against stiction: the load overshoots the 0.2 rad step several times over and the torque
      // oscillates by tens of N m at the end; the paper law settles within 0.015 rad
      EXPECT_GT(metric("hunting", s, "pid", "overshoot"), 500.0) << s;
      EXPECT_GT(metric("hunting", s, "pid", "u_std_window"), 10.0) << s;
      EXPECT_LT(metric("hunting", s, "paper", "static_error"), 0.015) << s;
      for (const char* m : {"pure_pd", "observers_off", "backlash_only"})
        EXPECT_GT(metric("hunting", s, m, "static_error"), 0.15) << s << " " << m;  // stuck by stiction
    }
  }
  {
    SCOPED_TRACE("ReversalsWithoutObserversTheLoadHardlyMoves");
    // max |e_s| equal to the amplitude (0.2 rad) to within 1 %: the load stays near 0
    for (const char* s : {"ideal", "encoders"}) {
      EXPECT_NEAR(metric("reversals", s, "observers_off", "max_abs_e_s"), 0.2, 0.002) << s;
      EXPECT_LT(metric("reversals", s, "paper", "max_abs_e_s"), metric("reversals", s, "observers_off", "max_abs_e_s")) << s;
    }
  }
  {
    SCOPED_TRACE("MismatchThePaperLawsStaticErrorIsFragile");
    // +-20 % on j0, K, a0, a2, Js with the nominal model: the median static error of the paper law
    // grows above 0.1 rad, the PD's stays below 0.05 rad
    EXPECT_GT(res_->mismatch[method("paper")].p50, 0.1);
    EXPECT_LT(res_->mismatch[method("pure_pd")].p50, 0.05);
    EXPECT_LT(res_->mismatch[method("paper")].p50, res_->mismatch[method("observers_off")].p50);
    // the integral action keeps its static error small: the most robust at rest
    EXPECT_LT(res_->mismatch[method("pid")].p50, 0.05);
    EXPECT_LT(res_->mismatch[method("pid")].p95, res_->mismatch[method("paper")].p95);
  }
  {
    SCOPED_TRACE("TheZooOnTheRegulation");
    // Bounding j0_hat does not cure the overshoot: it grows (71 % against 56 %), and the static error
    // with it (the bounded estimate no longer brakes the approach; docs/compensators.md).
    for (const char* s : {"ideal", "encoders"}) {
      EXPECT_GT(metric("regulation", s, "bounded", "overshoot"), metric("regulation", s, "paper", "overshoot") + 10.0) << s;
      EXPECT_GT(metric("regulation", s, "bounded", "static_error"), 5.0 * metric("regulation", s, "paper", "static_error")) << s;
      // the reference velocity is zero throughout: the feed-forward adds nothing (backlash_only exactly)
      EXPECT_EQ(metric("regulation", s, "feedforward", "static_error"), metric("regulation", s, "backlash_only", "static_error")) << s;
      // the disturbance observer is the only estimator with a small overshoot (below 10 %), at a
      // static error near 0.1 rad
      EXPECT_LT(metric("regulation", s, "dob", "overshoot"), 10.0) << s;
      EXPECT_GT(metric("regulation", s, "dob", "static_error"), 0.05) << s;
      // the inverses leave about 0.05 rad on the paper's sigmoid, ten times the observer's
      for (const char* m : {"inverse", "smooth_inverse"})
        EXPECT_GT(metric("regulation", s, m, "static_error"), 4.0 * metric("regulation", s, "paper", "static_error")) << s << " " << m;
    }
    // with ideal sensors Karnopp and the LuGre observer stop closer than the paper's observer; with the
    // encoders the order turns, and their torque at rest is the noisiest of all (lugre, friedland_park)
    EXPECT_LT(metric("regulation", "ideal", "karnopp", "static_error"), metric("regulation", "ideal", "paper", "static_error"));
    EXPECT_LT(metric("regulation", "ideal", "lugre", "static_error"), metric("regulation", "ideal", "paper", "static_error"));
    EXPECT_GT(metric("regulation", "encoders", "karnopp", "static_error"), metric("regulation", "encoders", "paper", "static_error"));
    EXPECT_GT(metric("regulation", "encoders", "lugre", "static_error"), metric("regulation", "encoders", "paper", "static_error"));
    for (const char* m : {"lugre", "friedland_park"})
      EXPECT_GT(metric("regulation", "encoders", m, "u_std_window"), 100.0 * metric("regulation", "encoders", "paper", "u_std_window")) << m;
  }
  {
    SCOPED_TRACE("TheZooOnTracking");
    // the feed-forward from the reference velocity tracks best with ideal sensors, on every sine
    for (const char* c : {"tracking", "low-velocity", "reversals"})
      for (const auto& m : def_->methods) {
        if (m.name != "feedforward") {
          EXPECT_LE(metric(c, "ideal", "feedforward", "rms_e_s"), metric(c, "ideal", m.name.c_str(), "rms_e_s")) << c << " " << m.name;
        }
      }
    // with the encoders the paper's observer with the switching inverse has the smallest rms error on
    // the paper's sine, a tenth below the paper's law
    for (const auto& m : def_->methods) {
      if (m.name != "inverse") {
        EXPECT_LE(metric("tracking", "encoders", "inverse", "rms_e_s"), metric("tracking", "encoders", m.name.c_str(), "rms_e_s")) << m.name;
      }
    }
    EXPECT_LT(metric("tracking", "encoders", "inverse", "rms_e_s"), 0.95 * metric("tracking", "encoders", "paper", "rms_e_s"));
    // the disturbance observer on encoder positions: the torque activity of the whole table, 20 times the paper law's
    EXPECT_GT(metric("tracking", "encoders", "dob", "u_tv_per_s"), 20.0 * metric("tracking", "encoders", "paper", "u_tv_per_s"));
  }
  {
    SCOPED_TRACE("TheZooUnderMismatch");
    // the inverses and the bounded law have the worst tails of the static error (p95 above 0.9 rad)
    for (const char* m : {"inverse", "smooth_inverse", "bounded"})
      EXPECT_GT(res_->mismatch[method(m)].p95, 2.0 * res_->mismatch[method("paper")].p95) << m;
  }
  {
    SCOPED_TRACE("OverallRanking");
    EXPECT_EQ(sc_->rank[method("pure_pd")], 1u);
    EXPECT_EQ(sc_->rank[method("paper")], 2u);
    EXPECT_EQ(sc_->rank[method("feedforward")], 3u);
    EXPECT_EQ(sc_->rank[method("pid")], def_->methods.size() - 1);
    EXPECT_EQ(sc_->rank[method("lugre")], def_->methods.size());
  }
}

}  // namespace
