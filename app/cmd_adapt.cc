// xstiff adapt IN.xml OUT.xml [--no-meshes]: an MJCF file written for a newer MuJoCo, made
// loadable by MuJoCo 2.2.2 (lib/adapt/mjcf_adapt.h). Prints every change; writes OUT only when
// the adapted model compiles, and refuses, naming the element, what it cannot map.
#include <mujoco/mujoco.h>

#include <filesystem>
#include <iostream>

#include "adapt/mjcf_adapt.h"
#include "commands.h"
#include "path_checks.h"
#include "common/errors.h"
#include "record/atomic_file.h"

namespace xstiff::cli {

Command AddAdapt(CLI::App& app) {
  auto* cmd = app.add_subcommand("adapt", "rewrite an MJCF model for MuJoCo 3.x into one MuJoCo 2.2.2 loads");
  struct Options {
    std::string in, out;
    bool no_meshes = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("in", o->in, "the MJCF model as published")->required();
  cmd->add_option("out", o->out, "the adapted model to write")->required()->check(kOutputFile);
  cmd->add_flag("--no-meshes", o->no_meshes,
                "remove mesh geoms and assets and add simple display geoms (needs explicit <inertial>s)");
  return [o] {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(o->out, ec) && fs::equivalent(o->in, o->out, ec)) {
      throw InputError(o->out + ": the output would overwrite the input; give another file name");
    }
    AdaptOptions options;
    options.no_meshes = o->no_meshes;
    options.out_path = o->out;
    const AdaptedModel adapted = AdaptMjcf(o->in, options);
    for (const AdaptChange& c : adapted.changes) std::cout << DescribeChange(o->in, c) << "\n";
    WriteFileAtomic(o->out, adapted.xml);
    std::cout << o->out << ": " << adapted.changes.size() << " change(s); loads in MuJoCo " << mj_versionString() << "\n";
    return 0;
  };
}

}  // namespace xstiff::cli
