// The work an MJCF asks of MuJoCo's compiler, bounded before it starts. Bytes alone do not
// bound it: a 7 MB file of 100,000 bodies takes minutes to compile (MuJoCo 2.2.2, measured:
// 3,000 jointed bodies 1.0 s, 10,000 bodies 1.3-4.8 s, 50,000 bodies 44 s and a crash), and a
// few attributes ask for gigabytes (<size nkey="100000000"> took 23 GB and 250 s before the
// kernel killed it; a 300x300 <composite> grid did not finish in a minute).
//
// The limits are far above xstiff's models (the Panda has 11 bodies and 9 joints) and below
// what costs a second to compile.
#pragma once

#include <string>

#include "model/xml_scan.h"

namespace xstiff {

constexpr int kMaxMjcfBodies = 2000;        // <body>, and the bodies a <composite> makes
constexpr int kMaxMjcfJoints = 500;         // <joint>, <freejoint>; nv×nv matrices are dense
constexpr int kMaxMjcfElements = 100000;    // all elements of all files
constexpr double kMaxMjcfPixels = 1 << 24;  // texture width × height, hfield nrow × ncol

// A PNG's pixels come from its header: a few hundred bytes of compressed zeros can claim
// 100000 x 100000 pixels, which MuJoCo's decoder would allocate (40 GB). InputError
// "REFERENCE: PATH: the PNG is W x H pixels; ..." above kMaxMjcfPixels; other bytes pass.
void CheckPngSize(const std::string& bytes, const std::string& reference, const std::string& path);

class MjcfBudget {
 public:
  // Counts element `e` of file `path`; InputError "PATH:LINE:COLUMN: ..." once over a limit.
  void Count(const XmlElement& e, const std::string& path);

 private:
  int bodies_ = 0, joints_ = 0, elements_ = 0;
};

}  // namespace xstiff
