// comparison.md and the report list per-joint metrics in the model's joint order (issue 13:
// they were sorted by name, so "shoulder_pan" came after "elbow", joint10 before joint2).
#include <gtest/gtest.h>

#include "output/metric_order.h"
#include "test_support.h"

namespace xstiff {
namespace {

TEST(MetricOrder, WholeRunMetricsFirstThenEachGroupInModelJointOrder) {
  const std::set<std::string> names = {"fit:wrist",  "fit:shoulder", "fit:elbow",   "omega:elbow", "omega:shoulder",
                                       "fit_min",    "energy_drift", "still:wrist", "fit:other",   "omega:wrist"};
  const std::vector<std::string> expected = {"energy_drift", "fit_min",     "fit:shoulder",   "fit:elbow",
                                             "fit:wrist",    "fit:other",   "omega:shoulder", "omega:elbow",
                                             "omega:wrist",  "still:wrist"};
  EXPECT_EQ(MetricDisplayOrder(names, {"shoulder", "elbow", "wrist"}), expected);
  // joint10 after joint9, as the model has them
  EXPECT_EQ(MetricDisplayOrder({"q:joint10", "q:joint9"}, {"joint9", "joint10"}),
            (std::vector<std::string>{"q:joint9", "q:joint10"}));
}

TEST(MetricOrder, TheJointOrderIsTheModels) {
  EXPECT_EQ(ModelJointOrder(test::SourcePath("models/double_pendulum.xml")),
            (std::vector<std::string>{"joint1", "joint2"}));
  EXPECT_TRUE(ModelJointOrder("/nonexistent/model.xml").empty());
}

}  // namespace
}  // namespace xstiff
