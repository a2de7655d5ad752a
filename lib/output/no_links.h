// Nothing is followed out of an output folder: xstiff makes no symbolic links, so a link below
// the folder it was given (a planted `metrics.json -> /etc/passwd`, a `loop -> ..`, a run's
// folder that is a link to elsewhere) is refused before anything is read or written through it,
// as an InputError (exit 2) naming it. The folder given itself (--out, a shard's folder) may be
// a link: the user named it.
#pragma once

#include <string>

namespace xstiff {

// InputError if a component of `path` below `root`, or anything inside `path` at any depth, is a
// symbolic link.
// `what`: the folder's role for the message ("output folder", "shard folder"). A `path` that
// does not exist yet passes. File-system errors (a folder that cannot be listed) are InputError
// with the path and the system's reason, never a raw exception.
void RefuseLinksBelow(const std::string& root, const std::string& path, const std::string& what);

}  // namespace xstiff
