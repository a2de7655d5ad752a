#include "model/mjcf_budget.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "common/errors.h"

namespace xstiff {
namespace {

// The numbers of an attribute ("300 300 1"); a token that is not a number ends the list (MuJoCo
// rejects such a value itself).
std::vector<double> Numbers(const std::string& value) {
  std::vector<double> out;
  std::istringstream tokens(value);
  for (std::string token; tokens >> token;) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (*end != '\0') break;
    out.push_back(v);
  }
  return out;
}

const XmlAttribute* Find(const XmlElement& e, const char* name) {
  for (const XmlAttribute& a : e.attributes) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

[[noreturn]] void Refuse(const std::string& path, int line, int column, const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
}

// Product of the numbers of `a` (1 if none), refused above `limit`.
double Product(const std::string& path, const XmlElement& e, const XmlAttribute* a, double limit, const char* why) {
  if (!a) return 1;
  double p = 1;
  for (double v : Numbers(a->value)) p *= std::fabs(v);
  if (!(p <= limit)) {
    std::ostringstream text;
    text << e.name << " " << a->name << "='" << a->value << "': asks for " << p << " " << why << "; xstiff allows at most "
         << limit;
    Refuse(path, a->line, a->column, text.str());
  }
  return p;
}

// a × b of two one-number attributes (a texture's width and height), refused above kMaxMjcfPixels
void Area(const std::string& path, const XmlElement& e, const char* a_name, const char* b_name, const char* what) {
  const XmlAttribute* a = Find(e, a_name);
  const XmlAttribute* b = Find(e, b_name);
  const std::vector<double> av = a ? Numbers(a->value) : std::vector<double>{};
  const std::vector<double> bv = b ? Numbers(b->value) : std::vector<double>{};
  const double n = std::fabs((av.empty() ? 1 : av[0]) * (bv.empty() ? 1 : bv[0]));
  if (n <= kMaxMjcfPixels) return;
  const XmlAttribute* at = a ? a : b;
  std::ostringstream text;
  text << e.name << " " << a_name << " × " << b_name << " asks for " << n << " " << what << "; xstiff allows at most "
       << kMaxMjcfPixels;
  Refuse(path, at->line, at->column, text.str());
}

// <size>: the attributes that size mjData (bytes ~ the value times nv or more).
void CheckSize(const std::string& path, const XmlElement& e) {
  static const std::pair<const char*, double> kLimits[] = {
      {"nstack", 1e7}, {"njmax", 1e5}, {"nconmax", 1e5}, {"nuserdata", 1e6}, {"nkey", 1000},
      {"nuser_body", 1000}, {"nuser_jnt", 1000}, {"nuser_geom", 1000}, {"nuser_site", 1000},
      {"nuser_cam", 1000}, {"nuser_tendon", 1000}, {"nuser_actuator", 1000}, {"nuser_sensor", 1000}};
  for (const auto& [name, limit] : kLimits) Product(path, e, Find(e, name), limit, "entries");
}

}  // namespace

void CheckPngSize(const std::string& bytes, const std::string& reference, const std::string& path) {
  // signature (8 bytes), the IHDR chunk's length and type (8), then width and height, big-endian
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 24 || bytes.compare(0, 8, kSignature, 8) != 0) return;
  auto be32 = [&](size_t at) {
    double v = 0;
    for (size_t i = 0; i < 4; ++i) v = v * 256 + static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  const double width = be32(16), height = be32(20);
  if (width * height <= kMaxMjcfPixels) return;
  std::ostringstream text;
  text << reference << ": " << path << ": the PNG is " << width << " x " << height << " pixels; xstiff allows at most "
       << kMaxMjcfPixels;
  throw InputError(text.str());
}

void MjcfBudget::Count(const XmlElement& e, const std::string& path) {
  if (++elements_ > kMaxMjcfElements) {
    Refuse(path, e.line, e.column, "the model has more than " + std::to_string(kMaxMjcfElements) + " elements");
  }
  int bodies = 0, joints = 0;
  if (e.name == "body") bodies = 1;
  if (e.name == "joint" || e.name == "freejoint") joints = 1;
  if (e.name == "composite") {
    // one body (with joints) per grid point
    const int n = static_cast<int>(Product(path, e, Find(e, "count"), kMaxMjcfBodies, "bodies"));
    bodies = joints = n;
  }
  if (e.name == "texture") Area(path, e, "width", "height", "pixels");
  if (e.name == "hfield") Area(path, e, "nrow", "ncol", "samples");
  if (e.name == "size") CheckSize(path, e);
  bodies_ += bodies;
  joints_ += joints;
  if (bodies_ > kMaxMjcfBodies) {
    Refuse(path, e.line, e.column, "the model has more than " + std::to_string(kMaxMjcfBodies) +
                                       " bodies (MuJoCo's compiler would take seconds to minutes)");
  }
  if (joints_ > kMaxMjcfJoints) {
    Refuse(path, e.line, e.column, "the model has more than " + std::to_string(kMaxMjcfJoints) + " joints");
  }
}

}  // namespace xstiff
