// `interactions:` — a list, each item one key naming the kind:
//   - push:  {site | body, direction, peak, start, duration, profile}
//   - guide: {site, path: ellipse | line, start, stiffness, damping, ramp,
//             ellipse: centre, semi_axes, plane, period, cycles;  line: offset, draw, hold}
//   - hold:  {joint, trigger: time | {event, joint, after}, duration, stiffness, damping, ramp}
//   - replay: {file}   a recorded hand, row by row (replay_file.h)
#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "model/model.h"
#include "scenario/interaction_spec.h"
#include "scenario/replay_file.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

ReplaySpec ParseReplay(const YamlReader& r, const YAML::Node& n, const std::string& path, const mjModel* m,
                       const std::string& dir);  // replay_file.cc

namespace {

Vec3 ReadVec3(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const std::vector<double> v = r.Numbers(node, path);
  if (v.size() != 3) r.Fail(node, path, "expected 3 numbers [x, y, z]");
  return {v[0], v[1], v[2]};
}

void RequireSiteNamed(const YamlReader& r, const YAML::Node& node, const std::string& path, const mjModel* m,
                      const std::string& site) {
  try {
    RequireSite(m, site);
  } catch (const InputError& e) {
    r.Fail(node, path, e.what());
  }
}

void RequireJoint(const YamlReader& r, const YAML::Node& node, const std::string& path,
                  const std::vector<std::string>& joints, const std::string& joint, const char* which) {
  if (std::find(joints.begin(), joints.end(), joint) == joints.end()) {
    r.Fail(node, path, "unknown " + std::string(which) + " joint '" + joint + "'; expected one of: " + Join(joints, ", "));
  }
}

PushSpec ParsePush(const YamlReader& r, const YAML::Node& n, const std::string& path, const mjModel* m) {
  r.RejectUnknownKeys(n, path, {"site", "body", "direction", "peak", "start", "duration", "profile"});
  PushSpec p;
  if (n["site"] && n["body"]) r.Fail(n, path, "give site or body, not both");
  if (n["body"]) {
    p.body = r.Name(n["body"], path + ".body");
    if (mj_name2id(m, mjOBJ_BODY, p.body.c_str()) < 0) r.Fail(n["body"], path + ".body", "unknown body '" + p.body + "'");
  }
  if (n["site"]) p.site = r.Name(n["site"], path + ".site");
  if (p.body.empty()) RequireSiteNamed(r, n["site"] ? n["site"] : n, path + ".site", m, p.site);
  if (n["direction"]) p.direction = ReadVec3(r, n["direction"], path + ".direction");
  const double norm = std::sqrt(p.direction[0] * p.direction[0] + p.direction[1] * p.direction[1] + p.direction[2] * p.direction[2]);
  if (!(norm > 0)) r.Fail(n["direction"], path + ".direction", "expected a non-zero direction");
  for (double& c : p.direction) c /= norm;
  if (n["peak"]) p.peak = r.Number(n["peak"], path + ".peak");
  if (n["start"]) p.start = r.NonNegativeNumber(n["start"], path + ".start");
  if (n["duration"]) p.duration = r.PositiveNumber(n["duration"], path + ".duration");
  if (n["profile"]) p.profile = r.Enum(n["profile"], path + ".profile", kPushProfileNames);
  return p;
}

GuideSpec ParseGuide(const YamlReader& r, const YAML::Node& n, const std::string& path, const mjModel* m) {
  GuideSpec g;
  if (n["path"]) g.path = r.Enum(n["path"], path + ".path", kGuidePathNames);
  std::vector<std::string> keys = {"site", "path", "start", "stiffness", "damping", "ramp"};
  const std::vector<std::string> ellipse = {"centre", "semi_axes", "plane", "period", "cycles"};
  const std::vector<std::string> line = {"offset", "draw", "hold"};
  const std::vector<std::string>& path_keys = g.path == GuidePath::kEllipse ? ellipse : line;
  keys.insert(keys.end(), path_keys.begin(), path_keys.end());
  r.RejectUnknownKeys(n, path, keys);
  if (n["site"]) g.site = r.Name(n["site"], path + ".site");
  RequireSiteNamed(r, n["site"] ? n["site"] : n, path + ".site", m, g.site);
  if (n["start"]) g.start = r.NonNegativeNumber(n["start"], path + ".start");
  if (n["stiffness"]) g.stiffness = r.PositiveNumber(n["stiffness"], path + ".stiffness");
  if (n["damping"]) g.damping = r.NonNegativeNumber(n["damping"], path + ".damping");
  if (n["ramp"]) g.ramp = r.NonNegativeNumber(n["ramp"], path + ".ramp");
  if (n["centre"]) g.centre = ReadVec3(r, n["centre"], path + ".centre");
  if (n["semi_axes"]) {
    const std::vector<double> ab = r.Numbers(n["semi_axes"], path + ".semi_axes");
    if (ab.size() != 2 || !(ab[0] > 0) || !(ab[1] > 0)) r.Fail(n["semi_axes"], path + ".semi_axes", "expected [a, b] > 0 (m)");
    g.semi_axes = {ab[0], ab[1]};
  }
  if (n["plane"]) g.plane = r.Enum(n["plane"], path + ".plane", kGuidePlaneNames);
  if (n["period"]) g.period = r.PositiveNumber(n["period"], path + ".period");
  if (n["cycles"]) g.cycles = r.PositiveNumber(n["cycles"], path + ".cycles");
  if (n["offset"]) g.offset = ReadVec3(r, n["offset"], path + ".offset");
  // a line of zero length has no direction: its metrics (the path's spread along it) are NaN
  if (g.path == GuidePath::kLine && g.offset[0] == 0 && g.offset[1] == 0 && g.offset[2] == 0) {
    r.Fail(n["offset"] ? n["offset"] : n, path + ".offset", "expected a non-zero offset [x, y, z] (m): the line's direction and length");
  }
  if (n["draw"]) g.draw = r.PositiveNumber(n["draw"], path + ".draw");
  if (n["hold"]) g.hold = r.NonNegativeNumber(n["hold"], path + ".hold");
  const double active_time = g.path == GuidePath::kEllipse ? g.cycles * g.period : g.draw + g.hold;
  if (2 * g.ramp > active_time) r.Fail(n["ramp"] ? n["ramp"] : n, path + ".ramp", "fade-in plus fade-out exceed the guide's duration");
  return g;
}

HoldSpec ParseHold(const YamlReader& r, const YAML::Node& n, const std::string& path,
                   const std::vector<std::string>& names, const std::vector<std::string>& active) {
  r.RejectUnknownKeys(n, path, {"joint", "trigger", "duration", "stiffness", "damping", "ramp"});
  HoldSpec h;
  if (!n["joint"]) r.Fail(n, path + ".joint", "missing required key: the joint to hold");
  h.joint = r.String(n["joint"], path + ".joint");
  RequireJoint(r, n["joint"], path + ".joint", names, h.joint, "model");
  if (!n["trigger"]) r.Fail(n, path + ".trigger", "missing required key: a time (s) or {event, joint, after}");
  const YAML::Node t = n["trigger"];
  if (t.IsScalar()) {
    h.trigger.after = r.NonNegativeNumber(t, path + ".trigger");
  } else {
    r.RejectUnknownKeys(t, path + ".trigger", {"event", "joint", "after"});
    if (t["event"]) h.trigger.event = r.Enum(t["event"], path + ".trigger.event", kTriggerEventNames);
    if (t["after"]) h.trigger.after = r.NonNegativeNumber(t["after"], path + ".trigger.after");
    if (h.trigger.event != TriggerEvent::kTime) {
      h.trigger.joint = t["joint"] ? r.String(t["joint"], path + ".trigger.joint") : h.joint;
      RequireJoint(r, t["joint"] ? t["joint"] : t, path + ".trigger.joint", active, h.trigger.joint, "active");
    } else if (t["joint"]) {
      r.Fail(t["joint"], path + ".trigger.joint", "only for event velocity_peak or zero_crossing");
    }
  }
  if (n["duration"]) h.duration = r.PositiveNumber(n["duration"], path + ".duration");
  if (n["stiffness"]) h.stiffness = r.NonNegativeNumber(n["stiffness"], path + ".stiffness");
  if (n["damping"]) h.damping = r.NonNegativeNumber(n["damping"], path + ".damping");
  if (n["ramp"]) h.ramp = r.NonNegativeNumber(n["ramp"], path + ".ramp");
  if (2 * h.ramp > h.duration) r.Fail(n["ramp"], path + ".ramp", "tightening plus loosening exceed the duration");
  return h;
}

}  // namespace

