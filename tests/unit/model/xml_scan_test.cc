// ScanXmlElements (model/xml_scan.h), the reader that finds the file attributes of an MJCF
// before MuJoCo sees it: attributes read as tinyxml2 reads them, located errors. The hostile
// models it guards against are in tests/e2e/mjcf_files_test.cc.
#include <gtest/gtest.h>

#include "common/errors.h"
#include "model/xml_scan.h"

namespace xstiff {
namespace {

TEST(XmlScan, ReadsAttributesAsTinyxml2Does) {
  const std::string text = "<?xml version=\"1.0\"?>\n<!DOCTYPE m [<!ENTITY e \"x\">]>\n<a>\n  <Include  file = 'p&amp;q&#x41;&e;\r\nr'/>\n</a>";
  const std::vector<XmlElement> found = ScanXmlElements(text, "t.xml", {"include"});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].name, "Include");
  EXPECT_EQ(found[0].line, 4);
  EXPECT_EQ(found[0].column, 3);
  ASSERT_EQ(found[0].attributes.size(), 1u);
  EXPECT_EQ(found[0].attributes[0].value, "p&qA&e;\nr");  // a DTD entity is not expanded
  EXPECT_EQ(found[0].attributes[0].column, 13);
  try {
    ScanXmlElements("<a>\n <b file=\"x/>", "t.xml", {"b"});
    FAIL() << "an unterminated value was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.xml:2:10: cannot read the MJCF file: unterminated value of attribute file");
  }
}

}  // namespace
}  // namespace xstiff
