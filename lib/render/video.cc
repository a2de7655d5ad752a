#include "render/video.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/errors.h"
#include "render/frame_sequence.h"

extern char** environ;

namespace xstiff {

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

VideoResult EncodeVideo(const std::string& frames_folder, double fps, const std::string& mp4_path) {
  VideoResult result;
  const std::string ffmpeg = FindOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    result.note = "ffmpeg is not installed (not on PATH), so no video was made; the frames are "
                  "kept in " + frames_folder + ". Install ffmpeg (apt-get install ffmpeg) and "
                  "rerun with --video.";
    return result;
  }

  // argv without a shell: folder names with spaces or quotes need no escaping
  const std::string tmp = mp4_path + "." + std::to_string(getpid()) + ".tmp";
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  std::vector<std::string> args = {
      ffmpeg, "-y", "-loglevel", "error", "-framerate", rate, "-i",
      frames_folder + "/" + kFramePattern, "-c:v", "libx264", "-pix_fmt", "yuv420p",
      "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags", "+faststart", "-f", "mp4", tmp};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  pid_t pid = 0;
  if (posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw RunError("could not start " + ffmpeg);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(tmp.c_str());
    throw RunError("ffmpeg failed to encode " + frames_folder + " into " + mp4_path +
                             " (exit status " + std::to_string(WEXITSTATUS(status)) +
                             "); its message is above. The frames are kept.");
  }
  if (std::rename(tmp.c_str(), mp4_path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw RunError("cannot move the video to " + mp4_path);
  }
  result.made = true;
  return result;
}

}  // namespace xstiff
