// adapt's finite-number check on its own (adapt/adapt_inputs.h): which numbers are not
// finite, and where; names and words that read as numbers are not numbers.
#include "adapt/adapt_inputs.h"

#include <gtest/gtest.h>

namespace xstiff {
namespace {

TEST(AdaptInputsUnit, NonFiniteNumbersAreFoundWithTheirPlace) {
  EXPECT_EQ(NonFiniteNumber("<mujoco>\n<key qpos=\"0 nan 1\"/></mujoco>", "m.xml"), "m.xml:2:6: key qpos='0 nan 1'");
  EXPECT_EQ(NonFiniteNumber("<mujoco><body pos=\"0 0 1e999\"/></mujoco>", "m.xml"), "m.xml:1:15: body pos='0 0 1e999'");
  EXPECT_EQ(NonFiniteNumber("<mujoco><option gravity=\"0 0 -INF\"/></mujoco>", "m.xml"),
            "m.xml:1:17: option gravity='0 0 -INF'");
  // finite numbers, words, and names that read as numbers are not
  EXPECT_EQ(NonFiniteNumber("<mujoco><body name=\"inf\" pos=\"0 0 1e300\"><joint name=\"nan\" range=\"-1 1\"/>"
                            "<geom material=\"infinity\" type=\"sphere\"/></body>"
                            "<custom><text name=\"t\" data=\"nan\"/></custom>"
                            "<compiler angle=\"radian\"/><option integrator=\"RK4\"/></mujoco>",
                            "m.xml"),
            "");
  // a token that only starts like a number is not one (MuJoCo refuses it itself)
  EXPECT_EQ(NonFiniteNumber("<mujoco><texture file=\"nan.png\"/><geom size=\"infx\"/></mujoco>", "m.xml"), "");
}

}  // namespace
}  // namespace xstiff
