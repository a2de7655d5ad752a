// The files `xstiff adapt` reads, and what it asks of them before any rewrite, so that adapt
// refuses what `run` refuses, in the same words and as fast:
//   - each through the safe reader (common/input_file.h): never a FIFO or device, a size limit;
//   - the compile work bounded as for `run` (model/mjcf_budget.h): <size nkey="100000000"> or a
//     300x300 <composite> is refused at its file, line and column before MuJoCo sees it;
//   - every number finite: "nan", "inf" or 1e999 would compile into a model `run` refuses;
//   - the output may be none of them: compared by device and inode, so a symlink, a hard link
//     or another spelling of an input's path is refused as well as its own name.
// Internal to lib/adapt.
#pragma once

#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

#include "model/mjcf_budget.h"

namespace xstiff {

class AdaptInputs {
 public:
  // The bytes of the XML file at `path` (the model, or an included file), checked as above.
  // `what`: "model file", "included file".
  std::string ReadXml(const std::string& path, const std::string& what);

  // A file read for adapt by another reader (model/mjcf_files.h: the meshes the adapted model
  // compiles with), remembered for RefuseAsOutput.
  void Remember(const std::string& path);

  // InputError "OUT: this is PART (the same file on disk), a file the model brings in, which
  // adapt reads; ..." when `out_path` names a file
  // already read (same device and inode). Nothing for an absent `out_path`.
  void RefuseAsOutput(const std::string& out_path) const;

 private:
  struct Identity {
    dev_t device;
    ino_t inode;
    std::string path, what;
  };
  MjcfBudget budget_;
  std::vector<Identity> read_;
};

// "FILE:LINE:COLUMN: ELEMENT ATTRIBUTE='VALUE'" of the first number in `xml` that is not
// finite (NaN, infinite, or out of double's range), "" if every number is finite. Name and
// text attributes (name, class, file, a <text>'s data, ...) are not numbers.
std::string NonFiniteNumber(const std::string& xml, const std::string& path);

}  // namespace xstiff