void ParseInteractions(const YamlReader& r, const YAML::Node& node, const std::string& label, const mjModel* m,
                       const std::vector<std::string>& names, const std::vector<std::string>& active,
                       double duration, const std::string& dir, std::vector<InteractionSpec>& out) {
  const std::string base = "interactions" + label;
  if (!node.IsSequence()) r.Fail(node, base, "expected a list of {push | guide | hold | replay: {...}}");
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string path = "interactions[" + std::to_string(i) + "]" + label;
    if (!item.IsMap() || item.size() != 1) r.Fail(item, path, "expected one key: push, guide, hold or replay");
    const std::string kind = r.Choice(item.begin()->first, path, {"push", "guide", "hold", "replay"});
    const YAML::Node body = item.begin()->second;
    r.RequireMap(body, path + "." + kind);
    if (kind == "push") out.push_back(ParsePush(r, body, path + ".push", m));
    if (kind == "guide") out.push_back(ParseGuide(r, body, path + ".guide", m));
    if (kind == "hold") out.push_back(ParseHold(r, body, path + ".hold", names, active));
    if (kind == "replay") {
      // a replay acts from its first row on; one that never acts within the run is still a
      // valid record (a trial in which the hand never touched the robot)
      out.push_back(ParseReplay(r, body, path + ".replay", m, dir));
      continue;
    }
    // an interaction that would begin at or after the run's end never acts
    const YAML::Node start = kind == "hold" ? (body["trigger"].IsMap() ? body["trigger"]["after"] : body["trigger"])
                                            : body["start"];
    const double t = kind == "push" ? std::get<PushSpec>(out.back()).start
                     : kind == "guide" ? std::get<GuideSpec>(out.back()).start
                                       : std::get<HoldSpec>(out.back()).trigger.after;
    if (t >= duration) {
      std::ostringstream msg;
      msg << "starts at t = " << t << " s, at or after the end of the run (duration " << duration << " s)";
      r.Fail(start ? start : r.KeyOf(item, kind), path + "." + kind + (kind == "hold" ? ".trigger" : ".start"), msg.str());
    }
  }
}

