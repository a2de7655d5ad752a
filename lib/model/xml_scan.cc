#include "model/xml_scan.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <tuple>

#include "common/errors.h"

namespace xstiff {
namespace {

// tinyxml2's XMLUtil::IsNameStartChar / IsNameChar: bytes >= 0x80 belong to UTF-8 names
bool IsNameStart(unsigned char c) { return c >= 0x80 || std::isalpha(c) || c == ':' || c == '_'; }
bool IsNameChar(unsigned char c) { return IsNameStart(c) || std::isdigit(c) || c == '.' || c == '-'; }
bool IsSpace(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

void AppendUtf8(std::uint32_t cp, std::string& out) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// &#N; or &#xH; at raw[0..]: the code point and the reference's length, or length 0.
size_t CharacterReference(const std::string& raw, size_t at, std::uint32_t* cp) {
  const bool hex = at + 2 < raw.size() && (raw[at + 2] == 'x' || raw[at + 2] == 'X');
  size_t i = at + (hex ? 3 : 2);
  std::uint32_t value = 0;
  const size_t digits_from = i;
  for (; i < raw.size() && i - digits_from < 8; ++i) {
    const unsigned char c = raw[i];
    if (hex && std::isxdigit(c)) {
      value = value * 16 + (std::isdigit(c) ? c - '0' : std::tolower(c) - 'a' + 10);
    } else if (!hex && std::isdigit(c)) {
      value = value * 10 + (c - '0');
    } else {
      break;
    }
  }
  if (i == digits_from || i >= raw.size() || raw[i] != ';' || value > 0x10FFFF) return 0;
  *cp = value;
  return i + 1 - at;
}

std::string DecodeValue(const std::string& raw) {
  static const std::pair<const char*, char> kEntities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  out.reserve(raw.size());
  for (size_t i = 0; i < raw.size();) {
    if (raw[i] == '\r') {  // CR LF and a lone CR become LF
      out += '\n';
      i += i + 1 < raw.size() && raw[i + 1] == '\n' ? 2 : 1;
      continue;
    }
    if (raw[i] != '&') {
      out += raw[i++];
      continue;
    }
    std::uint32_t cp = 0;
    if (i + 1 < raw.size() && raw[i + 1] == '#') {
      if (const size_t length = CharacterReference(raw, i, &cp)) {
        AppendUtf8(cp, out);
        i += length;
        continue;
      }
    }
    bool decoded = false;
    for (const auto& [entity, c] : kEntities) {
      if (raw.compare(i, std::char_traits<char>::length(entity), entity) == 0) {
        out += c;
        i += std::char_traits<char>::length(entity);
        decoded = true;
        break;
      }
    }
    if (!decoded) out += raw[i++];  // an unknown entity stays as written
  }
  return out;
}

class Scanner {
 public:
  Scanner(const std::string& text, const std::string& path) : text_(text), path_(path) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') line_starts_.push_back(i + 1);
    }
  }

  [[noreturn]] void Fail(size_t at, const std::string& what) const {
    const auto [line, column] = Where(at);
    throw InputError(path_ + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": cannot read the MJCF file: " + what);
  }

  std::pair<int, int> Where(size_t at) const {
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), at) - 1;
    return {static_cast<int>(it - line_starts_.begin()) + 1, static_cast<int>(at - *it) + 1};
  }

  // the position after `close`, searched from `from`; Fail if the construct at `at` never ends
  size_t Past(size_t at, size_t from, const char* close, const char* what) const {
    const size_t end = text_.find(close, from);
    if (end == std::string::npos) Fail(at, std::string("unterminated ") + what);
    return end + std::char_traits<char>::length(close);
  }

  size_t Name(size_t i) const {
    if (i >= text_.size() || !IsNameStart(text_[i])) return i;
    while (i < text_.size() && IsNameChar(text_[i])) ++i;
    return i;
  }

  size_t SkipSpace(size_t i) const {
    while (i < text_.size() && IsSpace(text_[i])) ++i;
    return i;
  }

  // an element's tag from `at` (the '<'); returns the position after its '>'
  size_t Element(size_t at, XmlElement* element) const {
    size_t i = Name(at + 1);
    if (i == at + 1) Fail(at, "expected an element name after '<'");
    element->name = text_.substr(at + 1, i - at - 1);
    std::tie(element->line, element->column) = Where(at);
    for (;;) {
      i = SkipSpace(i);
      if (i >= text_.size()) Fail(at, "unterminated tag <" + element->name);
      if (text_[i] == '>') return i + 1;
      if (text_.compare(i, 2, "/>") == 0) return i + 2;
      const size_t name_end = Name(i);
      if (name_end == i) Fail(i, "unexpected character in tag <" + element->name);
      XmlAttribute attribute;
      attribute.name = text_.substr(i, name_end - i);
      std::tie(attribute.line, attribute.column) = Where(i);
      i = SkipSpace(name_end);
      if (i >= text_.size() || text_[i] != '=') Fail(i, "expected '=' after attribute " + attribute.name);
      i = SkipSpace(i + 1);
      if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\'')) {
        Fail(i, "expected a quoted value for attribute " + attribute.name);
      }
      const size_t value_end = text_.find(text_[i], i + 1);
      if (value_end == std::string::npos) Fail(i, "unterminated value of attribute " + attribute.name);
      attribute.value = DecodeValue(text_.substr(i + 1, value_end - i - 1));
      element->attributes.push_back(std::move(attribute));
      i = value_end + 1;
    }
  }

 private:
  const std::string& text_;
  const std::string& path_;
  std::vector<size_t> line_starts_;
};

}  // namespace

bool EqualsIgnoringCase(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](unsigned char x, unsigned char y) {
           return std::tolower(x) == std::tolower(y);
         });
}

void ScanXml(const std::string& text, const std::string& path, const std::function<void(XmlElement&)>& visit) {
  const Scanner scan(text, path);
  // every step moves i forward: the scan is linear in the file's size
  size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < text.size()) {
    const size_t at = text.find('<', i);
    if (at == std::string::npos) break;
    if (text.compare(at, 4, "<!--") == 0) {
      i = scan.Past(at, at + 4, "-->", "comment <!--");
    } else if (text.compare(at, 9, "<![CDATA[") == 0) {
      i = scan.Past(at, at + 9, "]]>", "CDATA section");
    } else if (text.compare(at, 2, "<?") == 0) {
      i = scan.Past(at, at + 2, "?>", "declaration <?");
    } else if (text.compare(at, 2, "<!") == 0) {
      i = scan.Past(at, at + 2, ">", "<! declaration");  // tinyxml2 ends it at the first '>'
    } else if (text.compare(at, 2, "</") == 0) {
      i = scan.Past(at, at + 2, ">", "end tag");
    } else {
      XmlElement element;
      i = scan.Element(at, &element);
      visit(element);
    }
  }
}

std::vector<XmlElement> ScanXmlElements(const std::string& text, const std::string& path,
                                        const std::vector<std::string>& names) {
  std::vector<XmlElement> found;
  ScanXml(text, path, [&](XmlElement& e) {
    const bool wanted = names.empty() || std::any_of(names.begin(), names.end(), [&](const std::string& n) {
                          return EqualsIgnoringCase(n, e.name);
                        });
    if (wanted) found.push_back(std::move(e));
  });
  return found;
}

}  // namespace xstiff
