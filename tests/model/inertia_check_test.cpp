// Tests model/inertia_check.hpp.
#include <gtest/gtest.h>

#include "eom/model/inertia_check.hpp"

namespace eom {
namespace {

TEST(InertiaCheck, AcceptsPhysicalTensors) {
  EXPECT_EQ(inertia_problem(Mat3<double>(Vec3<double>(40, 20, 52).asDiagonal())), "");
  Mat3<double> I;
  I << 90, -2, -24, -2, 90, -24, -24, -24, 76;  // seed 002's box about a corner frame
  EXPECT_EQ(inertia_problem(I), "");
  // a thin rod: A + B = C exactly is on the boundary and physical
  EXPECT_EQ(inertia_problem(Mat3<double>(Vec3<double>(0.5, 0.5, 1.0).asDiagonal())), "");
}

TEST(InertiaCheck, RejectsNonPhysicalTensors) {
  EXPECT_NE(inertia_problem(Mat3<double>(Vec3<double>(1, 1, 3).asDiagonal())).find("triangle"), std::string::npos);
  EXPECT_NE(inertia_problem(Mat3<double>(Vec3<double>(1, -1, 1).asDiagonal())).find("positive definite"),
            std::string::npos);
  EXPECT_NE(inertia_problem(Mat3<double>(Vec3<double>(0, 0, 0).asDiagonal())).find("positive definite"),
            std::string::npos);
  Mat3<double> I = Mat3<double>::Identity();
  I(0, 1) = 0.3;
  EXPECT_NE(inertia_problem(I).find("symmetric"), std::string::npos);
}

}  // namespace
}  // namespace eom
