// What `xstiff adapt` does with the MJCF attributes and elements of MuJoCo 3.x that 2.2.2 does
// not know (checked one by one against 2.2.2's parser: each fails with "Schema violation:
// unrecognized attribute"). One table, so that adding a rule is one line.
#pragma once

#include <string>

namespace xstiff {

enum class RuleAction { kDrop, kRefuse };

struct AttributeRule {
  const char* element;    // MJCF element name; "*" = any
  const char* attribute;  // attribute name; "" = the element itself
  RuleAction action;
  const char* reason;     // why it may be dropped, or why it cannot be mapped
};

// The rule for this attribute of this element (attribute "" for the element), or nullptr.
const AttributeRule* FindAttributeRule(const std::string& element, const std::string& attribute);

}  // namespace xstiff
