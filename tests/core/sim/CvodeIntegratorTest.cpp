#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/sim/CvodeIntegrator.h"

namespace tmsarch {
namespace {

// dy/dt = -y from y(0) = 1: the integrator reaches exp(-1) at t = 1.
TEST(CvodeIntegrator, IntegratesADecayToItsClosedForm) {
  CvodeIntegrator integ(1, [](double, const double* y, double* dy) { dy[0] = -y[0]; }, 1e-8, {1e-10});
  std::string error;
  double y = 1.0;
  ASSERT_TRUE(integ.start(0, &y, &error)) << error;
  ASSERT_TRUE(integ.advance(1.0, &y, &error)) << error;
  EXPECT_NEAR(y, std::exp(-1.0), 1e-6);
}

// An exception thrown by the right-hand side never crosses into CVODE's C
// code: the step fails and the error names what was thrown.
TEST(CvodeIntegrator, AnExceptionInTheRightHandSideFailsTheStepWithItsMessage) {
  int calls = 0;
  CvodeIntegrator integ(1,
                        [&](double t, const double* y, double* dy) {
                          if (++calls > 3 && t > 0.5) throw std::runtime_error("device law out of range");
                          dy[0] = -y[0];
                        },
                        1e-6, {1e-8});
  std::string error;
  double y = 1.0;
  ASSERT_TRUE(integ.start(0, &y, &error)) << error;
  EXPECT_FALSE(integ.advance(1.0, &y, &error));
  EXPECT_NE(error.find("device law out of range"), std::string::npos) << error;
}

// A non-finite derivative is a recoverable error for CVODE (it retries with
// a smaller step); one that persists fails the step with CVODE's reason.
TEST(CvodeIntegrator, ANonFiniteDerivativeFailsTheStepInsteadOfPoisoningTheState) {
  CvodeIntegrator integ(1,
                        [](double t, const double* y, double* dy) {
                          dy[0] = t > 0.25 ? std::numeric_limits<double>::quiet_NaN() : -y[0];
                        },
                        1e-6, {1e-8});
  std::string error;
  double y = 1.0;
  ASSERT_TRUE(integ.start(0, &y, &error)) << error;
  EXPECT_FALSE(integ.advance(1.0, &y, &error));
  EXPECT_NE(error.find("CVODE step failed"), std::string::npos) << error;
  // CVODE's own explanation joins the message instead of going to stderr.
  EXPECT_NE(error.find("CVode: "), std::string::npos) << error;
}

}  // namespace
}  // namespace tmsarch
