// The shank equation is written once (controllers/shank_dynamics.h): the laws
// evaluate it in doubles, the bound's plant under automatic differentiation.
// Both instantiations give the same value, and the derivative is the equation's.
#include <gtest/gtest.h>

#include <unsupported/Eigen/AutoDiff>

#include "controllers/laws.h"
#include "controllers/shank_dynamics.h"

namespace mrknee {
namespace {

using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

TEST(ShankDynamics, DoublesAndAutoDiffAreOneEquation) {
  const controllers::NominalModel nominal;
  const controllers::ShankBody body = controllers::shankBodyOf(nominal);
  for (double th2 : {-0.9, -0.2, 0.0, 0.4}) {
    const double th1 = 0.3, th1_d = 1.7, th1_dd = -4.0, q2 = 2.5;
    const controllers::ShankDynamicsTerms d = controllers::shankTerms(nominal, th1, th2, th1_d);
    const Ad x(th2, Eigen::Matrix<double, 1, 1>(1.0));
    const auto a = controllers::shankTermsOf(body, th1, x, th1_d);
    EXPECT_EQ(a.m22, d.m22);
    EXPECT_EQ(a.m21.value(), d.m21);
    EXPECT_EQ(a.c2.value(), d.c2);
    EXPECT_EQ(a.g2.value(), d.g2);
    const double acc = controllers::shankAcceleration(d, q2, th1_dd);
    EXPECT_EQ(controllers::shankAcceleration(a, Ad(q2), th1_dd).value(), acc);
    // Torque and acceleration are each other's inverse.
    EXPECT_NEAR(controllers::shankTorque(d, acc, th1_dd), q2, 1e-12);
    // d(th2'')/d(th2) against a central difference of the double version.
    const double h = 1e-6;
    const double fd = (controllers::shankAcceleration(controllers::shankTerms(nominal, th1, th2 + h, th1_d), q2, th1_dd) -
                       controllers::shankAcceleration(controllers::shankTerms(nominal, th1, th2 - h, th1_d), q2, th1_dd)) /
                      (2 * h);
    EXPECT_NEAR(controllers::shankAcceleration(a, Ad(q2), th1_dd).derivatives()[0], fd, 1e-6);
  }
}

}  // namespace
}  // namespace mrknee
