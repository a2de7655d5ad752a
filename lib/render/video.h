// Optional mp4 from a frame folder, through ffmpeg when it is installed.
//
// H.264 in yuv420p, the combination every browser plays; odd frame sizes are padded to
// even ones because yuv420p needs them. Without ffmpeg nothing fails: the frames stay and
// the result carries a note saying how to get the video.
#pragma once

#include <string>

namespace xstiff {

struct VideoResult {
  bool made = false;
  std::string note;  // why not, and what to do; empty when made
};

// Full path of `program` found on PATH, or empty (what `which` answers).
std::string FindOnPath(const std::string& program);

// Encodes FOLDER/frame_%05d.png at `fps` into `mp4_path` (written to a temporary name and
// renamed). Throws std::runtime_error if ffmpeg exists but fails.
VideoResult EncodeVideo(const std::string& frames_folder, double fps, const std::string& mp4_path);

}  // namespace xstiff
