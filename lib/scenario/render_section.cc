#include "scenario/render_section.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/errors.h"
#include "model/model.h"

namespace xstiff {
namespace {

int Side(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const double v = r.Number(node, path);
  if (v != std::floor(v) || v < 16 || v > kMaxRenderSide) {
    r.Fail(node, path, "expected a whole number of pixels from 16 to " + std::to_string(kMaxRenderSide));
  }
  return static_cast<int>(v);
}

RenderFreeCamera ParseFreeCamera(const YamlReader& r, const YAML::Node& node, const std::string& label) {
  r.RejectUnknownKeys(node, "render.camera" + label, {"lookat", "distance", "azimuth", "elevation"});
  auto at = [&](const char* key) { return "render.camera." + std::string(key) + label; };
  RenderFreeCamera cam;
  if (node["lookat"]) {
    const std::vector<double> v = r.Numbers(node["lookat"], at("lookat"));
    if (v.size() != 3) r.Fail(node["lookat"], at("lookat"), "expected [x, y, z] in metres");
    std::copy(v.begin(), v.end(), cam.lookat.begin());
  }
  if (node["distance"]) cam.distance = r.PositiveNumber(node["distance"], at("distance"));
  if (node["azimuth"]) cam.azimuth = r.Number(node["azimuth"], at("azimuth"));
  if (node["elevation"]) {
    cam.elevation = r.Number(node["elevation"], at("elevation"));
    if (std::abs(cam.elevation) >= 90) r.Fail(node["elevation"], at("elevation"), "expected degrees in (-90, 90)");
  }
  return cam;
}

}  // namespace

void ParseRenderSection(const YamlReader& r, const YAML::Node& doc, const std::string& label, const mjModel* m,
                        const std::vector<std::string>& variants, Scenario& s) {
  const YAML::Node node = doc["render"];
  if (!node) return;
  const std::string path = "render" + label;
  auto at = [&](const char* key) { return "render." + std::string(key) + label; };
  r.RejectUnknownKeys(node, path,
                      {"fps", "width", "height", "camera", "trace_site", "shadows", "phase_panels", "panels", "layout",
                       "compare"});
  RenderSpec spec;
  if (node["fps"]) spec.fps = r.PositiveNumber(node["fps"], at("fps"));
  if (spec.fps > 1000) r.Fail(node["fps"], at("fps"), "expected at most 1000 frames per second of simulated time");
  if (node["width"]) spec.width = Side(r, node["width"], at("width"));
  if (node["height"]) spec.height = Side(r, node["height"], at("height"));

  if (const YAML::Node cam = node["camera"]) {
    if (cam.IsMap()) {
      spec.free_camera = ParseFreeCamera(r, cam, label);
    } else {
      spec.camera = r.String(cam, at("camera"));
      if (mj_name2id(m, mjOBJ_CAMERA, spec.camera.c_str()) < 0) {
        std::vector<std::string> names;
        for (int i = 0; i < m->ncam; ++i) {
          const char* n = mj_id2name(m, mjOBJ_CAMERA, i);
          if (n) names.push_back(n);
        }
        r.Fail(cam, at("camera"), "no camera '" + spec.camera + "' in the model (" +
                                      (names.empty() ? "it has none" : "it has: " + Join(names, ", ")) +
                                      "); or give a free camera {lookat, distance, azimuth, elevation}");
      }
    }
  }

  spec.trace_site = s.record.site;
  if (node["trace_site"]) {
    spec.trace_site = r.Name(node["trace_site"], at("trace_site"));
    try {
      RequireSiteOrBody(m, spec.trace_site);  // a site, or a body's frame origin, as record.site
    } catch (const InputError& e) {
      r.Fail(node["trace_site"], at("trace_site"), e.what());
    }
  }
  if (node["shadows"]) spec.shadows = r.Bool(node["shadows"], at("shadows"));
  if (node["phase_panels"]) spec.phase_panels = r.Bool(node["phase_panels"], at("phase_panels"));
  if (node["panels"]) {
    // distinct hinge or slide joints of the model (a ball or free joint has no q-q̇ plane)
    std::vector<std::string> scalar;
    for (const ScalarJoint& j : ScalarJoints(m)) scalar.push_back(j.name);
    spec.panels = r.DistinctJointNames(node["panels"], at("panels"), scalar);
    if (node["phase_panels"] && !spec.phase_panels) {
      r.Fail(node["panels"], at("panels"), "the panels are off (phase_panels: false); give one of the two keys");
    }
  }
  if (node["layout"]) spec.layout = r.Enum(node["layout"], at("layout"), kRenderLayoutNames);

  if (node["compare"] && spec.layout != RenderLayout::kCompare) {
    r.Fail(node["compare"], at("compare"), "only meaningful with layout: compare");
  }
  if (spec.layout == RenderLayout::kCompare) {
    if (node["compare"]) {
      spec.compare = r.Strings(node["compare"], at("compare"));
      if (spec.compare.size() != 2 || spec.compare[0] == spec.compare[1]) {
        r.Fail(node["compare"], at("compare"), "expected two different variant names [left, right]");
      }
      for (size_t i = 0; i < 2; ++i) {
        if (!variants.empty() && std::find(variants.begin(), variants.end(), spec.compare[i]) == variants.end()) {
          r.Fail(node["compare"][i], at("compare"),
                 "unknown variant '" + spec.compare[i] + "'; expected one of: " + Join(variants, ", "));
        }
      }
    } else {
      if (variants.empty()) r.Fail(node["layout"], at("layout"), "the compare layout needs the two variants named in compare:");
      if (variants.size() < 2) {
        r.Fail(node["layout"], at("layout"), "the compare layout needs two variants; this file has one");
      }
      spec.compare = {variants[0], variants[1]};
    }
  }
  s.render = spec;
}

void WriteRenderSection(YAML::Emitter& out, const RenderSpec& spec) {
  out << YAML::Key << "render" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "fps" << YAML::Value << spec.fps;
  out << YAML::Key << "width" << YAML::Value << spec.width;
  out << YAML::Key << "height" << YAML::Value << spec.height;
  // no camera key: MuJoCo's default free camera from the model's extent
  if (!spec.camera.empty()) {
    out << YAML::Key << "camera" << YAML::Value << spec.camera;
  } else if (spec.free_camera) {
    const RenderFreeCamera& c = *spec.free_camera;
    out << YAML::Key << "camera" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "lookat" << YAML::Value << YAML::Flow << YAML::BeginSeq << c.lookat[0] << c.lookat[1]
        << c.lookat[2] << YAML::EndSeq;
    out << YAML::Key << "distance" << YAML::Value << c.distance;
    out << YAML::Key << "azimuth" << YAML::Value << c.azimuth;
    out << YAML::Key << "elevation" << YAML::Value << c.elevation;
    out << YAML::EndMap;
  }
  out << YAML::Key << "trace_site" << YAML::Value << spec.trace_site;
  out << YAML::Key << "shadows" << YAML::Value << spec.shadows;
  out << YAML::Key << "phase_panels" << YAML::Value << spec.phase_panels;
  if (!spec.panels.empty()) out << YAML::Key << "panels" << YAML::Value << YAML::Flow << spec.panels;
  out << YAML::Key << "layout" << YAML::Value << NameOf(kRenderLayoutNames, spec.layout);
  if (spec.layout == RenderLayout::kCompare) out << YAML::Key << "compare" << YAML::Value << YAML::Flow << spec.compare;
  out << YAML::EndMap;
}

}  // namespace xstiff
