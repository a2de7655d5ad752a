// A scan of an MJCF file's start tags, read the way tinyxml2 (MuJoCo 2.2.2's XML parser) reads
// them, to find the files a model brings in before MuJoCo opens any of them.
//
// It is not a validating parser: MuJoCo parses the document afterwards. It only has to see
// every element tinyxml2 sees, so where the two could disagree (an unterminated comment, CDATA
// or tag; a '<' not followed by a name) it refuses the file rather than guess.
//   comment <!-- … -->, CDATA <![CDATA[ … ]]>, declaration <? … ?>, other <! … >: skipped;
//   a DOCTYPE's entities are not expanded (tinyxml2 does not expand them either).
//   attribute values: quoted with ' or ", &amp; &lt; &gt; &quot; &apos; &#N; &#xH; decoded,
//   any other &name; kept as written, CR LF and CR read as LF (as tinyxml2 does).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace xstiff {

struct XmlAttribute {
  std::string name;
  std::string value;  // entities decoded
  int line = 0;       // of the attribute's name, 1-based
  int column = 0;
};

struct XmlElement {
  std::string name;
  std::vector<XmlAttribute> attributes;
  int line = 0;
  int column = 0;
};

// Calls `visit` with every start tag (and empty-element tag) of `text`, in document order.
// `path` names the file in InputError "path:line:column: ...". Linear in the size of `text`.
void ScanXml(const std::string& text, const std::string& path, const std::function<void(XmlElement&)>& visit);

// The elements whose names equal one of `names` ignoring case (all if `names` is empty).
std::vector<XmlElement> ScanXmlElements(const std::string& text, const std::string& path,
                                        const std::vector<std::string>& names);

// ASCII case-insensitive equality (MuJoCo matches <include> ignoring case).
bool EqualsIgnoringCase(const std::string& a, const std::string& b);

}  // namespace xstiff
