// lib/model/model_files: the includes named by an MJCF text (the files that read them from disk
// are in tests/e2e/model_files_test.cc).
#include "model/model_files.h"

#include <gtest/gtest.h>

namespace xstiff {
namespace {

TEST(ModelFiles, FindsIncludesInDocumentOrderAndSkipsComments) {
  const std::string xml = R"(<?xml version="1.0"?>
<mujoco>
  <!-- <include file="commented.xml"/> -->
  <include file="a.xml"/>
  <includes file="not_an_include.xml"/>
  <worldbody><include  file = 'b &amp; c.xml' /></worldbody>
  <include
     file="d.xml"></include>
</mujoco>)";
  EXPECT_EQ(IncludedFileNames(xml), (std::vector<std::string>{"a.xml", "b & c.xml", "d.xml"}));
}

}  // namespace
}  // namespace xstiff
