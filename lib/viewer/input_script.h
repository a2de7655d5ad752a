// `xstiff view --script FILE`: timed input events, for tests and demos. One event a line,
//   TIME press X Y | move X Y | release | rpress X Y | rrelease | key NAME | screenshot FILE | quit
// TIME in seconds of the session's simulated time (ViewerSession::session_time, which runs on
// over resets and variant switches), not decreasing; X Y in window pixels from the top left;
// press/release the left button (drag a body), rpress/rrelease the right one (turn the camera);
// NAME a key of the help line (space, s, r, v, h, p, n, q, escape, 1 … 9); a screenshot FILE
// relative to the script's folder. `#` starts a comment. The window feeds each event, when its
// time comes, to the handlers the GLFW callbacks call: scripted input is input.
#pragma once

#include <string>
#include <vector>

namespace xstiff {

enum class ScriptAction { kPress, kMove, kRelease, kRightPress, kRightRelease, kKey, kScreenshot, kQuit };

struct ScriptEvent {
  double time = 0;  // s, session time
  ScriptAction action = ScriptAction::kQuit;
  double x = 0, y = 0;  // pixels (press, move, rpress)
  std::string text;     // key name, or the screenshot's path as resolved
  int line = 0;         // in the script, for messages
};

// The keys a script may name, in the help line's order.
const std::vector<std::string>& ScriptKeyNames();

// InputError "FILE:LINE:COLUMN: script: …" for a bad line.
std::vector<ScriptEvent> ParseInputScript(const std::string& text, const std::string& file);

// The file read safely (common/input_file.h), then parsed.
std::vector<ScriptEvent> ReadInputScript(const std::string& path);

}  // namespace xstiff