void WriteInteractions(YAML::Emitter& out, const std::vector<InteractionSpec>& interactions) {
  auto vec = [&](const char* key, const double* v, int n) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < n; ++i) out << v[i];
    out << YAML::EndSeq;
  };
  out << YAML::Key << "interactions" << YAML::Value << YAML::BeginSeq;
  size_t replays = 0;
  for (const InteractionSpec& spec : interactions) {
    out << YAML::BeginMap;
    if (const PushSpec* p = std::get_if<PushSpec>(&spec)) {
      out << YAML::Key << "push" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << (p->body.empty() ? "site" : "body") << YAML::Value << (p->body.empty() ? p->site : p->body);
      vec("direction", p->direction.data(), 3);
      out << YAML::Key << "peak" << YAML::Value << p->peak << YAML::Key << "start" << YAML::Value << p->start;
      out << YAML::Key << "duration" << YAML::Value << p->duration << YAML::Key << "profile" << YAML::Value
          << NameOf(kPushProfileNames, p->profile);
    } else if (const GuideSpec* g = std::get_if<GuideSpec>(&spec)) {
      out << YAML::Key << "guide" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "site" << YAML::Value << g->site << YAML::Key << "path" << YAML::Value
          << NameOf(kGuidePathNames, g->path);
      out << YAML::Key << "start" << YAML::Value << g->start << YAML::Key << "stiffness" << YAML::Value << g->stiffness;
      out << YAML::Key << "damping" << YAML::Value << g->damping << YAML::Key << "ramp" << YAML::Value << g->ramp;
      if (g->path == GuidePath::kEllipse) {
        if (g->centre) vec("centre", g->centre->data(), 3);
        vec("semi_axes", g->semi_axes.data(), 2);
        out << YAML::Key << "plane" << YAML::Value << NameOf(kGuidePlaneNames, g->plane) << YAML::Key << "period" << YAML::Value << g->period;
        out << YAML::Key << "cycles" << YAML::Value << g->cycles;
      } else {
        vec("offset", g->offset.data(), 3);
        out << YAML::Key << "draw" << YAML::Value << g->draw << YAML::Key << "hold" << YAML::Value << g->hold;
      }
    } else if (const HoldSpec* h = std::get_if<HoldSpec>(&spec)) {
      out << YAML::Key << "hold" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "joint" << YAML::Value << h->joint;
      out << YAML::Key << "trigger" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "event" << YAML::Value << NameOf(kTriggerEventNames, h->trigger.event);
      if (!h->trigger.joint.empty()) out << YAML::Key << "joint" << YAML::Value << h->trigger.joint;
      out << YAML::Key << "after" << YAML::Value << h->trigger.after << YAML::EndMap;
      out << YAML::Key << "duration" << YAML::Value << h->duration << YAML::Key << "stiffness" << YAML::Value << h->stiffness;
      out << YAML::Key << "damping" << YAML::Value << h->damping << YAML::Key << "ramp" << YAML::Value << h->ramp;
    } else if (std::holds_alternative<ReplaySpec>(spec)) {
      out << YAML::Key << "replay" << YAML::Value << YAML::BeginMap;
      // the copy kept in the run's folder, beside this file (replay_file.h ReplayFileName)
      out << YAML::Key << "file" << YAML::Value << ReplayFileName(replays++);
    }
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace xstiff
